// rk8pd: GSL's Prince–Dormand 8(9) (gsl_odeiv2_step_rk8pd, 13 stages, the 8th-order solution
// propagated) under GSL's standard step control (gsl_odeiv2_control_y_new: per component
// |err| ≤ abs_tol + rel_tol·|x|, the tolerance of dp54 and rkf78).
//
// GSL gives no dense output for rk8pd, and its stages are private to the library. The interpolant
// here is a Hermite polynomial of degree 8 in position through three nodes, each with position,
// velocity and acceleration (the last from the right-hand side, which every step evaluates at its
// end anyway): the two ends of the step and the start of the step before, when the integration ran
// through it without a restart. Its error is O(h⁹) in position and, from its derivative, O(h⁸) in
// velocity: the order of the method's own step, where a quintic Hermite on the step ends
// (rkf78's) is O(h⁶). The back node costs no evaluation. After initialize() (the start, every
// event restart, the impact approach) there is no back node: the first step then takes one extra
// rk8pd half step from its start for a midpoint node (13 evaluations per restart), which is as
// accurate as the step itself. Across a restart the dynamics may change (a shadow or switch
// event), so a node from before it is never used.
#include "last_step.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <exception>
#include <new>
#include <stdexcept>

namespace sailforce::host::steppers {
namespace {

// GSL calls a C function; an exception must not unwind through the library's frames. It is kept
// here, GSL is told the evaluation failed, and the stepper rethrows it once GSL has returned.
struct RhsCall {
  const StepperRhs* sys = nullptr;
  std::exception_ptr error;
};

int rhs_trampoline(double t, const double y[], double dydt[], void* params) {
  auto* call = static_cast<RhsCall*>(params);
  try {
    StepperState x, dx;
    for (int k = 0; k < 6; ++k) x[k] = y[k];
    (*call->sys)(x, dx, t);
    for (int k = 0; k < 6; ++k) dydt[k] = dx[k];
    return GSL_SUCCESS;
  } catch (...) {
    call->error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

/// Confluent (Hermite) Newton form in s = (t − t0)/h over three nodes, each taken three times
/// (value, first and second derivative in s), for one coordinate.
struct Hermite8 {
  double z[9]{};  // the nodes, each three times
  double c[9]{};  // the Newton coefficients (divided differences f[z0..zj])

  void fit(const double node[3], const double p[3], const double dp[3], const double d2p[3]) {
    double d[9];
    for (int i = 0; i < 9; ++i) {
      z[i] = node[i / 3];
      d[i] = p[i / 3];
    }
    c[0] = d[0];
    for (int j = 1; j < 9; ++j) {
      // After the pass, d[i] = f[z_i .. z_{i+j}]; on a repeated node it is f^(j)(z)/j!.
      for (int i = 0; i + j < 9; ++i) {
        if (z[i + j] == z[i])
          d[i] = j == 1 ? dp[i / 3] : 0.5 * d2p[i / 3];
        else
          d[i] = (d[i + 1] - d[i]) / (z[i + j] - z[i]);
      }
      c[j] = d[0];
    }
  }
  // Value and derivative in s at s (Horner on the Newton form).
  void eval(double s, double& p, double& dp) const {
    p = c[8];
    dp = 0.0;
    for (int j = 7; j >= 0; --j) {
      dp = dp * (s - z[j]) + p;
      p = p * (s - z[j]) + c[j];
    }
  }
};

class Rk8pd final : public LastStepStepper {
 public:
  explicit Rk8pd(const StepperTolerances& tol)
      : step_(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 6)),
        control_(gsl_odeiv2_control_y_new(tol.abs_tol, tol.rel_tol)) {
    if (!step_ || !control_) {
      release();
      throw std::bad_alloc();
    }
  }
  ~Rk8pd() override { release(); }
  Rk8pd(const Rk8pd&) = delete;
  Rk8pd& operator=(const Rk8pd&) = delete;

  void initialize(const StepperState& x, double t, double dt) override {
    x1_ = x;
    t1_ = t0_ = t;
    dt_ = dt;
    have_deriv_ = false;
    steps_since_init_ = 0;
    gsl_odeiv2_step_reset(step_);
  }

  bool do_step(const StepperRhs& sys, double min_step) override {
    if (!have_deriv_) {
      sys(x1_, f1_, t1_);
      have_deriv_ = true;
    }
    xb_ = x0_, fb_ = f0_, tb_ = t0_;
    x0_ = x1_, f0_ = f1_, t0_ = t1_;
    for (int tries = 0; tries < 500; ++tries) {
      if (std::abs(dt_) < min_step) return false;
      const double h = dt_;
      StepperState y{}, err{}, f_end{};
      if (!apply(sys, h, y, err, &f_end)) {
        dt_ *= 0.5;  // GSL could not take the step (not an error of the right-hand side): shorter
        continue;
      }
      // GSL's standard control: a ratio err/tol above 1.1 shrinks the step (by at most 5) and
      // rejects it; below 0.5 the next step grows (by at most 5). As gsl_odeiv2_evolve_apply does,
      // a shrink that would no longer move t is not a rejection.
      const int adjust = gsl_odeiv2_control_hadjust(control_, step_, y.data(), err.data(), f_end.data(), &dt_);
      if (adjust == GSL_ODEIV_HADJ_DEC) {
        if (std::abs(dt_) < std::abs(h) && t0_ + dt_ != t0_) continue;
        dt_ = h;
      }
      x1_ = y, f1_ = f_end, t1_ = t0_ + h;
      ++steps_since_init_;
      fit(sys);
      return true;
    }
    return false;
  }

  void calc_state(double t, StepperState& x) const override {
    const double h = t1_ - t0_;
    if (h == 0.0) {
      x = x0_;
      return;
    }
    const double s = (t - t0_) / h;
    for (int k = 0; k < 3; ++k) {
      double p, dp;
      poly_[k].eval(s, p, dp);
      x[k] = x0_[k] + p;
      x[k + 3] = dp / h;
    }
  }

 private:
  // The interpolant's velocity is one order below the step's: restarts and the end state take a
  // real rk8pd step from the start of the step instead.
  void restep(const StepperRhs& sys, double t, StepperState& x) override {
    StepperState err{};
    if (!apply(sys, t - t0_, x, err, nullptr)) calc_state(t, x);
  }

  void release() {
    if (control_) gsl_odeiv2_control_free(control_);
    if (step_) gsl_odeiv2_step_free(step_);
    control_ = nullptr;
    step_ = nullptr;
  }

  // One rk8pd step of length h from (t0_, x0_) into y (its derivative f0_ is known: GSL then
  // skips the first stage); f_end, if given, gets the derivative at the end. Rethrows what the
  // right-hand side threw (y then unchanged); false if GSL failed otherwise.
  bool apply(const StepperRhs& sys, double h, StepperState& y, StepperState& err, StepperState* f_end) {
    RhsCall call{&sys, nullptr};
    gsl_odeiv2_system system{rhs_trampoline, nullptr, 6, &call};
    y = x0_;
    const int status = gsl_odeiv2_step_apply(step_, t0_, h, y.data(), err.data(), f0_.data(),
                                             f_end ? f_end->data() : nullptr, &system);
    if (call.error) std::rethrow_exception(call.error);
    return status == GSL_SUCCESS;
  }

  // The interpolant of the step just accepted: back node if the run went through it, else the
  // midpoint from a half step (its derivative from one more evaluation).
  void fit(const StepperRhs& sys) {
    const double h = t1_ - t0_;
    double node[3];
    StepperState xa, fa;
    if (steps_since_init_ > 1) {
      node[0] = (tb_ - t0_) / h;
      xa = xb_, fa = fb_;
    } else {
      node[0] = 0.5;
      StepperState err{};
      // GSL fails an rk8pd step only when the right-hand side does (rethrown in apply()).
      if (!apply(sys, 0.5 * h, xa, err, &fa)) throw std::runtime_error("rk8pd: the midpoint half step failed");
    }
    node[1] = 0.0;
    node[2] = 1.0;
    for (int k = 0; k < 3; ++k) {
      // Offsets from the step's start: the divided differences then lose no digits to |r| ~ 7e6 m.
      const double p[3] = {xa[k] - x0_[k], 0.0, x1_[k] - x0_[k]};
      const double dp[3] = {h * xa[k + 3], h * x0_[k + 3], h * x1_[k + 3]};
      const double d2p[3] = {h * h * fa[k + 3], h * h * f0_[k + 3], h * h * f1_[k + 3]};
      poly_[k].fit(node, p, dp, d2p);
    }
  }

  gsl_odeiv2_step* step_ = nullptr;
  gsl_odeiv2_control* control_ = nullptr;
  StepperState xb_{}, fb_{};  // the start of the step before (the back node)
  double tb_ = 0;
  bool have_deriv_ = false;
  long long steps_since_init_ = 0;
  Hermite8 poly_[3];
};

}  // namespace

std::unique_ptr<Stepper> make_rk8pd(const StepperTolerances& tol) { return std::make_unique<Rk8pd>(tol); }

}  // namespace sailforce::host::steppers
