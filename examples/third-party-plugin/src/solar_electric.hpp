#pragma once
/// \file
/// `thrust.solar-electric`: a solar-electric thruster, a constant thrust along the velocity (or
/// against it) while its solar arrays are lit.
///
/// Uses only the installed plugin API (<sailforce/...>); nothing here is sailforce-internal.
///
/// Model:
///   a = ±(T / m) ν v̂
/// with T the thrust (`thrust_mN`), m the spacecraft's `mass_kg`, v̂ the direction of the
/// velocity (GCRF) and ν the host's shadow factor (`EvalContext::shadow_factor`, of the scenario's
/// `[environment] shadow`: 1 in full Sun, 0 in umbra, 0 or in between in the penumbra), or ν = 1 with `sunlit_only =
/// false`. The thrust is proportional to the power the arrays receive; a constant tangential acceleration f on a
/// circular orbit of radius a changes it at da/dt = 2 f √(a³/μ) (Gauss's equation), which is what
/// sailforce's scripts/test-sdk.sh checks a run against.

#include <sailforce/config.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/force_model.hpp>
#include <sailforce/plugin_context.hpp>

#include <Eigen/Core>

namespace solar_electric {

/// The settings of one `[[forces]]` table with model = "thrust.solar-electric".
struct Settings {
  double thrust_n = 1e-3;   ///< `thrust_mN` (in mN in the scenario, default 1 mN), converted to N
  bool prograde = true;     ///< `direction` = "prograde" (along v) or "retrograde" (against v)
  bool sunlit_only = true;  ///< `sunlit_only`: scale the thrust by the shadow factor ν
  double mass_kg = 0.0;     ///< [spacecraft] mass_kg
};

/// Reads and checks the settings; throws sailforce::ConfigError (via cfg.fail) naming the key.
Settings parse_settings(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx);

/// The acceleration [m/s²] for velocity v [m/s] and shadow factor ν (zero when v = 0).
Eigen::Vector3d thrust_acceleration_mps2(const Settings& s, const Eigen::Vector3d& v_mps, double shadow_factor);

/// The force model the plugin exports.
class SolarElectricThrust final : public sailforce::ForceModel {
 public:
  SolarElectricThrust(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx);
  explicit SolarElectricThrust(const Settings& s) : s_(s) {}

  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override;
  /// Position and velocity come always; the shadow factor only when it gates the thrust.
  sailforce::EvalNeeds needs() const override;
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override;

  const Settings& settings() const { return s_; }

 private:
  Settings s_;  // const after construction: evaluations may run concurrently
};

}  // namespace solar_electric
