#include <sailforce/host/spacecraft_keys.hpp>

#include <algorithm>

namespace sailforce::host {

const std::vector<std::string>& base_spacecraft_keys() {
  static const std::vector<std::string> keys = {"name",    "object_id",   "optics", "characteristic_acceleration_mm_s2",
                                                "mass_kg", "sail_area_m2"};
  return keys;
}

void check_spacecraft_keys(const ConfigView& spacecraft, const std::vector<std::string>& keys_read_by_models) {
  if (!spacecraft.valid()) return;
  std::vector<std::string> allowed = base_spacecraft_keys();
  for (const auto& k : keys_read_by_models)
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) allowed.push_back(k);
  for (const std::string& key : spacecraft.keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string rule = "unknown key";
    const std::string near = nearest_spelling(key, allowed);
    if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    // A plugin's own key (drag_coefficient) is valid only with its model in [[forces]].
    rule += "; valid keys: " + list + "; a model's own keys are valid only with that model in [[forces]]";
    spacecraft.fail(key, rule);
  }
}

}  // namespace sailforce::host
