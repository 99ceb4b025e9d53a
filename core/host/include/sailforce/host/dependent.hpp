#pragma once
/// \file
/// Dependent variables of a run (`[output] dependent = true`: RunResult::dependent, dependent.csv): each force
/// model's acceleration in GCRF and RTN, the sail normal, its cone and clock angles to the Sun,
/// the shadow factor and, for the PRP models (prp.*), the flux split and the normal–nadir angle.

#include <sailforce/host/propagator.hpp>
#include <sailforce/host/run_result.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sailforce::host {

/// Components of `a` in the RTN frame of (r, v): R̂ = r/|r|, N̂ = (r × v)/|r × v|, T̂ = N̂ × R̂
/// (radial, along-track, cross-track). r, v non-zero and not parallel.
Eigen::Vector3d rtn_components(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& a);

/// Cone and clock angle [rad] of the unit normal n̂ to the unit sunlight direction ŝ (Sun → sail)
/// in the fixed-pitch convention (steering::normal_from_cone_clock with the orbit normal ĥ as
/// reference): cone = acos(n̂·ŝ) ∈ [0, π], clock = atan2(n̂·ê2, n̂·ê1) ∈ (−π, π].
struct ConeClock {
  double cone_rad, clock_rad;
};
ConeClock cone_clock_of_normal(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& s_hat, const Eigen::Vector3d& h);

/// The column names of dependent.csv for the composed models (`epoch_utc,t_s` first).
std::vector<std::string> dependent_columns(const Dynamics& dyn);
/// The numeric values of one row (every column after epoch_utc,t_s), from the full context
/// Dynamics::context(t, x) and each model's acceleration and diagnostics.
std::vector<double> dependent_values(const Dynamics& dyn, double t_s, const State& x);

/// Collects the dependent variables from the run's output samples into `out` (whose columns it
/// sets: dependent_columns() after epoch_utc,t_s): a row at t = 0, at every sample whose t is a
/// multiple of step_s (within 1 µs) and at the last sample (finish()); a repeated time once.
class DependentRecorder {
 public:
  DependentRecorder(const Dynamics& dyn, double step_s, DependentSamples& out);
  void sample(double t_s, const State& x);
  /// Adds the last sample if it was not recorded.
  void finish();

 private:
  void record(double t_s, const State& x);
  const Dynamics& dyn_;
  double step_s_;
  DependentSamples& out_;
  double last_written_ = -1.0, last_seen_ = -1.0;
  State last_x_{};
  bool have_last_ = false;
};

}  // namespace sailforce::host
