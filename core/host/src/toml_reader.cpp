#include <sailforce/host/toml_reader.hpp>

#include "toml_nesting.hpp"

#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>

#include <toml++/toml.h>

#include <sstream>
#include <vector>

namespace sailforce::host {
namespace {

SourcePosition position_of(const toml::node& n, const std::string& file) {
  return SourcePosition{file, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
}

[[noreturn]] void fail_nesting(const std::string& file, int line, std::string_view where) {
  std::ostringstream os;
  os << file << ":" << line << ": " << io::clip_for_message(where) << ": nested deeper than " << kMaxTomlNesting
     << " levels (each table, array and dotted-key part is one level)";
  throw ConfigError(os.str());
}

// toml++ tree → ConfigNode. Recursive, so the depth is bounded (the pre-scan
// already refused what toml++ could not hold; this check is exact, also for
// headers under arrays of tables).
class Converter {
 public:
  explicit Converter(const std::string& file) : file_(file) {}

  ConfigNode convert(const toml::node& n, int depth) {
    const SourcePosition pos = position_of(n, file_);
    if (depth > kMaxTomlNesting) fail_nesting(file_, pos.line, path_text());
    if (const auto* t = n.as_table()) {
      ConfigNode out = ConfigNode::table(pos);
      for (const auto& [k, v] : *t) {
        // Appended, not "." + std::string(…): GCC 12 warns falsely (-Wrestrict) on that operator+.
        std::string segment = path_.empty() ? "" : ".";
        segment += k.str();
        path_.push_back(std::move(segment));
        out.set(std::string(k.str()), convert(v, depth + 1));
        path_.pop_back();
      }
      return out;
    }
    if (const auto* a = n.as_array()) {
      ConfigNode out = ConfigNode::array(pos);
      for (std::size_t i = 0; i < a->size(); ++i) {
        std::string segment = "[";
        segment += std::to_string(i);
        segment += ']';
        path_.push_back(std::move(segment));
        out.push_back(convert((*a)[i], depth + 1));
        path_.pop_back();
      }
      return out;
    }
    if (const auto* v = n.as_string()) return ConfigNode::string(v->get(), pos);
    if (const auto* v = n.as_integer()) return ConfigNode::integer(v->get(), pos);
    if (const auto* v = n.as_floating_point()) return ConfigNode::number(v->get(), pos);
    if (const auto* v = n.as_boolean()) return ConfigNode::boolean(v->get(), pos);
    // Dates and times: keep their TOML text so that keys expecting a string can
    // say what they got.
    std::ostringstream os;
    if (const auto* v = n.as_date())
      os << *v;
    else if (const auto* v = n.as_time())
      os << *v;
    else if (const auto* v = n.as_date_time())
      os << *v;
    return ConfigNode::string(os.str(), pos);
  }

 private:
  // The key path from the root, e.g. forces[2].options.x (built only for a
  // message).
  std::string path_text() const {
    std::string s;
    for (const auto& part : path_) s += part;
    return s;
  }

  const std::string& file_;
  std::vector<std::string> path_;  // one entry per level: ".key" or "[i]"
};

}  // namespace

ConfigNode read_toml_text(std::string_view text, const std::string& display_name) {
  // Before toml++ sees the text: its parser builds, walks and frees dotted keys
  // and headers recursively, so a key 200 000 parts deep overflows the stack
  // inside toml::parse.
  if (const auto deep = detail::find_deep_nesting(text, kMaxTomlNesting))
    fail_nesting(display_name, deep->line,
                 deep->context + "...");  // the scan stops there
  try {
    toml::table t = toml::parse(text, display_name);
    return Converter(display_name).convert(t, 0);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << display_name << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": malformed TOML: " << e.description();
    throw ConfigError(os.str());
  }
}

ConfigNode read_toml_file(const std::filesystem::path& file) {
  std::string text;
  try {
    // A regular file of bounded size: a FIFO would block a plain read forever,
    // /dev/zero or a huge file would fill memory.
    text = io::read_regular_file(file, io::kMaxTextFileBytes, "TOML file");
  } catch (const io::FileError& e) {
    throw ConfigError(file.string() + ": cannot read: " + e.reason());
  }
  return read_toml_text(text, file.string());
}

}  // namespace sailforce::host
