#pragma once
// What the steppers with an interpolant of their own (rkf78, rk8pd) share: the last accepted step,
// from (t0, x0, f0) to (t1, x1, f1), the Stepper accessors over it, and exact_state() at either
// end. Inside the step the interpolant's velocity is an order or more below the step's accuracy,
// so a restart (an event) or the final state there takes a real step of the method from t0
// instead: each method's restep().
#include "methods.hpp"

namespace sailforce::host::steppers {

class LastStepStepper : public Stepper {
 public:
  void exact_state(const StepperRhs& sys, double t, StepperState& x) final {
    if (t == t1_) {
      x = x1_;
    } else if (t == t0_) {
      x = x0_;
    } else {
      restep(sys, t, x);
    }
  }
  const StepperState& current_state() const final { return x1_; }
  double current_time() const final { return t1_; }
  double previous_time() const final { return t0_; }
  double current_dt() const final { return dt_; }

 protected:
  /// The state at t inside the last step, from one step of the method from (t0, x0).
  virtual void restep(const StepperRhs& sys, double t, StepperState& x) = 0;

  StepperState x0_{}, f0_{}, x1_{}, f1_{};
  double t0_ = 0, t1_ = 0, dt_ = 0;
};

}  // namespace sailforce::host::steppers
