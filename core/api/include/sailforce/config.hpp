#pragma once
/// \file
/// Configuration as plugins see it: a read-only view of a tree that the host owns.
/// The host builds the tree from TOML (toml++ stays private to the host); tests build it in code.
/// No parser type crosses the plugin boundary.

#include <sailforce/force_api_export.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace sailforce {

/// One spelling of a setting and the enumerator it stands for (ConfigView::choice).
template <class E>
struct ChoiceOption {
  std::string_view name;
  E value;
};

/// A configuration error. what() names the file and line, the key path, the value and the rule,
/// e.g. `acs3.toml:14: forces[2] (prp.gridded): "resolution_deg" = 0: must be in (0, 10]`.
class SAILFORCE_FORCE_API ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~ConfigError() override;
};

/// Where a value was written: file, 1-based line and column (0 when built in code).
struct SourcePosition {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A node of the configuration tree: null, bool, integer, number, string, array or table.
/// Tables keep insertion order (messages and outputs follow the file).
class SAILFORCE_FORCE_API ConfigNode {
 public:
  enum class Kind { kNull, kBool, kInteger, kNumber, kString, kArray, kTable };

  ConfigNode() = default;
  static ConfigNode boolean(bool v, SourcePosition pos = {});
  static ConfigNode integer(std::int64_t v, SourcePosition pos = {});
  static ConfigNode number(double v, SourcePosition pos = {});
  static ConfigNode string(std::string v, SourcePosition pos = {});
  static ConfigNode array(SourcePosition pos = {});
  static ConfigNode table(SourcePosition pos = {});

  Kind kind() const { return kind_; }
  const SourcePosition& position() const { return pos_; }
  bool as_bool() const { return b_; }
  std::int64_t as_integer() const { return i_; }
  double as_number() const { return kind_ == Kind::kInteger ? static_cast<double>(i_) : d_; }
  const std::string& as_string() const { return s_; }
  const std::vector<ConfigNode>& items() const { return items_; }
  const std::vector<std::pair<std::string, ConfigNode>>& entries() const { return entries_; }

  /// Table access; nullptr when absent.
  const ConfigNode* find(std::string_view key) const;
  ConfigNode* find(std::string_view key);
  /// Insert or replace a table entry; returns the stored node.
  ConfigNode& set(std::string key, ConfigNode value);
  /// Append to an array; returns the stored node.
  ConfigNode& push_back(ConfigNode value);
  /// Human-readable value for messages (strings quoted, arrays and tables abbreviated).
  std::string to_display() const;
  /// Name of a kind for messages: "a number", "a string", ...
  static const char* kind_name(Kind k);

 private:
  // The factories' constructor: the kind and the position; each factory then sets its value.
  ConfigNode(Kind k, SourcePosition pos) : kind_(k), pos_(std::move(pos)) {}

  Kind kind_ = Kind::kNull;
  bool b_ = false;
  std::int64_t i_ = 0;
  double d_ = 0.0;
  std::string s_;
  std::vector<ConfigNode> items_;
  std::vector<std::pair<std::string, ConfigNode>> entries_;
  SourcePosition pos_;
};

/// Read-only view of one table of the configuration, valid while the tree lives (during a
/// plugin's create()). Every accessor that fails throws ConfigError naming file, line, key path,
/// value and rule. Keys are snake_case with their unit in the name (`altitude_km`).
class SAILFORCE_FORCE_API ConfigView {
 public:
  ConfigView() = default;
  /// `path` is the display path of this table, e.g. `forces[2] (prp.gridded)`.
  ConfigView(const ConfigNode* table, std::string path) : node_(table), path_(std::move(path)) {}

  bool valid() const { return node_ != nullptr; }
  const std::string& path() const { return path_; }
  const ConfigNode* node() const { return node_; }
  /// Position of the table itself (file and line of its header where known).
  SourcePosition position() const;
  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;

  double number(std::string_view key) const;
  double number_or(std::string_view key, double fallback) const;
  std::int64_t integer(std::string_view key) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback) const;
  bool boolean(std::string_view key) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string text(std::string_view key) const;
  std::string text_or(std::string_view key, std::string_view fallback) const;
  /// A string that must be one of `valid`; the error lists them.
  std::string choice(std::string_view key, std::initializer_list<std::string_view> valid,
                     std::string_view fallback) const;
  /// The enumerator named by `key` (`fallback` when absent), so that a setting is compared as an
  /// enum, never as a string, after parsing. An unknown name fails as the string choice does:
  /// file:line, key, value, the names in the order given and "did you mean".
  template <class E>
  requires std::is_enum_v<E> E choice(std::string_view key, std::initializer_list<ChoiceOption<E>> options, E fallback)
  const { return choice(key, options.begin(), options.size(), fallback); }
  /// The same over a table of options (e.g. one the host also prints from).
  template <class E>
  requires std::is_enum_v<E> E choice(std::string_view key, const std::vector<ChoiceOption<E>>& options, E fallback)
  const { return choice(key, options.data(), options.size(), fallback); }
  std::vector<double> numbers(std::string_view key) const;
  /// A 3-vector written as an array of three numbers.
  Eigen::Vector3d vector3(std::string_view key) const;
  /// A sub-table; an empty (invalid) view when absent.
  ConfigView child(std::string_view key) const;

  /// Range check of a number already read: throws ConfigError naming the key and the rule.
  void require(bool ok, std::string_view key, std::string_view rule) const;
  /// Rejects any key not in `allowed`, suggesting the nearest allowed spelling.
  void allow_only(std::initializer_list<std::string_view> allowed) const;
  void allow_only(const std::vector<std::string>& allowed) const;
  /// Throws ConfigError for `key` (its position and value if present) with `rule`.
  [[noreturn]] void fail(std::string_view key, std::string_view rule) const;
  /// Throws ConfigError about the table itself.
  [[noreturn]] void fail_table(std::string_view rule) const;
  /// Throws ConfigError for `key` with the value `value` not among `names`: "must be one of:
  /// <names>" and the nearest spelling (what both choice() forms report).
  [[noreturn]] void fail_choice(std::string_view key, std::string_view value,
                                const std::vector<std::string>& names) const;

 private:
  template <class E>
  E choice(std::string_view key, const ChoiceOption<E>* options, std::size_t n, E fallback) const {
    if (!has(key)) return fallback;
    const std::string v = text(key);
    for (std::size_t i = 0; i < n; ++i)
      if (options[i].name == v) return options[i].value;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < n; ++i) names.emplace_back(options[i].name);
    fail_choice(key, v, names);
  }
  const ConfigNode& require_key(std::string_view key) const;
  const ConfigNode* node_ = nullptr;
  std::string path_;
};

/// Nearest spelling of `word` among `candidates` (Levenshtein); empty if none is close.
SAILFORCE_FORCE_API std::string nearest_spelling(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sailforce
