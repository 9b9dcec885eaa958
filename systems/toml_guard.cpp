#include "toml_guard.hpp"

#include <cstdio>

namespace stepwise {
namespace {

// Where the lexer is: in code, a comment, or one of TOML's four strings
enum class Lexeme { code, comment, basic, literal, multi_line_basic, multi_line_literal };

bool non_ascii(char c) { return static_cast<unsigned char>(c) >= 0x80; }

std::string non_ascii_message(std::string_view text, std::size_t offset) {
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[offset]));
  return std::string("a non-ASCII character (byte ") + byte +
         "): stepwise reads ASCII outside # comments";
}

}  // namespace

std::optional<TextFault> toml_text_fault(std::string_view text) {
  Lexeme in = Lexeme::code;
  std::size_t i = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  std::size_t line = 1, line_start = i;
  // Structure, in code: nesting of [ ] and { } inside values, the segments of
  // the key being read (dots + 1), whether a key is being read, and tables
  std::string open;  // the [ and { of the value being read, innermost last
  std::size_t key_segments = 1, tables = 0;
  bool in_key = true, in_header = false;
  const auto at = [&] { return TextPosition{line, i - line_start + 1, i}; };
  // A closing """ or ''' may be followed by one or two more quotes, which belong to the string
  auto close_multi_line = [&](char quote) {
    i += 2;
    for (int extra = 0; extra < 2 && i + 1 < text.size() && text[i + 1] == quote; ++extra) ++i;
    in = Lexeme::code;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
      if (in != Lexeme::multi_line_basic && in != Lexeme::multi_line_literal) in = Lexeme::code;
      if (in == Lexeme::code && open.empty()) {
        in_key = true;
        in_header = false;
        key_segments = 1;
      }
      continue;
    }
    if (in == Lexeme::comment) continue;
    if (non_ascii(c)) return TextFault{at(), non_ascii_message(text, i)};
    const std::string_view rest = text.substr(i);
    switch (in) {
      case Lexeme::code:
        if (c == '#') {
          in = Lexeme::comment;
        } else if (rest.starts_with("\"\"\"")) {
          in = Lexeme::multi_line_basic;
          i += 2;
        } else if (c == '"') {
          in = Lexeme::basic;
        } else if (rest.starts_with("'''")) {
          in = Lexeme::multi_line_literal;
          i += 2;
        } else if (c == '\'') {
          in = Lexeme::literal;
        } else if (in_key && c == '.') {
          if (++key_segments > max_toml_depth)
            return TextFault{at(), "a key of more than " + std::to_string(max_toml_depth) +
                                       " dotted parts: a scene needs three at most"};
        } else if (in_key && open.empty() && !in_header && c == '[') {
          // A table header, [name] or [[name]]
          in_header = true;
          if (rest.starts_with("[[")) {
            ++i;
            if (++tables > max_toml_tables)
              return TextFault{at(), "more than " + std::to_string(max_toml_tables) +
                                         " tables: describe many particles or springs with a "
                                         "generator ([[chains]], [[cloths]], [[ball_boxes]])"};
          }
        } else if (in_header && c == ']') {
          in_key = false;
        } else if (in_key && c == '=') {
          in_key = false;
        } else if (!in_key && (c == '[' || c == '{')) {
          open += c;
          if (open.size() > max_toml_depth)
            return TextFault{at(), "arrays or inline tables nested more than " +
                                       std::to_string(max_toml_depth) + " deep"};
          if (c == '{') {
            in_key = true;  // an inline table starts with a key
            key_segments = 1;
            if (++tables > max_toml_tables)
              return TextFault{at(), "more than " + std::to_string(max_toml_tables) +
                                         " tables: describe many particles or springs with a "
                                         "generator ([[chains]], [[cloths]], [[ball_boxes]])"};
          }
        } else if (!in_key && (c == ']' || c == '}') && !open.empty()) {
          open.pop_back();
        } else if (!in_key && c == ',' && !open.empty() && open.back() == '{') {
          // In an inline table a comma starts the next key
          in_key = true;
          key_segments = 1;
        }
        break;
      case Lexeme::basic:
        if (c == '\\' && i + 1 < text.size() && !non_ascii(text[i + 1]) && text[i + 1] != '\n')
          ++i;
        else if (c == '"')
          in = Lexeme::code;
        break;
      case Lexeme::literal:
        if (c == '\'') in = Lexeme::code;
        break;
      case Lexeme::multi_line_basic:
        if (c == '\\' && i + 1 < text.size() && !non_ascii(text[i + 1]) && text[i + 1] != '\n')
          ++i;
        else if (rest.starts_with("\"\"\""))
          close_multi_line('"');
        break;
      case Lexeme::multi_line_literal:
        if (rest.starts_with("'''")) close_multi_line('\'');
        break;
      case Lexeme::comment:
        break;
    }
  }
  return std::nullopt;
}

}  // namespace stepwise
