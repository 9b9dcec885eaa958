#include "systems/toml_guard.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "systems/particles/scene_reader.hpp"

using namespace stepwise;
using namespace stepwise::particles;

namespace {

// The message of the SceneError that reading `toml` raises ("" if it reads)
std::string error_of(const std::string& toml) {
  try {
    read_scene_text(toml, "test.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("non-ASCII text outside comments is found at its line and column, comments may hold any",
          "[unit][particles][scene]") {
  // U+00A7 (0xc2 0xa7) is one of the characters toml++ 3.3 mishandles
  const auto fault = toml_text_fault("a = 1 # \xc2\xa7 fine\nb = \"x\xc2\xa7\"\n");
  REQUIRE(fault);
  CHECK(fault->at.line == 2);
  CHECK(fault->at.column == 7);
  CHECK_FALSE(toml_text_fault("\xef\xbb\xbf# \xc3\xa9t\xc3\xa9\na = '#'\n"));
  // A '#' inside a string starts no comment; a closing """" keeps its extra quote
  CHECK(toml_text_fault("a = \"#\xc3\xa9\"\n"));
  CHECK(toml_text_fault("a = \"\"\"x\"\"\"\" \xc3\xa9\n"));
  CHECK_FALSE(toml_text_fault("a = \"\"\"x\n#\"\"\"\" # \xc3\xa9\n"));
}

TEST_CASE("the scene reader refuses non-ASCII text outside comments before toml++ reads it",
          "[unit][particles][scene]") {
  // The upstream reproducer of the toml++ 3.3 bug (marzer/tomlplusplus#190)
  CHECK(error_of("s = \"\"\"\\\n\xc2\xa7\"\"\"\n") ==
        "test.toml:2:1: a non-ASCII character (byte 0xc2): stepwise reads ASCII outside # "
        "comments");
  CHECK(error_of("[[particles]]\nposition = [0, 0]\nmass = 1 \xc2\xa7\n") ==
        "test.toml:3:10: a non-ASCII character (byte 0xc2): stepwise reads ASCII outside # "
        "comments");
  CHECK(error_of("# Newton's cradle \xe2\x80\x94 five balls\n[[particles]]\nposition = [0, 0]\n")
            .empty());
}

TEST_CASE("keys, headers and values nested deeper than toml++ can parse are refused, located",
          "[unit][particles][scene]") {
  // 50,000 levels overflowed toml++'s stack (SIGSEGV); the guard stops at 64
  std::string dotted = "a";
  for (int i = 0; i < 50'000; ++i) dotted += ".a";
  CHECK(error_of(dotted + " = 1\n") ==
        "test.toml:1:128: a key of more than 64 dotted parts: a scene needs three at most");
  CHECK_THAT(error_of("[" + dotted + "]\n"),
             Catch::Matchers::StartsWith("test.toml:1:129: a key of more than 64"));
  CHECK_THAT(
      error_of("x = " + std::string(50'000, '[') + "\n"),
      Catch::Matchers::StartsWith("test.toml:1:69: arrays or inline tables nested more than 64"));
  std::string inline_tables = "x = ";
  for (int i = 0; i < 70; ++i) inline_tables += "{a = ";
  CHECK_THAT(error_of(inline_tables + "1" + std::string(70, '}') + "\n"),
             Catch::Matchers::Contains("nested more than 64"));
  // What scenes use: dotted keys, floats and inline tables in values, quoted dots
  CHECK_FALSE(toml_text_fault("a.b.c = 1.5\n\"x.y.z.w\" = {p.q = 2, r = [[1.0], [2.0]]}\n[s.t]\n"));
}

TEST_CASE("a scene file of more than a million tables is refused before toml++ reads it",
          "[unit][particles][scene]") {
  std::string many;
  for (int i = 0; i < 1'000'001; ++i) many += "[[particles]]\n";
  const auto fault = toml_text_fault(many);
  REQUIRE(fault);
  CHECK(fault->at.line == 1'000'001);
  CHECK_THAT(fault->what, Catch::Matchers::StartsWith("more than 1000000 tables"));
}
