#include <sailforce/constants.hpp>
#include <sailforce/steering/attitude.hpp>

#include <Eigen/Geometry>

#include <cassert>
#include <cmath>

namespace sailforce::steering {

namespace {
constexpr double kParallelTolerance = 1e-12;
}  // namespace

Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& u_hat) {
  const Eigen::Vector3d m = u_hat.cwiseAbs();
  int axis = 0;
  if (m.y() < m[axis]) axis = 1;
  if (m.z() < m[axis]) axis = 2;
  Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  e -= u_hat[axis] * u_hat;  // (e·û) = û[axis]
  return e.normalized();     // |e|² = 1 − û[axis]² ≥ 2/3
}

namespace {
// The body of target_frame(), inlined where a right-hand side calls it (the optical law's normal).
[[gnu::always_inline]] inline TargetFrame target_frame_inline(const Eigen::Vector3d& s_hat,
                                                              const Eigen::Vector3d& q_hat) {
  const double qn = q_hat.norm();
  const double c = q_hat.dot(s_hat);
  Eigen::Vector3d p = q_hat - c * s_hat;
  // A second projection: for q̂ nearly ∥ ŝ the first leaves an ŝ component comparable to |p|.
  p -= p.dot(s_hat) * s_hat;
  const double s = p.norm();
  if (!(s > kParallelTolerance * qn)) {
    return {perpendicular_unit(s_hat), c >= 0.0 ? 1.0 : -1.0, 0.0};
  }
  // |q|² = c² + s² up to the O(ε²|q|²) the second projection removes, so |q| already at hand
  // normalises the pair; one reciprocal instead of three divisions for p̂.
  const double inv = 1.0 / qn;
  return {p * (1.0 / s), c * inv, s * inv};
}
}  // namespace

TargetFrame target_frame(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& q_hat) {
  return target_frame_inline(s_hat, q_hat);
}

Eigen::Vector3d optimal_normal_ideal(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& q_hat) {
  const TargetFrame tf = target_frame(s_hat, q_hat);
  const CosSin cs = ideal_optimal_cone_cos_sin(tf.cos_alpha_tilde, tf.sin_alpha_tilde);
  return cs.cos * s_hat + cs.sin * tf.p_hat;
}

OpticalAttitude optimal_attitude_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                         const Eigen::Vector3d& q_hat) {
  // The normal from the trig-free path, so that it is identical to optimal_normal_optical(); the
  // angle only for the report.
  const TargetFrame tf = target_frame(s_hat, q_hat);
  const OpticalConeAngleOptimizer::ConeCosSin r = optimizer.optimal_cos_sin(tf.cos_alpha_tilde, tf.sin_alpha_tilde);
  OpticalConeAngleOptimizer::Result cone{std::atan2(r.sin_cone, r.cos_cone), r.objective, r.feathered, r.cos_cone,
                                         r.sin_cone};
  return {r.cos_cone * s_hat + r.sin_cone * tf.p_hat, cone};
}

namespace {
// n̂ = cos α* ŝ + sin α* p̂ with {cos α*, sin α*} = optimum(cos α̃, sin α̃): no angle needed, the
// cos/sin path skips the atan2 of α̃ and the sincos of α*. Once per right-hand side, so inline.
template <class Optimum>
[[gnu::always_inline]] inline Eigen::Vector3d optical_normal(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& q_hat,
                                                             Optimum&& optimum) {
  const TargetFrame tf = target_frame_inline(s_hat, q_hat);
  const OpticalConeAngleOptimizer::ConeCosSin r = optimum(tf.cos_alpha_tilde, tf.sin_alpha_tilde);
  return r.cos_cone * s_hat + r.sin_cone * tf.p_hat;
}
}  // namespace

Eigen::Vector3d optimal_normal_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                       const Eigen::Vector3d& q_hat) {
  return optical_normal(s_hat, q_hat, [&](double ca, double sa) { return optimizer.optimal_cos_sin(ca, sa); });
}

Eigen::Vector3d optimal_normal_optical(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                       const Eigen::Vector3d& q_hat, OpticalConeAngleOptimizer::FeatherSide side) {
  return optical_normal(s_hat, q_hat, [&](double ca, double sa) { return optimizer.optimal_cos_sin(ca, sa, side); });
}

double feather_switching_function(const OpticalConeAngleOptimizer& optimizer, const Eigen::Vector3d& s_hat,
                                  const Eigen::Vector3d& q_hat) {
  const TargetFrame tf = target_frame(s_hat, q_hat);
  return optimizer.feather_switching_function(tf.cos_alpha_tilde, tf.sin_alpha_tilde);
}

Eigen::Vector3d normal_from_cone_clock(const Eigen::Vector3d& s_hat, const Eigen::Vector3d& reference_hat,
                                       double cone_rad, double clock_rad) {
  assert(cone_rad >= 0.0 && cone_rad <= 0.5 * kPi + 1e-12);
  const TargetFrame tf = target_frame(s_hat, reference_hat);
  const Eigen::Vector3d e2 = s_hat.cross(tf.p_hat);
  const double sc = std::sin(cone_rad);
  return std::cos(cone_rad) * s_hat + sc * (std::cos(clock_rad) * tf.p_hat + std::sin(clock_rad) * e2);
}

Eigen::Matrix3d rotation_from_normal(const Eigen::Vector3d& n_hat, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d x = target_frame(n_hat, reference).p_hat;
  Eigen::Matrix3d rot;
  rot.col(0) = x;
  rot.col(1) = n_hat.cross(x);
  rot.col(2) = n_hat;
  return rot;
}

namespace {
struct NodeFrame {
  Eigen::Vector3d h_hat;
  double cos_u;
};
NodeFrame node_frame(const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  const Eigen::Vector3d h_hat = r.cross(v).normalized();
  Eigen::Vector3d node(-h_hat.y(), h_hat.x(), 0.0);  // ẑ × ĥ
  const double nn = node.norm();
  node = nn > kParallelTolerance ? Eigen::Vector3d(node / nn) : Eigen::Vector3d::UnitX();
  return {h_hat, r.dot(node) / r.norm()};
}
}  // namespace

double cos_argument_of_latitude(const Eigen::Vector3d& r, const Eigen::Vector3d& v) { return node_frame(r, v).cos_u; }

Eigen::Vector3d inclination_change_target(const Eigen::Vector3d& r, const Eigen::Vector3d& v, bool increase) {
  const NodeFrame nf = node_frame(r, v);
  const bool positive = (nf.cos_u >= 0.0) == increase;
  return positive ? nf.h_hat : Eigen::Vector3d(-nf.h_hat);
}

}  // namespace sailforce::steering
