// The integrators by name: the one table that `[propagation] integrator` is looked up in.
#include <sailforce/config.hpp>
#include <sailforce/host/stepper.hpp>

#include "methods.hpp"

namespace sailforce::host {
namespace {

std::string valid_list() {
  std::string list;
  for (const auto& m : stepper_methods()) list += (list.empty() ? "" : ", ") + std::string(m.name);
  return list;
}

// "must be one of: ..." and the nearest name, as ConfigView::choice words it.
std::string unknown_rule(std::string_view name) {
  std::string rule = "must be one of: " + valid_list();
  const std::string near = nearest_spelling(name, stepper_names());
  if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
  return rule;
}

}  // namespace

const std::vector<StepperMethod>& stepper_methods() {
  static const std::vector<StepperMethod> table = {
      {"dp54", "Dormand-Prince 5(4), Boost.Odeint, its continuous extension (MATLAB's ode45)", steppers::make_dp54},
      {"rk8pd", "Prince-Dormand 8(9), GSL, degree-8 Hermite output", steppers::make_rk8pd},
      {"rkf78", "Fehlberg 7(8), Boost.Odeint, quintic Hermite output", steppers::make_rkf78},
  };
  return table;
}

std::vector<std::string> stepper_names() {
  std::vector<std::string> out;
  for (const auto& m : stepper_methods()) out.emplace_back(m.name);
  return out;
}

std::unique_ptr<Stepper> make_stepper(std::string_view name, const StepperTolerances& tolerances) {
  for (const auto& m : stepper_methods())
    if (m.name == name) return m.make(tolerances);
  throw UnknownStepper("integrator \"" + std::string(name) + "\": " + unknown_rule(name));
}

std::string stepper_name(const ConfigView& p, std::string_view key, std::string_view fallback) {
  const std::string name = p.text_or(key, fallback);
  for (const auto& m : stepper_methods())
    if (m.name == name) return name;
  p.fail(key, unknown_rule(name));
}

}  // namespace sailforce::host
