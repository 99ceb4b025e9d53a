#pragma once
/// \file
/// The spacecraft as every model and law sees it: the scenario's [spacecraft] table, read and
/// checked once by the host and handed to plugins in PluginContext::craft, so that no two
/// plugins can read the same key differently.

#include <optional>
#include <string>

namespace sailforce {

/// Optical coefficients of one sail face (McInnes' optical model, model.md §3): all in [0, 1].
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
  std::string preset = "custom";  ///< recorded in outputs ("acs3", "acs3+custom", ...)
};

/// [spacecraft]: the host's keys, parsed and range-checked (share/scenarios/README.md). Keys a
/// plugin adds for itself (`drag_coefficient`) stay in the PluginContext::spacecraft view.
struct Spacecraft {
  std::optional<double> mass_kg;       ///< `mass_kg`, > 0, when given
  std::optional<double> sail_area_m2;  ///< `sail_area_m2`, > 0, when given
  /// a_c at 1 AU [m/s²] (paper Eq. 6): `characteristic_acceleration_mm_s2`, or 2 S⊕ A/(c m) from
  /// mass and area; absent when neither form is complete (a model that needs it refuses the
  /// scenario: radiation::characteristic_acceleration_mps2).
  std::optional<double> characteristic_acceleration_mps2;
  OpticalSail optics;  ///< `optics` (a preset, or a table of overrides); the host fills "acs3" when absent
};

}  // namespace sailforce
