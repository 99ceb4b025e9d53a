// rkf78: Boost.Odeint's Fehlberg 7(8) controlled stepper (the 8th-order solution is propagated)
// with quintic Hermite interpolation on position (r, v, a at both ends of the step) for output and
// event location: O(h⁶) in position, well below the step's own error at these tolerances.
#include "last_step.hpp"
#include "odeint_common.hpp"

#include <cmath>

namespace sailforce::host::steppers {
namespace {

class Rkf78 final : public LastStepStepper {
 public:
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<StepperState>, Checker>;
  Rkf78(double abs_tol, double rel_tol) : ctrl_(Checker(abs_tol, rel_tol, 1.0, 0.0)) {}
  void initialize(const StepperState& x, double t, double dt) override {
    x1_ = x;
    t1_ = t;
    dt_ = dt;
    have_deriv_ = false;
  }
  bool do_step(const StepperRhs& sys, double min_step) override {
    if (!have_deriv_) {
      sys(x1_, f1_, t1_);
      have_deriv_ = true;
    }
    x0_ = x1_;
    f0_ = f1_;
    t0_ = t1_;
    StepperState x = x1_;
    double t = t1_;
    for (int tries = 0; tries < 500; ++tries) {
      if (std::abs(dt_) < min_step) return false;
      if (ctrl_.try_step(std::ref(sys), x, f0_, t, dt_) == odeint::success) {
        x1_ = x;
        t1_ = t;
        sys(x1_, f1_, t1_);
        return true;
      }
    }
    return false;
  }
  void calc_state(double t, StepperState& x) const override {
    const double h = t1_ - t0_;
    const double th = h == 0.0 ? 0.0 : (t - t0_) / h;
    const double t2 = th * th, t3 = t2 * th, t4 = t3 * th, t5 = t4 * th;
    // Quintic Hermite basis on [0, 1] (value, slope, curvature at each end) and derivatives.
    const double h0 = 1 - 10 * t3 + 15 * t4 - 6 * t5, h1 = th - 6 * t3 + 8 * t4 - 3 * t5,
                 h2 = 0.5 * t2 - 1.5 * t3 + 1.5 * t4 - 0.5 * t5, h3 = 0.5 * t3 - t4 + 0.5 * t5,
                 h4 = -4 * t3 + 7 * t4 - 3 * t5, h5 = 10 * t3 - 15 * t4 + 6 * t5;
    const double d0 = -30 * t2 + 60 * t3 - 30 * t4, d1 = 1 - 18 * t2 + 32 * t3 - 15 * t4,
                 d2 = th - 4.5 * t2 + 6 * t3 - 2.5 * t4, d3 = 1.5 * t2 - 4 * t3 + 2.5 * t4,
                 d4 = -12 * t2 + 28 * t3 - 15 * t4, d5 = 30 * t2 - 60 * t3 + 30 * t4;
    for (int k = 0; k < 3; ++k) {
      const double p0 = x0_[k], v0 = x0_[k + 3], a0 = f0_[k + 3];
      const double p1 = x1_[k], v1 = x1_[k + 3], a1 = f1_[k + 3];
      x[k] = h0 * p0 + h1 * h * v0 + h2 * h * h * a0 + h3 * h * h * a1 + h4 * h * v1 + h5 * p1;
      x[k + 3] =
          h == 0.0 ? v0 : (d0 * p0 + d1 * h * v0 + d2 * h * h * a0 + d3 * h * h * a1 + d4 * h * v1 + d5 * p1) / h;
    }
  }

 private:
  // The velocity of the Hermite interpolant (its derivative) is only O(h⁵), ~1e-6..1e-5 m/s for
  // 100 s LEO steps, far above the step tolerance: restarting from it (events) or reporting it as
  // the final state would cost much more than the step's error. Re-step from the start instead.
  void restep(const StepperRhs& sys, double t, StepperState& x) override {
    ctrl_.stepper().do_step(std::ref(sys), x0_, f0_, t0_, x, t - t0_);
  }

  Controlled ctrl_;
  bool have_deriv_ = false;
};

}  // namespace

std::unique_ptr<Stepper> make_rkf78(const StepperTolerances& tol) {
  return std::make_unique<Rkf78>(tol.abs_tol, tol.rel_tol);
}

}  // namespace sailforce::host::steppers
