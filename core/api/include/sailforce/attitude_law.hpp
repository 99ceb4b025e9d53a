#pragma once
/// \file
/// The attitude (steering) law interface: the sail attitude as a function of the state, chosen by
/// name in the scenario's `[attitude] law` and provided by a plugin like a force model.

#include <sailforce/force_api_export.h>
#include <sailforce/plugin_context.hpp>

#include <Eigen/Core>

#include <array>
#include <string>

namespace sailforce {

/// Most switches one law may have (AttitudeLaw::switch_count()).
inline constexpr int kMaxLawSwitches = 4;

/// What a law may depend on, filled by the host at every right-hand-side call that needs the
/// attitude. GCRF, SI units.
struct AttitudeInput {
  double t_tt_s = 0.0;  ///< epoch, TT seconds since J2000.0
  Eigen::Vector3d r_gcrf_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_gcrf_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_hat_gcrf = Eigen::Vector3d::UnitX();  ///< sunlight direction, Sun → sail
  /// One entry per switch k < AttitudeLaw::switch_count(): 0 = decide from the geometry; ±1 =
  /// the side (sign of switching_function(in, k)) the host froze for this integration segment
  /// (switch events on). A law must give a continuous attitude on a frozen side, also a little
  /// past the switch, where the integrator's stages reach before the event is located.
  std::array<int, kMaxLawSwitches> branch{};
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
  /// Number of switches where the attitude jumps (inclination-change: cos u = 0; the optical
  /// locally optimal laws: the feathering threshold). 0 … kMaxLawSwitches; default 0.
  virtual int switch_count() const;
  /// Continuous function of the state whose sign selects the side of switch k (cos u for
  /// inclination-change); the host locates its zeros as events when `switch_events` is on.
  /// Default: 1.
  virtual double switching_function(const AttitudeInput& in, int k) const;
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
