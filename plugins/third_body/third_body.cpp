#include "third_body.hpp"

#include <string>

namespace sailforce::third_body {

ThirdBodySettings parse_third_body_settings(const ConfigView& cfg) {
  cfg.allow_only({"model", "bodies"});
  ThirdBodySettings s;
  if (!cfg.has("bodies")) return s;
  const ConfigNode* node = cfg.node()->find("bodies");
  if (node->kind() != ConfigNode::Kind::kArray)
    cfg.fail("bodies", "must be an array of names, e.g. [\"sun\", \"moon\"]");
  if (node->items().empty()) cfg.fail("bodies", "must name at least one body of \"sun\", \"moon\"");
  s.sun = s.moon = false;
  for (const ConfigNode& item : node->items()) {
    if (item.kind() != ConfigNode::Kind::kString)
      cfg.fail("bodies", std::string("each entry must be a string, got ") + ConfigNode::kind_name(item.kind()));
    const std::string& name = item.as_string();
    bool* flag = name == "sun" ? &s.sun : name == "moon" ? &s.moon : nullptr;
    if (!flag) cfg.fail("bodies", "unknown body \"" + name + "\"; valid: \"sun\", \"moon\"");
    if (*flag) cfg.fail("bodies", "\"" + name + "\" is listed twice");
    *flag = true;
  }
  return s;
}

}  // namespace sailforce::third_body
