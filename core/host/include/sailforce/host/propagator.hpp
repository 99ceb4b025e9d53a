#pragma once
/// \file
/// Right-hand side, the propagation loop (integrators from stepper.hpp) and event handling.

#include <sailforce/eval_context.hpp>
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/environment.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/stepper.hpp>

#include <array>
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

using State = std::array<double, 6>;  ///< r [m], v [m/s], GCRF

/// How a run ended (summary.json "status").
enum class RunStatus { kCompleted, kImpact, kMaxSteps, kStepUnderflow, kInterrupted, kModelError, kError };

/// `completed`, `impact`, `max_steps`, `step_underflow`, `interrupted`, `model_error`, `error`.
std::string_view to_string(RunStatus status);

/// One force model in use, with where it came from (for messages and outputs).
struct ForceTerm {
  std::string model;  ///< scenario model name
  std::string plugin, plugin_version, file, build_id;
  ModelPtr instance;
};

/// A model threw or returned a non-finite acceleration: names plugin, model, epoch and state.
class ForceEvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The state is below the impact radius (Earth radius + min_altitude_km), where the force models
/// are not evaluated: below the surface a model may throw or return NaN, which would turn an
/// impact into a "model_error". propagate() shortens the step and ends the run with "impact".
class BelowImpactRadius : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The equations of motion: Σ model accelerations at (t, r, v), with the attitude from the law.
class Dynamics {
 public:
  Dynamics(const std::vector<ForceTerm>& forces, const AttitudeLaw& law, const EnvironmentSettings& env, double t0_tt_s,
           double tt_minus_utc_s, double duration_s);

  /// Full evaluation context at time t [s from the start] and state x (every member, for
  /// diagnostics and `sailprop eval`). Uses the frozen shadow/branch modes when set.
  EvalContext context(double t_s, const State& x) const { return context(t_s, x, EvalNeeds::kAll); }
  /// The context with only the members in `needs` filled (the others keep their defaults).
  EvalContext context(double t_s, const State& x, EvalNeeds needs) const;
  /// The union of the composed models' needs: what each right-hand-side call fills.
  EvalNeeds needs() const { return needs_; }
  AttitudeInput attitude_input(double t_s, const State& x) const;
  /// dx/dt. Throws ForceEvaluationError, or BelowImpactRadius (before any model is called) when
  /// |r| < the impact radius.
  void operator()(const State& x, State& dxdt, double t_s) const;
  /// Radius [m] below which operator() calls no model (default: the Earth's surface).
  void set_impact_radius(double r_m) { impact_radius_m_ = r_m; }
  double impact_radius() const { return impact_radius_m_; }

  /// Continuous shadow function (> 0 sunlit, < 0 inside the penumbra cone) at t, x.
  double shadow_function(double t_s, const State& x) const;
  /// Switching function k < law_switch_count() of the law at t, x (with the frozen branches).
  double switching_function(double t_s, const State& x, int k) const;
  int law_switch_count() const;
  bool shadow_enabled() const { return env_.shadow != Shadow::kNone; }

  /// Mode freezing for event-located integration: -1 = decide from geometry.
  void freeze_sunlit(int sunlit) { frozen_sunlit_ = sunlit; }
  void freeze_branch(int k, int side) { frozen_branch_[static_cast<std::size_t>(k)] = side; }
  int frozen_sunlit() const { return frozen_sunlit_; }
  int frozen_branch(int k) const { return frozen_branch_[static_cast<std::size_t>(k)]; }

  double t0_tt_s() const { return t0_tt_s_; }
  /// Earth → Sun vector [m], GCRF, at t [s from the start], from the run's Sun table.
  Eigen::Vector3d sun_gcrf_m(double t_s) const;
  double tt_minus_utc_s() const { return tt_minus_utc_s_; }
  const std::vector<ForceTerm>& forces() const { return forces_; }
  const AttitudeLaw& law() const { return law_; }

 private:
  // context()'s body, defined inline in propagator.cpp so that operator() saves the call and the
  // copy through its return slot on every right-hand side.
  EvalContext make_context(double t_s, const State& x, EvalNeeds needs) const;
  const std::vector<ForceTerm>& forces_;
  const AttitudeLaw& law_;
  EnvironmentSettings env_;
  double t0_tt_s_, tt_minus_utc_s_;
  SunTable sun_;
  EarthRotation earth_;
  // TT − UTC by leap-second interval over the arc: an epoch outside it is checked against the
  // time scales (an "error" status past 2100 even when no model reads the Earth's rotation).
  astro::TtUtcOffsets utc_offsets_;
  EvalNeeds needs_ = EvalNeeds::kNone;
  int frozen_sunlit_ = -1;
  std::array<int, kMaxLawSwitches> frozen_branch_{};
  double impact_radius_m_;
};

/// Integrator settings ([propagation]).
struct PropagationSettings {
  Integrator integrator = Integrator::kDp54;
  double rel_tol = 1e-12;
  double abs_tol = 1e-9;  ///< SI: m for position, m/s for velocity (1e-12 km = 1e-9 m)
  double duration_s = 86400.0;
  double output_step_s = 60.0;  ///< 0: output at every integrator step
  double initial_step_s = 10.0;
  bool shadow_events = false;  ///< locate shadow entry/exit as events (mode frozen per segment)
  bool switch_events = false;  ///< locate steering-law switches as events
  long long max_steps = 20'000'000;
  double min_step_s = 1e-7;
  double min_altitude_m = 0.0;  ///< below this the run ends with status "impact"
};

struct PropagationResult {
  /// kModelError: a model threw or returned NaN/Inf (the message names model, plugin, epoch and
  /// state); kError: anything else that threw during the run, e.g. an epoch outside the time scales.
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  double t_end_s = 0.0;
  State x_end{};
  long long steps = 0;
  long long evaluations = 0;
  long long events = 0;
  double wall_time_s = 0.0;
};

using OutputCallback = std::function<void(double t_s, const State& x)>;

/// Integrates from t = 0 to duration. Calls `on_output` at t = 0, every output_step_s (by dense
/// output / interpolation: steps are never clamped to the output grid) and at the end. Never
/// throws for numerical trouble or model faults: the status says what ended the run.
PropagationResult propagate(Dynamics& dynamics, const State& x0, const PropagationSettings& settings,
                            const OutputCallback& on_output, const std::atomic<bool>* stop = nullptr);

}  // namespace sailforce::host
