#pragma once
/// \file
/// Sail optical properties (McInnes' optical model, model.md §3 and §11), shared by every
/// radiation model: one parser, one set of presets.

#include <sailforce/config.hpp>

#include <string>

namespace sailforce::radiation {

/// Optical coefficients of one sail face (McInnes): all in [0, 1].
struct OpticalSide {
  double reflectivity = 1.0;          ///< r̃
  double specular_fraction = 1.0;     ///< s
  double emissivity = 0.0;            ///< ε
  double non_lambertian = 2.0 / 3.0;  ///< B (2/3 for a Lambertian surface)
};

/// A two-sided flat sail. The front (Sun-facing) has outward normal −n̂; the back +n̂.
struct OpticalSail {
  OpticalSide front;
  OpticalSide back;
  std::string preset = "custom";  ///< recorded in outputs
};

/// Thermal re-emission coefficient κ = (εf Bf − εb Bb)/(εf + εb); 0 when εf + εb = 0 (ideal set).
double kappa(const OpticalSail& sail);

/// Presets of model.md §11: "acs3" (recommended), "acs3-literal", "ideal". Throws
/// std::invalid_argument for another name.
OpticalSail optical_preset(const std::string& name);
/// Names of the presets, for messages.
const char* optical_preset_names();

/// SRP normal and transversal coefficients of Eqs. 4–5 (front lit), α = pitch in [0, π/2]:
/// N(α) = (1 + r̃f sf) cos²α + (1 − sf) r̃f Bf cos α + (1 − r̃f) κ cos α,
/// T(α) = (1 − r̃f sf) cos α sin α. In units of a_c/2.
double srp_normal_coefficient(const OpticalSail& sail, double pitch_rad);
double srp_transversal_coefficient(const OpticalSail& sail, double pitch_rad);

/// Reads the sail optics from the [spacecraft] table. `optics` is either a preset name
/// (`optics = "acs3"`) or a table `[spacecraft.optics]` with `preset` (default "acs3") and the
/// sub-tables `[spacecraft.optics.front]` / `[spacecraft.optics.back]`, whose keys
/// reflectivity, specular_fraction, emissivity, non_lambertian each override the preset.
/// Default when absent: "acs3". Values outside [0, 1] are refused naming the key.
OpticalSail parse_optical_sail(const ConfigView& spacecraft);

/// Characteristic acceleration a_c [m/s²] from [spacecraft]: either
/// `characteristic_acceleration_mm_s2`, or `mass_kg` and `sail_area_m2` (a_c = 2 S_sun A/(c m),
/// Eq. 6). Must be > 0.
double parse_characteristic_acceleration_mps2(const ConfigView& spacecraft);

}  // namespace sailforce::radiation
