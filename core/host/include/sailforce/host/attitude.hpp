#pragma once
/// \file
/// Attitude (steering) laws: by name in `[attitude] law`, composed like force models.

#include <sailforce/config.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sailforce::host {

/// What a law may depend on.
struct AttitudeInput {
  double t_tt_s = 0.0;
  Eigen::Vector3d r_gcrf_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_gcrf_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d s_hat_gcrf = Eigen::Vector3d::UnitX();  ///< sunlight direction, Sun → sail
  /// For laws with a switch: 0 = decide from the geometry; ±1 = the branch the host froze for
  /// this integration segment (switch events on).
  int branch = 0;
};

/// A steering law: the sail attitude as a function of the state. Const and thread-safe.
class AttitudeLaw {
 public:
  virtual ~AttitudeLaw() = default;
  /// rot_gcrf_from_body; its third column is the sail normal n̂ (n̂·ŝ ≥ 0 for Sun-facing laws).
  virtual Eigen::Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const = 0;
  /// True for laws with a discontinuous switch (inclination-change at cos u = 0).
  virtual bool has_switch() const { return false; }
  /// Continuous function whose sign selects the branch (cos u for inclination-change).
  virtual double switching_function(const AttitudeInput&) const { return 1.0; }
  virtual std::string name() const = 0;
};

/// What a law may need from the run beyond its own table: the `table` law converts its times and
/// checks that it covers the whole run.
struct AttitudeRunInfo {
  double t0_tt_s = 0.0;     ///< scenario epoch, TT seconds since J2000
  double duration_s = 0.0;  ///< the run's length
};

using AttitudeFactory = std::function<std::unique_ptr<AttitudeLaw>(
    const ConfigView& attitude, const ConfigView& spacecraft, const AttitudeRunInfo& run)>;

/// Law name → factory. The built-in laws: fixed-inertial, sun-pointing, fixed-pitch,
/// orbit-raising, inclination-change, table.
class AttitudeRegistry {
 public:
  void add(const std::string& name, AttitudeFactory factory);
  std::vector<std::string> names() const;
  /// Reads `law` from [attitude] and creates it. Unknown names list the valid ones.
  std::unique_ptr<AttitudeLaw> create(const ConfigView& attitude, const ConfigView& spacecraft,
                                      const AttitudeRunInfo& run = {}) const;

 private:
  std::vector<std::pair<std::string, AttitudeFactory>> laws_;
};

/// The registry with the built-in laws.
const AttitudeRegistry& builtin_attitude_laws();

}  // namespace sailforce::host
