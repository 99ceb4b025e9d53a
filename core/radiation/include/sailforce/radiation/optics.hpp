#pragma once
/// \file
/// Sail optical properties (McInnes' optical model, model.md §3 and §11), shared by every
/// radiation model: one parser, one set of presets.

#include <sailforce/config.hpp>
#include <sailforce/spacecraft.hpp>

#include <string>

namespace sailforce::radiation {

// The optics types are the plugin API's (sailforce/spacecraft.hpp), so that the host can hand
// them to plugins in the typed Spacecraft; the math here keeps its names for them.
using sailforce::OpticalSail;
using sailforce::OpticalSide;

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

/// The typed [spacecraft] (what the host hands plugins): optics as parse_optical_sail();
/// `mass_kg` and `sail_area_m2`, each > 0 when given; a_c from
/// `characteristic_acceleration_mm_s2` (> 0; not together with mass or area) or from both mass
/// and area (a_c = 2 S_sun A/(c m), Eq. 6). Errors name the key.
Spacecraft parse_spacecraft(const ConfigView& spacecraft);

/// The a_c of `craft` [m/s²] for a model that needs it; when the scenario gives neither form
/// completely, throws ConfigError through `spacecraft` (the table as written) naming the key to add.
double characteristic_acceleration_mps2(const Spacecraft& craft, const ConfigView& spacecraft);

}  // namespace sailforce::radiation
