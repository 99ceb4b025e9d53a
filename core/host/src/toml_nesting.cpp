#include "toml_nesting.hpp"

#include <vector>

namespace sailforce::host::detail {
namespace {

// One open array or inline table. For '{' depth is the table's own depth (its
// keys' values lie one level below); for '[' it is the depth of its elements.
struct Level {
  char kind;
  int depth;
};

// A single pass over the text, as a small state machine: key position (a
// top-level key, a header, or a key inside an inline table) or value position.
// Recursion-free, so the scan itself cannot overflow the stack.
class Scanner {
 public:
  Scanner(std::string_view text, int max_depth) : t_(text), max_(max_depth) {}

  std::optional<DeepNesting> run() {
    while (pos_ < t_.size() && !found_) step();
    return found_;
  }

 private:
  void step() {
    const char c = t_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
      if (stack_.empty()) start_statement();  // arrays may span lines
      return;
    }
    if (c == '#') {  // comment: up to the end of the line
      while (pos_ < t_.size() && t_[pos_] != '\n') ++pos_;
      return;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++pos_;
      return;
    }
    if (stmt_begin_ == kNone) stmt_begin_ = pos_;
    if (key_)
      key_char(c);
    else
      value_char(c);
  }

  void start_statement() {
    key_ = true;
    key_started_ = false;
    header_ = false;
    dots_ = 0;
    stmt_begin_ = kNone;
  }

  // Depth of the table whose keys are being read.
  int key_base() const {
    if (header_) return 0;
    return stack_.empty() ? header_depth_ : stack_.back().depth;
  }

  void key_char(char c) {
    if (c == '"' || c == '\'') {
      key_started_ = true;
      skip_string();  // a quoted key part: its dots are not separators
      return;
    }
    if (c == '[' && stack_.empty() && !key_started_ && !header_) {
      header_ = true;  // [table] or [[array of tables]]
      array_header_ = pos_ + 1 < t_.size() && t_[pos_ + 1] == '[';
      pos_ += array_header_ ? 2 : 1;
      return;
    }
    if (c == ']' && header_) {
      // [a.b] is a table at depth 2; [[a.b]] an array at 2 and its element
      // at 3.
      header_depth_ = dots_ + 1 + (array_header_ ? 1 : 0);
      check(header_depth_);
      header_ = false;
      key_ = false;  // only `]`, blanks and a comment may follow
      ++pos_;
      return;
    }
    ++pos_;
    if (c == '.') {
      ++dots_;
      // a.b.c = v puts v at key_base() + 3; in a header the table itself.
      check(header_ ? dots_ + 1 + (array_header_ ? 1 : 0) : key_base() + dots_ + 1);
    } else if (c == '=' && !header_) {
      value_depth_ = key_base() + dots_ + 1;
      key_ = false;
    } else if (c == '}' && !stack_.empty()) {  // {} or a trailing comma
      stack_.pop_back();
      key_ = false;
      after_close();
    } else {
      key_started_ = true;
    }
  }

  void value_char(char c) {
    if (c == ',') {
      ++pos_;
      if (stack_.empty()) return;
      if (stack_.back().kind == '{') {
        key_ = true;
        key_started_ = false;
        dots_ = 0;
      } else {
        value_depth_ = stack_.back().depth;
      }
      return;
    }
    if (c == ']' || c == '}') {
      ++pos_;
      if (!stack_.empty()) stack_.pop_back();
      after_close();
      return;
    }
    // Anything else starts or continues a value at value_depth_.
    if (!check(value_depth_)) return;
    if (c == '"' || c == '\'') {
      skip_string();
      return;
    }
    ++pos_;
    if (c == '[') {
      stack_.push_back({'[', value_depth_ + 1});
      value_depth_ += 1;  // checked when an element appears: [] is one level
    } else if (c == '{') {
      stack_.push_back({'{', value_depth_});
      key_ = true;
      key_started_ = false;
      dots_ = 0;
    }
  }

  // After `]` or `}`: an array's next element lies at its element depth.
  void after_close() {
    if (!stack_.empty() && stack_.back().kind == '[') value_depth_ = stack_.back().depth;
  }

  // Records the first place deeper than the limit; false if found.
  bool check(int depth) {
    if (depth <= max_) return true;
    const std::size_t begin = stmt_begin_ == kNone ? pos_ : stmt_begin_;
    const std::size_t end = pos_ + 1 < t_.size() ? pos_ + 1 : t_.size();
    found_ = DeepNesting{line_, depth, std::string(t_.substr(begin, end - begin))};
    return false;
  }

  // pos_ is at an opening quote; leaves pos_ after the closing one (or at the
  // newline that ends an unterminated one-line string: toml++ reports that).
  void skip_string() {
    const char q = t_[pos_];
    const bool basic = q == '"';
    const bool multi = t_.substr(pos_, 3) == std::string_view(basic ? "\"\"\"" : "'''");
    pos_ += multi ? 3 : 1;
    while (pos_ < t_.size()) {
      const char c = t_[pos_];
      if (c == '\n') {
        if (!multi) return;
        ++line_;
      } else if (c == '\\' && basic) {
        ++pos_;  // the escaped character (or, multi-line, a line-ending
                 // backslash)
        if (pos_ < t_.size() && t_[pos_] == '\n') {
          if (!multi) return;
          ++line_;
        }
      } else if (c == q && (!multi || t_.substr(pos_, 3) == std::string_view(basic ? "\"\"\"" : "'''"))) {
        pos_ += multi ? 3 : 1;
        // """a"""" ends with a quote inside: up to two more quotes belong to
        // the string.
        for (int extra = 0; multi && extra < 2 && pos_ < t_.size() && t_[pos_] == q; ++extra) ++pos_;
        return;
      }
      ++pos_;
    }
  }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::string_view t_;
  int max_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::optional<DeepNesting> found_;
  std::vector<Level> stack_;  // never deeper than max_ + 1: check() stops the scan first
  bool key_ = true;           // reading a key (or a header) rather than a value
  bool key_started_ = false;  // a key part has been seen in this key
  bool header_ = false;       // inside [ ... ] or [[ ... ]]
  bool array_header_ = false;
  int dots_ = 0;                    // separators in the current key or header
  int header_depth_ = 0;            // depth of the table the last header opened
  int value_depth_ = 0;             // depth of the value being read
  std::size_t stmt_begin_ = kNone;  // first character of the current top-level statement
};

}  // namespace

std::optional<DeepNesting> find_deep_nesting(std::string_view text, int max_depth) {
  return Scanner(text, max_depth).run();
}

}  // namespace sailforce::host::detail
