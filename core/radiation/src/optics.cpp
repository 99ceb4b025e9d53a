#include <sailforce/radiation/optics.hpp>

#include <sailforce/constants.hpp>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace sailforce::radiation {

double kappa(const OpticalSail& sail) {
  const double eps_sum = sail.front.emissivity + sail.back.emissivity;
  // Ideal set: εf = εb = 0 makes κ = 0/0; no emission, so κ := 0 (model.md §4.6).
  if (eps_sum <= 0.0) return 0.0;
  return (sail.front.emissivity * sail.front.non_lambertian - sail.back.emissivity * sail.back.non_lambertian) /
         eps_sum;
}

const char* optical_preset_names() { return "acs3, acs3-literal, ideal"; }

OpticalSail optical_preset(const std::string& name) {
  // model.md §11: {r̃, s, ε, B} per side.
  if (name == "acs3") return {{0.90, 0.74, 0.03, 0.79}, {0.43, 0.23, 0.60, 0.67}, "acs3"};
  if (name == "acs3-literal") return {{0.90, 0.74, 0.79, 0.03}, {0.43, 0.23, 0.67, 0.60}, "acs3-literal"};
  if (name == "ideal") return {{1.0, 1.0, 0.0, 2.0 / 3.0}, {1.0, 1.0, 0.0, 2.0 / 3.0}, "ideal"};
  throw std::invalid_argument("unknown optics preset \"" + name + "\"; valid: " + optical_preset_names());
}

double srp_normal_coefficient(const OpticalSail& sail, double pitch_rad) {
  const auto& f = sail.front;
  const double c = std::cos(pitch_rad);
  return (1.0 + f.reflectivity * f.specular_fraction) * c * c +
         (1.0 - f.specular_fraction) * f.reflectivity * f.non_lambertian * c + (1.0 - f.reflectivity) * kappa(sail) * c;
}

double srp_transversal_coefficient(const OpticalSail& sail, double pitch_rad) {
  const auto& f = sail.front;
  return (1.0 - f.reflectivity * f.specular_fraction) * std::cos(pitch_rad) * std::sin(pitch_rad);
}

namespace {

void read_side(const ConfigView& side, OpticalSide& out) {
  if (!side.valid()) return;
  side.allow_only({"reflectivity", "specular_fraction", "emissivity", "non_lambertian"});
  const auto read = [&](std::string_view key, double& field) {
    if (!side.has(key)) return;
    const double v = side.number(key);
    side.require(v >= 0.0 && v <= 1.0, key, "must be in [0, 1]");
    field = v;
  };
  read("reflectivity", out.reflectivity);
  read("specular_fraction", out.specular_fraction);
  read("emissivity", out.emissivity);
  read("non_lambertian", out.non_lambertian);
}

OpticalSail preset_or_fail(const ConfigView& cfg, std::string_view key, const std::string& name) {
  try {
    return optical_preset(name);
  } catch (const std::invalid_argument&) {
    cfg.fail(key, std::string("unknown optics preset; valid: ") + optical_preset_names());
  }
}

}  // namespace

OpticalSail parse_optical_sail(const ConfigView& spacecraft) {
  if (!spacecraft.valid() || !spacecraft.has("optics")) return optical_preset("acs3");
  const ConfigNode* node = spacecraft.node()->find("optics");
  if (node->kind() == ConfigNode::Kind::kString) return preset_or_fail(spacecraft, "optics", node->as_string());
  const ConfigView optics = spacecraft.child("optics");  // fails unless a table
  optics.allow_only({"preset", "front", "back"});
  OpticalSail sail = preset_or_fail(optics, "preset", optics.text_or("preset", "acs3"));
  const bool overridden = optics.has("front") || optics.has("back");
  read_side(optics.child("front"), sail.front);
  read_side(optics.child("back"), sail.back);
  if (overridden) sail.preset += "+custom";
  return sail;
}

Spacecraft parse_spacecraft(const ConfigView& spacecraft) {
  Spacecraft craft;
  craft.optics = parse_optical_sail(spacecraft);
  const auto positive = [&](const char* key) -> std::optional<double> {
    if (!spacecraft.has(key)) return std::nullopt;
    const double v = spacecraft.number(key);
    spacecraft.require(v > 0.0, key, "must be > 0");
    return v;
  };
  const std::optional<double> ac_mm = positive("characteristic_acceleration_mm_s2");
  craft.mass_kg = positive("mass_kg");
  craft.sail_area_m2 = positive("sail_area_m2");
  if (ac_mm) {
    spacecraft.require(!craft.mass_kg && !craft.sail_area_m2, "characteristic_acceleration_mm_s2",
                       "give either characteristic_acceleration_mm_s2 or mass_kg and sail_area_m2, not both");
    craft.characteristic_acceleration_mps2 = *ac_mm * 1e-3;
  } else if (craft.mass_kg && craft.sail_area_m2) {
    // Eq. 6: a_c = 2 S_sun / (c σ), σ = m / A.
    craft.characteristic_acceleration_mps2 =
        2.0 * kSolarFlux1Au_wpm2 * *craft.sail_area_m2 / (kSpeedOfLight_mps * *craft.mass_kg);
  }
  return craft;
}

double characteristic_acceleration_mps2(const Spacecraft& craft, const ConfigView& spacecraft) {
  if (craft.characteristic_acceleration_mps2) return *craft.characteristic_acceleration_mps2;
  // Half of the mass-and-area form names the other half; nothing names the shorter form.
  if (craft.mass_kg) spacecraft.fail("sail_area_m2", "missing (required key)");
  if (craft.sail_area_m2) spacecraft.fail("mass_kg", "missing (required key)");
  spacecraft.fail("characteristic_acceleration_mm_s2",
                  "missing: give characteristic_acceleration_mm_s2, or mass_kg and sail_area_m2");
}

}  // namespace sailforce::radiation
