#pragma once
// A guard in front of toml++ 3.3 (Debian 12's): one pass over the text that
// refuses, with line and column, what toml++ would mishandle or what would
// cost far more than a scene is worth, before toml++ sees it.
//  - Non-ASCII text outside comments: its whitespace test reaches
//    __builtin_unreachable() on many non-ASCII characters (U+00A1..U+0499 and
//    others), undefined behaviour found by the scene fuzzer and known upstream
//    as marzer/tomlplusplus#190, fixed after 3.3.  Scene files are ASCII
//    outside their comments (keys, numbers and method names all are).
//  - Depth: toml++ parses dotted keys (a.b.c = 1), table headers ([a.b.c])
//    and nested arrays and inline tables recursively, and a 100 KB file of
//    50,000 levels overflows its stack.  A scene needs three; more than
//    max_toml_depth is refused.
//  - Tables: toml++ keeps about 550 bytes per table; a 256 MiB file of
//    9.2 million [[particles]] took 31 s and 5 GB before it could be refused.
//    More than max_toml_tables tables ([[...]] headers and { } inline
//    tables) are refused; generators ([[chains]], [[cloths]],
//    [[ball_boxes]]) make large scenes from a few.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace stepwise {

inline constexpr std::size_t max_toml_depth = 64;
inline constexpr std::size_t max_toml_tables = 1'000'000;

struct TextPosition {
  std::size_t line = 1, column = 1;  // from 1, as toml++ counts them
  std::size_t offset = 0;            // in bytes from the start
};

struct TextFault {
  TextPosition at;
  std::string what;
};

// The first of the faults above, if any; a UTF-8 byte-order mark at the start is allowed.
std::optional<TextFault> toml_text_fault(std::string_view text);

}  // namespace stepwise
