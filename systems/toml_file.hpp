#pragma once
// What every reader of stepwise's TOML files shares (ODE files, method files):
// the text read whole within a size limit, parsed behind toml_guard.hpp, and
// every mistake thrown as `Error` (a std::invalid_argument) located at
// FILE:LINE:COLUMN, an unknown key with the nearest known one.

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "nearest_name.hpp"
#include "toml_guard.hpp"

namespace stepwise {

template <class Error>
class TomlFileReader {
 public:
  explicit TomlFileReader(std::string file) : file_(std::move(file)) {}

  // The text of a file of at most `limit` bytes; `kind` names it ("ODE file").
  static std::string read_file(const std::filesystem::path& path, std::uintmax_t limit,
                               const std::string& kind) {
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error)
      throw Error(path.string() + ":1:1: cannot read the " + kind + ": " + error.message());
    if (bytes > limit)
      throw Error(path.string() + ":1:1: the " + kind + " is " + std::to_string(bytes) +
                  " bytes, more than the limit of " + std::to_string(limit));
    std::ifstream in(path, std::ios::binary);
    std::string text(bytes, '\0');
    if (!in.read(text.data(), std::streamsize(bytes)))
      throw Error(path.string() + ":1:1: cannot read the " + kind);
    return text;
  }

 protected:
  toml::table parse(std::string_view text) const {
    if (const auto fault = toml_text_fault(text))
      fail(fault->at.line, fault->at.column, fault->what);
    try {
      return toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      fail(e.source().begin, std::string(e.description()));
    }
  }

  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& what) const {
    throw Error(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
  }
  [[noreturn]] void fail(const toml::source_position& at, const std::string& what) const {
    fail(at.line, at.column, what);
  }
  // "FILE:LINE:COLUMN", for warnings
  std::string located(const toml::source_position& at) const {
    return file_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  }

  // Refuses the first key of `t` not in `known`; `where` follows its name (" in [multistep]").
  void check_keys(const toml::table& t, const std::vector<std::string>& known,
                  const std::string& where) const {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string message = "unknown key '" + k + "'" + where;
      if (const std::string near = nearest_name(k, known); !near.empty())
        message += " (did you mean '" + near + "'?)";
      fail(key.source().begin, message);
    }
  }

  std::string text_of(const toml::node& node, const std::string& what) const {
    if (const auto* s = node.as_string()) return s->get();
    fail(node.source().begin, "'" + what + "' must be a string");
  }

  const toml::table& table_of(const toml::node& node, const std::string& key) const {
    if (const auto* t = node.as_table()) return *t;
    fail(node.source().begin, "'" + key + "' must be a table ([" + key + "])");
  }

  std::string file_;
};

}  // namespace stepwise
