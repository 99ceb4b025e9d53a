#pragma once
/// \file
/// The attitude (steering) law interface: the sail attitude as a function of the state, chosen by
/// name in the scenario's `[attitude] law` and provided by a plugin like a force model.

#include <sailforce/force_api_export.h>
#include <sailforce/plugin_context.hpp>

#include <Eigen/Core>

#include <string>

namespace sailforce {

/// What a law may depend on, filled by the host at every right-hand-side call that needs the
/// attitude. GCRF, SI units.
struct AttitudeInput {
  double t_tt_s = 0.0;  ///< epoch, TT seconds since J2000.0
  Eigen::Vector3d r_gcrf_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_gcrf_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_hat_gcrf = Eigen::Vector3d::UnitX();  ///< sunlight direction, Sun → sail
  /// For laws with a switch: 0 = decide from the geometry; ±1 = the branch the host froze for
  /// this integration segment (switch events on).
  int branch = 0;
};

/// A steering law. Constructed once from its `[attitude]` table (throw ConfigError on bad
/// settings), then evaluated many times: const, no call-order state, and safe to call
/// concurrently on one instance (sweeps share composed laws across threads).
class SAILFORCE_FORCE_API AttitudeLaw {
 public:
  AttitudeLaw() = default;
  AttitudeLaw(const AttitudeLaw&) = delete;
  AttitudeLaw& operator=(const AttitudeLaw&) = delete;
  virtual ~AttitudeLaw();  // defined in force_api: one vtable, one type_info

  /// rot_gcrf_from_body; its third column is the sail normal n̂ (n̂·ŝ ≥ 0 for Sun-facing laws).
  virtual Eigen::Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const = 0;
  /// The sail normal n̂ alone, for evaluations whose models read nothing else
  /// (EvalNeeds::kSailNormal): must equal rot_gcrf_from_body(in).col(2) bit for bit. Default:
  /// exactly that; override it when the normal is cheaper than the whole frame.
  virtual Eigen::Vector3d normal_gcrf(const AttitudeInput& in) const;
  /// True for laws with a discontinuous switch (inclination-change at cos u = 0). Default: none.
  virtual bool has_switch() const;
  /// Continuous function whose sign selects the branch (cos u for inclination-change); the host
  /// locates its zeros as events when `switch_events` is on. Default: 1.
  virtual double switching_function(const AttitudeInput& in) const;
  /// The scenario name of the law (`orbit-raising`), for logs and outputs.
  virtual std::string name() const = 0;
};

/// Host services for a law being created: those of a force model (PluginContext: logger,
/// `[spacecraft]`, data directories; `model_name` is the law's name) and the run's span, which a
/// law reading a profile needs to convert times and to check that it covers the whole run.
/// Valid during the factory call only: copy what you keep.
struct SAILFORCE_FORCE_API LawContext : PluginContext {
  double t0_tt_s = 0.0;     ///< scenario epoch, TT seconds since J2000.0
  double duration_s = 0.0;  ///< the run's length [s]
};

}  // namespace sailforce
