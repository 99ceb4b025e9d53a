// dp54: Boost.Odeint's Dormand–Prince 5(4) with its own dense output (the continuous extension
// of MATLAB's ode45).
#include "methods.hpp"
#include "odeint_common.hpp"

namespace sailforce::host::steppers {
namespace {

class Dp54 final : public Stepper {
 public:
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<StepperState>, Checker>;
  Dp54(double abs_tol, double rel_tol) : dense_(Controlled(Checker(abs_tol, rel_tol, 1.0, 0.0))) {}
  void initialize(const StepperState& x, double t, double dt) override { dense_.initialize(x, t, dt); }
  bool do_step(const StepperRhs& sys, double min_step) override {
    try {
      dense_.do_step(std::ref(sys));
    } catch (const odeint::step_adjustment_error&) {
      return false;
    }
    return dense_.current_time() - dense_.previous_time() >= min_step;
  }
  void calc_state(double t, StepperState& x) const override { dense_.calc_state(t, x); }
  const StepperState& current_state() const override { return dense_.current_state(); }
  double current_time() const override { return dense_.current_time(); }
  double previous_time() const override { return dense_.previous_time(); }
  double current_dt() const override { return dense_.current_time_step(); }

 private:
  mutable odeint::dense_output_runge_kutta<Controlled> dense_;
};

}  // namespace

std::unique_ptr<Stepper> make_dp54(const StepperTolerances& tol) {
  return std::make_unique<Dp54>(tol.abs_tol, tol.rel_tol);
}

}  // namespace sailforce::host::steppers
