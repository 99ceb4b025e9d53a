#include <sailforce/host/toml_reader.hpp>

#include <toml++/toml.h>

#include <fstream>
#include <sstream>

namespace sailforce::host {
namespace {

SourcePosition position_of(const toml::node& n, const std::string& file) {
  return SourcePosition{file, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
}

ConfigNode convert(const toml::node& n, const std::string& file) {
  const SourcePosition pos = position_of(n, file);
  if (const auto* t = n.as_table()) {
    ConfigNode out = ConfigNode::table(pos);
    for (const auto& [k, v] : *t) out.set(std::string(k.str()), convert(v, file));
    return out;
  }
  if (const auto* a = n.as_array()) {
    ConfigNode out = ConfigNode::array(pos);
    for (const auto& v : *a) out.push_back(convert(v, file));
    return out;
  }
  if (const auto* v = n.as_string()) return ConfigNode::string(v->get(), pos);
  if (const auto* v = n.as_integer()) return ConfigNode::integer(v->get(), pos);
  if (const auto* v = n.as_floating_point()) return ConfigNode::number(v->get(), pos);
  if (const auto* v = n.as_boolean()) return ConfigNode::boolean(v->get(), pos);
  // Dates and times: keep their TOML text so that keys expecting a string can say what they got.
  std::ostringstream os;
  if (const auto* v = n.as_date()) os << *v;
  else if (const auto* v = n.as_time()) os << *v;
  else if (const auto* v = n.as_date_time()) os << *v;
  return ConfigNode::string(os.str(), pos);
}

}  // namespace

ConfigNode read_toml_text(std::string_view text, const std::string& display_name) {
  try {
    toml::table t = toml::parse(text, display_name);
    ConfigNode root = convert(t, display_name);
    return root;
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << display_name << ":" << e.source().begin.line << ":" << e.source().begin.column
       << ": malformed TOML: " << e.description();
    throw ConfigError(os.str());
  }
}

ConfigNode read_toml_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot read scenario file");
  std::ostringstream buf;
  buf << in.rdbuf();
  ConfigNode root = read_toml_text(buf.str(), file.string());
  return root;
}

}  // namespace sailforce::host
