// The shipped attitude (steering) laws as a plugin: fixed-inertial, sun-pointing, fixed-pitch, the
// locally optimal orbit-raising and inclination-change laws, and table. The math is in
// core/steering (sailforce/steering/attitude.hpp), the table file's reader in attitude_table.hpp;
// the classes here read their `[attitude]` keys and call them.
#include <sailforce/plugin.hpp>

#include <sailforce/constants.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/steering/attitude.hpp>
#include <sailforce/steering/cone_angle.hpp>

#include "attitude_table.hpp"

#include <Eigen/Geometry>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <string>

namespace sailforce::attitude_laws {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// A law given by its normal: the body frame is built around normal_gcrf() (body x from r̂), so
/// the frame's column 2 and the normal alone (what the models of an axisymmetric sail ask for,
/// EvalNeeds::kSailNormal) are one computation, bit for bit.
class NormalLaw : public AttitudeLaw {
 public:
  Matrix3d rot_gcrf_from_body(const AttitudeInput& in) const final {
    return steering::rotation_from_normal(normal_gcrf(in), in.r_gcrf_m);
  }
};

/// The unit vector along `key` (three components of any scale). Scaled by the largest |component|
/// first: [1e200, 0, 0] would overflow |n|² to inf (and normalise to a zero normal, silently no
/// SRP) and [1e-200, 0, 0] would underflow it to 0. Zero, non-finite and subnormal-only vectors
/// have no reliable direction and are refused.
Vector3d unit_vector(const ConfigView& cfg, std::string_view key) {
  const Vector3d v = cfg.vector3(key);  // three finite numbers
  const double scale = v.cwiseAbs().maxCoeff();
  if (!std::isfinite(scale)) cfg.fail(key, "must be a finite vector");
  if (scale == 0.0) cfg.fail(key, "must be a non-zero vector (GCRF components)");
  if (scale < DBL_MIN)
    cfg.fail(key, "must have a component of magnitude >= 2.2e-308 (subnormal components give no reliable direction)");
  const Vector3d u = (v / scale).normalized();  // |v / scale| in [1, sqrt(3)]
  if (!u.allFinite() || std::abs(u.norm() - 1.0) > 1e-12) cfg.fail(key, "has no direction that can be normalised");
  return u;
}

/// n̂ fixed in GCRF.
class FixedInertial final : public NormalLaw {
 public:
  FixedInertial(const ConfigView& cfg, const LawContext&) {
    cfg.allow_only({"law", "normal"});
    n_hat_ = unit_vector(cfg, "normal");
  }
  Vector3d normal_gcrf(const AttitudeInput&) const override { return n_hat_; }
  std::string name() const override { return "fixed-inertial"; }

 private:
  Vector3d n_hat_;
};

/// n̂ = ŝ: the sail faces the Sun (pitch 0).
class SunPointing final : public NormalLaw {
 public:
  SunPointing(const ConfigView& cfg, const LawContext&) { cfg.allow_only({"law"}); }
  Vector3d normal_gcrf(const AttitudeInput& in) const override { return in.s_hat_gcrf; }
  std::string name() const override { return "sun-pointing"; }
};

/// Cone angle from the Sun line and clock angle about it, measured from the projection of the
/// orbit normal ĥ onto the plane ⊥ ŝ (steering::normal_from_cone_clock).
class FixedPitch final : public NormalLaw {
 public:
  FixedPitch(const ConfigView& cfg, const LawContext&) {
    cfg.allow_only({"law", "cone_deg", "clock_deg"});
    const double cone = cfg.number("cone_deg");
    cfg.require(cone >= 0.0 && cone <= 90.0, "cone_deg", "must be in [0, 90] (the front faces the Sun)");
    cone_rad_ = cone * kDegToRad;
    clock_rad_ = cfg.number_or("clock_deg", 0.0) * kDegToRad;
  }
  Vector3d normal_gcrf(const AttitudeInput& in) const override {
    const Vector3d h = in.r_gcrf_m.cross(in.v_gcrf_mps).normalized();
    return steering::normal_from_cone_clock(in.s_hat_gcrf, h, cone_rad_, clock_rad_);
  }
  std::string name() const override { return "fixed-pitch"; }

 private:
  double cone_rad_ = 0.0, clock_rad_ = 0.0;
};

/// Shared part of the locally optimal laws: maximise the SRP component along a target q̂
/// (model.md §9). The optical sail uses the spacecraft's optics; `optimizer = "ideal"` uses the
/// closed form of the ideal sail. The optical optimum jumps to feathered (α = π/2) where the
/// best force along q̂ reaches 0 (α̃ = α̃_f): a switch of the law, so that with `switch_events` the
/// host locates it and no integrator step straddles the jump.
class LocallyOptimal : public NormalLaw {
 public:
  LocallyOptimal(const ConfigView& cfg, const Spacecraft& craft, std::initializer_list<std::string_view> extra)
      : optimizer_(craft.optics) {
    std::vector<std::string> keys = {"law", "optimizer"};
    for (auto k : extra) keys.emplace_back(k);
    cfg.allow_only(keys);
    ideal_ = cfg.choice("optimizer", {"optical", "ideal"}, "optical") == "ideal";
    feather_switch_ = !ideal_ && optimizer_.has_feather_switch();
  }

 protected:
  bool feather_switch() const { return feather_switch_; }
  /// The normal for target q̂; `side` is the frozen branch of the feathering switch (0: decide).
  Vector3d steer(const Vector3d& q_hat, const AttitudeInput& in, int side) const {
    using Side = steering::OpticalConeAngleOptimizer::FeatherSide;
    if (ideal_) return steering::optimal_normal_ideal(in.s_hat_gcrf, q_hat);
    if (side == 0) return steering::optimal_normal_optical(optimizer_, in.s_hat_gcrf, q_hat);  // no events
    return steering::optimal_normal_optical(optimizer_, in.s_hat_gcrf, q_hat,
                                            side > 0 ? Side::kInterior : Side::kFeathered);
  }
  double feather_function(const Vector3d& q_hat, const AttitudeInput& in) const {
    return steering::feather_switching_function(optimizer_, in.s_hat_gcrf, q_hat);
  }

 private:
  steering::OpticalConeAngleOptimizer optimizer_;
  bool ideal_ = false;
  bool feather_switch_ = false;
};

/// Maximise dE/dt: q̂ = v̂. Switch 0 (optical optimizer): the feathering threshold.
class OrbitRaising final : public LocallyOptimal {
 public:
  OrbitRaising(const ConfigView& cfg, const LawContext& ctx) : LocallyOptimal(cfg, ctx.craft, {}) {}
  Vector3d normal_gcrf(const AttitudeInput& in) const override {
    return steer(steering::orbit_raising_target(in.r_gcrf_m, in.v_gcrf_mps), in, in.branch[0]);
  }
  int switch_count() const override { return feather_switch() ? 1 : 0; }
  double switching_function(const AttitudeInput& in, int k) const override {
    return k == 0 && feather_switch() ? feather_function(steering::orbit_raising_target(in.r_gcrf_m, in.v_gcrf_mps), in)
                                      : 1.0;
  }
  std::string name() const override { return "orbit-raising"; }
};

/// Maximise |di/dt|: q̂ = ±sign(cos u) ĥ. Switch 0: cos u = 0, where q̂ flips; switch 1 (optical
/// optimizer): the feathering threshold for that q̂.
class InclinationChange final : public LocallyOptimal {
 public:
  InclinationChange(const ConfigView& cfg, const LawContext& ctx) : LocallyOptimal(cfg, ctx.craft, {"direction"}) {
    increase_ = cfg.choice("direction", {"increase", "decrease"}, "increase") == "increase";
  }
  Vector3d normal_gcrf(const AttitudeInput& in) const override { return steer(target(in), in, in.branch[1]); }
  int switch_count() const override { return feather_switch() ? 2 : 1; }
  double switching_function(const AttitudeInput& in, int k) const override {
    if (k == 0) return steering::cos_argument_of_latitude(in.r_gcrf_m, in.v_gcrf_mps);
    return k == 1 && feather_switch() ? feather_function(target(in), in) : 1.0;
  }
  std::string name() const override { return "inclination-change"; }

 private:
  Vector3d target(const AttitudeInput& in) const {
    const Vector3d h = in.r_gcrf_m.cross(in.v_gcrf_mps).normalized();
    const int branch = in.branch[0] != 0 ? in.branch[0] : (switching_function(in, 0) > 0.0 ? 1 : -1);
    return (increase_ ? 1.0 : -1.0) * branch * h;
  }
  bool increase_ = true;
};

/// The attitude from a table file (attitude_table.hpp): cone/clock in the fixed-pitch convention or
/// a GCRF normal, interpolated in time. The table must cover the whole run.
class Table final : public NormalLaw {
 public:
  Table(const ConfigView& cfg, const LawContext& run) : t0_tt_s_(run.t0_tt_s) {
    cfg.allow_only({"law", "file", "interpolation"});
    std::filesystem::path file = cfg.text("file");
    const std::filesystem::path scenario = cfg.position().file;
    if (file.is_relative() && !scenario.empty()) file = scenario.parent_path() / file;
    table_ = read_attitude_table(file, run.t0_tt_s);
    table_.interpolation = cfg.choice(
        "interpolation",
        {{"linear", AttitudeTable::Interpolation::kLinear}, {"previous", AttitudeTable::Interpolation::kPrevious}},
        AttitudeTable::Interpolation::kLinear);
    const double first = table_.t_s.front(), last = table_.t_s.back();
    cfg.require(first <= 0.0 && last >= run.duration_s, "file",
                "the table covers t = [" + std::to_string(first) + ", " + std::to_string(last) +
                    "] s from the epoch, but the run needs [0, " + std::to_string(run.duration_s) + "] s");
  }
  Vector3d normal_gcrf(const AttitudeInput& in) const override {
    const Vector3d v = table_.at(in.t_tt_s - t0_tt_s_);
    if (table_.kind == AttitudeTable::Kind::kNormalGcrf) return v;
    const Vector3d h = in.r_gcrf_m.cross(in.v_gcrf_mps).normalized();
    return steering::normal_from_cone_clock(in.s_hat_gcrf, h, v.x(), v.y());
  }
  std::string name() const override { return "table"; }

 private:
  double t0_tt_s_;
  AttitudeTable table_;
};

}  // namespace
}  // namespace sailforce::attitude_laws

// The scenario names are those of share/scenarios/README.md `[attitude] law`.
SAILFORCE_FORCE_PLUGIN("attitude_laws", "1.0.0",
                       sailforce::law_entry<sailforce::attitude_laws::FixedInertial>("fixed-inertial"),
                       sailforce::law_entry<sailforce::attitude_laws::SunPointing>("sun-pointing"),
                       sailforce::law_entry<sailforce::attitude_laws::FixedPitch>("fixed-pitch"),
                       sailforce::law_entry<sailforce::attitude_laws::OrbitRaising>("orbit-raising"),
                       sailforce::law_entry<sailforce::attitude_laws::InclinationChange>("inclination-change"),
                       sailforce::law_entry<sailforce::attitude_laws::Table>("table"))
