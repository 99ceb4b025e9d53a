#pragma once
/// \file
/// The integrators behind propagate(): one interface, one factory per method, looked up by the
/// scenario's `[propagation] integrator` name. The methods live in core/host/src/steppers/, one
/// file each; the table of names is stepper_registry.cpp.

#include <sailforce/config.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// The shipped integrators ([propagation] integrator), each one entry of stepper_methods().
enum class Integrator {
  kDp54,   ///< "dp54": Dormand–Prince 5(4), Boost.Odeint
  kRk8pd,  ///< "rk8pd": Prince–Dormand 8(9), GSL
  kRkf78,  ///< "rkf78": Fehlberg 7(8), Boost.Odeint
};

using StepperState = std::array<double, 6>;  ///< r [m], v [m/s]: the propagator's State
/// dx/dt = f(x, t). May throw (a model fault, the impact radius): the stepper lets it through
/// and keeps its last accepted step, so the caller can restart from it.
using StepperRhs = std::function<void(const StepperState& x, StepperState& dxdt, double t)>;

/// Error control of every method: per component |err| ≤ abs_tol + rel_tol·|x| (MATLAB's ode45).
struct StepperTolerances {
  double abs_tol = 1e-9;
  double rel_tol = 1e-12;
};

/// What the propagation loop needs of an adaptive integrator with dense output: accepted steps,
/// the state anywhere inside the last step (output grid, event location) and a restart (events,
/// impact approach). Evaluations are counted by the caller through the right-hand side it passes.
class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Start (or restart, after an event) at (t, x) with the trial step dt; forgets earlier steps.
  virtual void initialize(const StepperState& x, double t, double dt) = 0;
  /// One accepted step; false if the step size fell below min_step (0 while the propagator
  /// shortens steps towards an impact on purpose).
  virtual bool do_step(const StepperRhs& sys, double min_step) = 0;
  /// Dense output: the state at t in [previous_time, current_time], without evaluations.
  virtual void calc_state(double t, StepperState& x) const = 0;
  /// The state at t in [previous_time, current_time] as accurate as a step of the method, for the
  /// end state and event restarts (default: the interpolant, when that is as accurate).
  virtual void exact_state(const StepperRhs&, double t, StepperState& x) { calc_state(t, x); }
  virtual const StepperState& current_state() const = 0;
  virtual double current_time() const = 0;
  virtual double previous_time() const = 0;
  /// The next trial step.
  virtual double current_dt() const = 0;
};

using StepperFactory = std::unique_ptr<Stepper> (*)(const StepperTolerances&);

/// One entry of the table: the method, its scenario name, a one-line description and the factory.
struct StepperMethod {
  Integrator id;
  std::string_view name;
  std::string_view description;
  StepperFactory make;
};

/// Every method, sorted by name.
const std::vector<StepperMethod>& stepper_methods();
/// The scenario names of the methods, in the table's order (for ConfigView::choice).
const std::vector<ChoiceOption<Integrator>>& integrator_options();
/// The scenario name of a method (summary.json, `sailprop run`).
std::string_view to_string(Integrator method);
std::unique_ptr<Stepper> make_stepper(Integrator method, const StepperTolerances& tolerances);

}  // namespace sailforce::host
