// The integrators: the one table that `[propagation] integrator` is read from and built by.
#include <sailforce/host/stepper.hpp>

#include "methods.hpp"

#include <stdexcept>
#include <string>

namespace sailforce::host {

const std::vector<StepperMethod>& stepper_methods() {
  static const std::vector<StepperMethod> table = {
      {Integrator::kDp54, "dp54", "Dormand-Prince 5(4), Boost.Odeint, its continuous extension (MATLAB's ode45)",
       steppers::make_dp54},
      {Integrator::kRk8pd, "rk8pd", "Prince-Dormand 8(9), GSL, degree-8 Hermite output", steppers::make_rk8pd},
      {Integrator::kRkf78, "rkf78", "Fehlberg 7(8), Boost.Odeint, quintic Hermite output", steppers::make_rkf78},
  };
  return table;
}

const std::vector<ChoiceOption<Integrator>>& integrator_options() {
  static const std::vector<ChoiceOption<Integrator>> options = [] {
    std::vector<ChoiceOption<Integrator>> out;
    for (const auto& m : stepper_methods()) out.push_back({m.name, m.id});
    return out;
  }();
  return options;
}

// Every enumerator has a row (a test walks the enum through both functions).
std::string_view to_string(Integrator method) {
  for (const auto& m : stepper_methods())
    if (m.id == method) return m.name;
  return "?";
}

std::unique_ptr<Stepper> make_stepper(Integrator method, const StepperTolerances& tolerances) {
  for (const auto& m : stepper_methods())
    if (m.id == method) return m.make(tolerances);
  // Only a value cast from outside the enum gets here: a bug, never silently another method.
  throw std::invalid_argument("no integrator with enumerator " + std::to_string(static_cast<int>(method)));
}

}  // namespace sailforce::host
