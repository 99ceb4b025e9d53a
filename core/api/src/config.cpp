#include <sailforce/config.hpp>
#include <sailforce/config_key_recorder.hpp>
#include <sailforce/io/names.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace sailforce {
namespace {

std::string position_prefix(const SourcePosition& pos) {
  if (pos.file.empty()) return {};
  std::string out = pos.file;
  if (pos.line > 0) out += ":" + std::to_string(pos.line);
  return out + ": ";
}

// Shortest text that reads back as the same double, so that a message shows `1e-12` for
// `1e-12` (17 significant digits would print 9.9999999999999998e-13).
std::string format_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Bounds of what a message echoes from the input: a 1 MB value or key is cut (with its size
// noted), so that an error stays readable and a log line bounded.
constexpr std::size_t kMaxEchoBytes = 200;
constexpr std::size_t kMaxRuleBytes = 2000;  // rules may quote a value or list the valid keys

std::string clip(std::string_view text, std::size_t max_bytes = kMaxEchoBytes) {
  return io::clip_for_message(text, max_bytes);
}

// A string value as a message shows it: quoted, control characters escaped (a newline in a value
// must not start a new line of the message), cut to kMaxEchoBytes.
std::string quoted_for_message(std::string_view s) {
  std::string out;
  for (const char c : clip(s)) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return "\"" + out + "\"";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

namespace {
// A node made by a factory, with its one value member (b_, i_, d_ or s_) set.
template <class T>
ConfigNode with_value(ConfigNode n, T ConfigNode::*member, T value) {
  n.*member = std::move(value);
  return n;
}
}  // namespace

ConfigNode ConfigNode::boolean(bool v, SourcePosition pos) {
  return with_value({Kind::kBool, std::move(pos)}, &ConfigNode::b_, v);
}
ConfigNode ConfigNode::integer(std::int64_t v, SourcePosition pos) {
  return with_value({Kind::kInteger, std::move(pos)}, &ConfigNode::i_, v);
}
ConfigNode ConfigNode::number(double v, SourcePosition pos) {
  return with_value({Kind::kNumber, std::move(pos)}, &ConfigNode::d_, v);
}
ConfigNode ConfigNode::string(std::string v, SourcePosition pos) {
  return with_value({Kind::kString, std::move(pos)}, &ConfigNode::s_, std::move(v));
}
ConfigNode ConfigNode::array(SourcePosition pos) { return {Kind::kArray, std::move(pos)}; }
ConfigNode ConfigNode::table(SourcePosition pos) { return {Kind::kTable, std::move(pos)}; }

namespace {
// Innermost live recorder of this thread. find() tests it first: one load when none is alive.
thread_local ConfigKeyRecorder* t_recorder = nullptr;
}  // namespace

ConfigKeyRecorder::ConfigKeyRecorder(const ConfigNode* table) : table_(table), outer_(t_recorder) { t_recorder = this; }
ConfigKeyRecorder::~ConfigKeyRecorder() { t_recorder = outer_; }

void ConfigKeyRecorder::note(const ConfigNode* table, std::string_view key) {
  for (ConfigKeyRecorder* r = t_recorder; r; r = r->outer_) {
    if (r->table_ != table) continue;
    if (std::find(r->keys_.begin(), r->keys_.end(), key) == r->keys_.end()) r->keys_.emplace_back(key);
  }
}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  if (t_recorder) ConfigKeyRecorder::note(this, key);
  for (const auto& [k, v] : entries_)
    if (k == key) return &v;
  return nullptr;
}
ConfigNode* ConfigNode::find(std::string_view key) {
  for (auto& [k, v] : entries_)
    if (k == key) return &v;
  return nullptr;
}
ConfigNode& ConfigNode::set(std::string key, ConfigNode value) {
  if (ConfigNode* existing = find(key)) {
    *existing = std::move(value);
    return *existing;
  }
  entries_.emplace_back(std::move(key), std::move(value));
  return entries_.back().second;
}
ConfigNode& ConfigNode::push_back(ConfigNode value) {
  items_.push_back(std::move(value));
  return items_.back();
}

std::string ConfigNode::to_display() const {
  switch (kind_) {
    case Kind::kNull:
      return "(nothing)";
    case Kind::kBool:
      return b_ ? "true" : "false";
    case Kind::kInteger:
      return std::to_string(i_);
    case Kind::kNumber:
      return format_number(d_);
    case Kind::kString:
      return quoted_for_message(s_);
    case Kind::kArray: {
      std::string out = "[";
      for (std::size_t i = 0; i < items_.size() && i < 4; ++i) out += (i ? ", " : "") + items_[i].to_display();
      if (items_.size() > 4) out += ", ...";
      return out + "]";
    }
    case Kind::kTable:
      return "(a table)";
  }
  return {};
}

const char* ConfigNode::kind_name(Kind k) {
  switch (k) {
    case Kind::kNull:
      return "nothing";
    case Kind::kBool:
      return "a boolean";
    case Kind::kInteger:
      return "an integer";
    case Kind::kNumber:
      return "a number";
    case Kind::kString:
      return "a string";
    case Kind::kArray:
      return "an array";
    case Kind::kTable:
      return "a table";
  }
  return "?";
}

std::string nearest_spelling(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Suggest only plausible typos: at most a third of the word (and at least one edit) away.
  if (best_d == std::string::npos || best_d > std::max<std::size_t>(2, word.size() / 3)) return {};
  return best;
}

SourcePosition ConfigView::position() const { return node_ ? node_->position() : SourcePosition{}; }

bool ConfigView::has(std::string_view key) const { return node_ && node_->find(key) != nullptr; }

std::vector<std::string> ConfigView::keys() const {
  std::vector<std::string> out;
  if (node_)
    for (const auto& [k, v] : node_->entries()) out.push_back(k);
  return out;
}

void ConfigView::fail(std::string_view key, std::string_view rule) const {
  const ConfigNode* n = node_ ? node_->find(key) : nullptr;
  std::string msg;
  if (n) {
    msg = position_prefix(n->position().file.empty() ? position() : n->position());
  } else {
    msg = position_prefix(position());
  }
  if (!path_.empty()) msg += clip(path_) + ": ";
  msg += quoted_for_message(key);
  if (n) msg += " = " + clip(n->to_display());
  msg += ": " + clip(rule, kMaxRuleBytes);
  throw ConfigError(msg);
}

void ConfigView::fail_table(std::string_view rule) const {
  std::string msg = position_prefix(position());
  msg += (path_.empty() ? std::string("scenario") : clip(path_)) + ": " + clip(rule, kMaxRuleBytes);
  throw ConfigError(msg);
}

const ConfigNode& ConfigView::require_key(std::string_view key) const {
  const ConfigNode* n = node_ ? node_->find(key) : nullptr;
  if (!n) fail(key, "missing (required key)");
  return *n;
}

double ConfigView::number(std::string_view key) const {
  const ConfigNode& n = require_key(key);
  if (n.kind() != ConfigNode::Kind::kNumber && n.kind() != ConfigNode::Kind::kInteger)
    fail(key, std::string("must be a number, found ") + ConfigNode::kind_name(n.kind()));
  const double v = n.as_number();
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  return v;
}
double ConfigView::number_or(std::string_view key, double fallback) const { return has(key) ? number(key) : fallback; }
std::int64_t ConfigView::integer(std::string_view key) const {
  const ConfigNode& n = require_key(key);
  if (n.kind() != ConfigNode::Kind::kInteger)
    fail(key, std::string("must be an integer, found ") + ConfigNode::kind_name(n.kind()));
  return n.as_integer();
}
std::int64_t ConfigView::integer_or(std::string_view key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}
bool ConfigView::boolean(std::string_view key) const {
  const ConfigNode& n = require_key(key);
  if (n.kind() != ConfigNode::Kind::kBool)
    fail(key, std::string("must be true or false, found ") + ConfigNode::kind_name(n.kind()));
  return n.as_bool();
}
bool ConfigView::boolean_or(std::string_view key, bool fallback) const { return has(key) ? boolean(key) : fallback; }
std::string ConfigView::text(std::string_view key) const {
  const ConfigNode& n = require_key(key);
  if (n.kind() != ConfigNode::Kind::kString)
    fail(key, std::string("must be a string, found ") + ConfigNode::kind_name(n.kind()));
  return n.as_string();
}
std::string ConfigView::text_or(std::string_view key, std::string_view fallback) const {
  return has(key) ? text(key) : std::string(fallback);
}
std::string ConfigView::choice(std::string_view key, std::initializer_list<std::string_view> valid,
                               std::string_view fallback) const {
  const std::string v = text_or(key, fallback);
  for (auto c : valid)
    if (c == v) return v;
  fail_choice(key, v, std::vector<std::string>(valid.begin(), valid.end()));
}
void ConfigView::fail_choice(std::string_view key, std::string_view value,
                             const std::vector<std::string>& names) const {
  std::string list;
  for (const auto& c : names) list += (list.empty() ? "" : ", ") + c;
  std::string rule = "must be one of: " + list;
  const std::string near = nearest_spelling(value, names);
  if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
  fail(key, rule);
}
std::vector<double> ConfigView::numbers(std::string_view key) const {
  const ConfigNode& n = require_key(key);
  if (n.kind() != ConfigNode::Kind::kArray)
    fail(key, std::string("must be an array of numbers, found ") + ConfigNode::kind_name(n.kind()));
  std::vector<double> out;
  for (const auto& item : n.items()) {
    if (item.kind() != ConfigNode::Kind::kNumber && item.kind() != ConfigNode::Kind::kInteger)
      fail(key, "must be an array of numbers");
    if (!std::isfinite(item.as_number())) fail(key, "must contain finite numbers");
    out.push_back(item.as_number());
  }
  return out;
}
Eigen::Vector3d ConfigView::vector3(std::string_view key) const {
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) fail(key, "must be an array of 3 numbers");
  return {v[0], v[1], v[2]};
}
ConfigView ConfigView::child(std::string_view key) const {
  const ConfigNode* n = node_ ? node_->find(key) : nullptr;
  if (!n) return ConfigView(nullptr, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
  if (n->kind() != ConfigNode::Kind::kTable)
    fail(key, std::string("must be a table, found ") + ConfigNode::kind_name(n->kind()));
  return ConfigView(n, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}
void ConfigView::require(bool ok, std::string_view key, std::string_view rule) const {
  if (!ok) fail(key, rule);
}
void ConfigView::allow_only(std::initializer_list<std::string_view> allowed) const {
  std::vector<std::string> v;
  for (auto a : allowed) v.emplace_back(a);
  allow_only(v);
}
void ConfigView::allow_only(const std::vector<std::string>& allowed) const {
  if (!node_) return;
  for (const auto& [k, v] : node_->entries()) {
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string rule = "unknown key";
    const std::string near = nearest_spelling(k, allowed);
    if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    rule += "; valid keys: " + list;
    fail(k, rule);
  }
}

}  // namespace sailforce
