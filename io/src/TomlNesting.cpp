// The nesting pre-scan: a small TOML tokenizer that follows keys, headers, strings, comments,
// arrays and inline tables only as far as needed to count how deep each value sits.

#include "TomlNesting.hpp"

#include <vector>

namespace spsph::io::detail {

namespace {

bool is_bare_key_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

class NestingScan {
 public:
  NestingScan(std::string_view text, std::size_t max_depth) : s_(text), max_(max_depth) {}

  int run() {
    std::size_t header_depth = 0;
    while (!done()) {
      skip_blanks();
      if (done()) break;
      const char c = s_[pos_];
      if (c == '\n' || c == '#') {
        skip_line();
      } else if (c == '[') {  // [table] or [[array.of.tables]]
        ++pos_;
        if (!done() && s_[pos_] == '[') ++pos_;
        header_depth = key_components();
        if (too_deep(header_depth)) return line_;
        skip_line();
      } else {  // key = value
        const std::size_t depth = header_depth + key_components();
        if (too_deep(depth)) return line_;
        skip_blanks();
        if (!done() && s_[pos_] == '=') {
          ++pos_;
          if (!value(depth)) return line_;
        }
        skip_line();
      }
    }
    return 0;
  }

 private:
  bool done() const { return pos_ >= s_.size(); }
  bool too_deep(std::size_t depth) const { return depth > max_; }

  void skip_blanks() {
    while (!done() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r')) ++pos_;
  }
  /// Blanks, newlines and comments (inside arrays).
  void skip_space() {
    while (!done()) {
      const char c = s_[pos_];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '\n') {
        ++pos_, ++line_;
      } else if (c == '#') {
        while (!done() && s_[pos_] != '\n') ++pos_;
      } else {
        return;
      }
    }
  }
  /// To the start of the next line.
  void skip_line() {
    while (!done() && s_[pos_] != '\n') {
      if (s_[pos_] == '#')
        while (!done() && s_[pos_] != '\n') ++pos_;
      else if (s_[pos_] == '"' || s_[pos_] == '\'')
        skip_string();
      else
        ++pos_;
    }
    if (!done()) ++pos_, ++line_;
  }

  /// A basic or literal string, one-line or multi-line, from its opening quote.
  void skip_string() {
    const char q = s_[pos_];
    const bool multi = s_.substr(pos_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''");
    pos_ += multi ? 3 : 1;
    while (!done()) {
      const char c = s_[pos_];
      if (c == '\\' && q == '"') {
        pos_ += 2;
        continue;
      }
      if (c == '\n') {
        if (!multi) return;  // unterminated: the parser reports it
        ++line_;
      }
      if (c == q && (!multi || s_.substr(pos_, 3) == std::string_view(q == '"' ? "\"\"\"" : "'''"))) {
        pos_ += multi ? 3 : 1;
        return;
      }
      ++pos_;
    }
  }

  /// A dotted key (`a."b c".d`): its number of components.
  std::size_t key_components() {
    std::size_t n = 0;
    while (!done()) {
      skip_blanks();
      if (done()) break;
      if (s_[pos_] == '"' || s_[pos_] == '\'') {
        skip_string();
      } else {
        const std::size_t start = pos_;
        while (!done() && is_bare_key_char(s_[pos_])) ++pos_;
        if (pos_ == start) break;
      }
      ++n;
      skip_blanks();
      if (done() || s_[pos_] != '.') break;
      ++pos_;
    }
    return n;
  }

  /// The value of a key at `depth`, through any arrays and inline tables, without recursion.
  /// False when something in it nests too deep.
  bool value(std::size_t depth) {
    struct Open {
      char kind;          // '[' or '{'
      std::size_t depth;  // of the values it holds
    };
    std::vector<Open> open;
    enum class Next { Value, Key, Separator } next = Next::Value;
    while (!done()) {
      if (open.empty() && next == Next::Separator) return true;
      if (open.empty())
        skip_blanks();
      else
        skip_space();
      if (done()) break;
      const char c = s_[pos_];
      if (next == Next::Key) {
        if (c == '}') {
          next = Next::Separator;
          continue;
        }
        const std::size_t key_depth = open.back().depth + key_components();
        if (too_deep(key_depth)) return false;
        skip_blanks();
        if (done() || s_[pos_] != '=') return true;  // malformed: the parser reports it
        ++pos_;
        depth = key_depth;
        next = Next::Value;
      } else if (next == Next::Value && c != ']' && c != '}') {
        if (c == '[' || c == '{') {
          ++pos_;
          open.push_back({c, c == '[' ? depth + 1 : depth});
          if (too_deep(open.back().depth)) return false;
          next = c == '[' ? Next::Value : Next::Key;
          depth = open.back().depth;
        } else if (c == '"' || c == '\'') {
          skip_string();
          next = Next::Separator;
        } else {
          while (!done() && s_[pos_] != ',' && s_[pos_] != ']' && s_[pos_] != '}' && s_[pos_] != '\n' &&
                 s_[pos_] != '#')
            ++pos_;
          next = Next::Separator;
        }
      } else {  // after a value: ',' or a closing bracket
        if (open.empty()) return true;
        if (c == ',') {
          ++pos_;
          next = open.back().kind == '[' ? Next::Value : Next::Key;
          depth = open.back().depth;
        } else if (c == ']' || c == '}') {
          ++pos_;
          open.pop_back();
          next = Next::Separator;
          if (!open.empty()) depth = open.back().depth;
        } else {
          return true;  // malformed: the parser reports it
        }
      }
    }
    return true;
  }

  std::string_view s_;
  std::size_t max_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

int line_nested_deeper_than(std::string_view text, std::size_t max_depth) { return NestingScan(text, max_depth).run(); }

}  // namespace spsph::io::detail
