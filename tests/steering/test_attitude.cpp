// Attitude construction and steering-law targets (model.md §9) against independent geometry:
// the optical force of Eqs. 2–5 written in the test, random normals, orbital elements.

#include "steering_test_support.hpp"

#include <sailforce/radiation/optics.hpp>
#include <sailforce/steering/attitude.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace {

using sailforce::radiation::optical_preset;
using namespace sailforce::steering;
using namespace steering_test;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Checks shared by both laws: unit, n̂·ŝ ≥ 0, in the (ŝ, q̂) plane on the side of q̂.
void expect_in_plane(const Eigen::Vector3d& n, const Eigen::Vector3d& s, const Eigen::Vector3d& q) {
  EXPECT_NEAR(n.norm(), 1.0, 1e-14);
  EXPECT_GE(n.dot(s), -1e-15);
  const Eigen::Vector3d plane_normal = s.cross(q).normalized();
  EXPECT_NEAR(n.dot(plane_normal), 0.0, 1e-14);
  const Eigen::Vector3d q_perp = (q - q.dot(s) * s).normalized();
  EXPECT_GE(n.dot(q_perp), -1e-15);
}

TEST(OptimalNormal, OpticalNormalIsInPlaneAndAchievesReportedForce) {
  std::mt19937_64 rng(20240611);
  for (const char* preset : {"acs3", "acs3-literal", "ideal"}) {
    const auto sail = optical_preset(preset);
    const OpticalConeAngleOptimizer opt(sail);
    const FrontOptics o = front_optics(sail);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d s = random_unit(rng);
      const Eigen::Vector3d q = random_unit(rng);
      const OpticalAttitude att = optimal_attitude_optical(opt, s, q);
      const Eigen::Vector3d& n = att.n_hat;
      SCOPED_TRACE(preset);
      expect_in_plane(n, s, q);
      EXPECT_NEAR(n.dot(s), std::cos(att.cone.cone_angle_rad), 1e-14);
      EXPECT_NEAR(angle_between(s, n), att.cone.cone_angle_rad, 1e-7);
      // Force along q̂ from Eqs. 2–5 (units of a_c/2) equals the reported J.
      EXPECT_NEAR(srp_force(o, n, s).dot(q), att.cone.objective, 1e-13);
      EXPECT_TRUE(optimal_normal_optical(opt, s, q).isApprox(n, 0.0));
      // The cone angle is the optimiser's for the geometric α̃.
      const auto r = opt.optimal(angle_between(s, q));
      EXPECT_NEAR(r.cone_angle_rad, att.cone.cone_angle_rad, 1e-12);
      if (att.cone.feathered) {
        EXPECT_NEAR(n.dot(s), 0.0, 1e-15);
      }
    }
  }
}

TEST(OptimalNormal, IdealNormalMatchesBruteForceForce) {
  std::mt19937_64 rng(7);
  const FrontOptics ideal = front_optics(optical_preset("ideal"));
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d s = random_unit(rng);
    const Eigen::Vector3d q = random_unit(rng);
    const Eigen::Vector3d n = optimal_normal_ideal(s, q);
    expect_in_plane(n, s, q);
    const double at = angle_between(s, q);
    EXPECT_NEAR(n.dot(s), std::cos(ideal_optimal_cone_angle_rad(at)), 1e-14);
    // Ideal force 2 (n̂·ŝ)² n̂ along q̂ equals the brute-force maximum.
    const BruteForce bf = brute_force_optimum(ideal, at);
    EXPECT_NEAR(srp_force(ideal, n, s).dot(q), bf.j, 1e-12);
    EXPECT_NEAR(2.0 * n.dot(s) * n.dot(s) * n.dot(q), bf.j, 1e-12);
  }
}

TEST(OptimalNormal, DegenerateTargetsAlongAndAgainstSunlight) {
  const OpticalConeAngleOptimizer opt(optical_preset("acs3"));
  const Eigen::Vector3d s = Eigen::Vector3d(1.0, 2.0, -0.5).normalized();
  // q̂ ∥ ŝ: face-on.
  EXPECT_TRUE(optimal_normal_ideal(s, s).isApprox(s, 1e-15));
  EXPECT_TRUE(optimal_normal_optical(opt, s, 3.0 * s).isApprox(s, 1e-15));
  // q̂ ∥ −ŝ: feathered, n̂ ⊥ ŝ, deterministic.
  for (const Eigen::Vector3d& n : {optimal_normal_ideal(s, -s), optimal_normal_optical(opt, s, -s)}) {
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(n.dot(s), 0.0, 1e-15);
    EXPECT_TRUE(n.isApprox(perpendicular_unit(s), 0.0));
  }
  // q̂ within 1e-13 of ŝ: still unit and ⊥-consistent.
  const Eigen::Vector3d q = (s + 1e-13 * perpendicular_unit(s)).normalized();
  const Eigen::Vector3d n = optimal_normal_optical(opt, s, q);
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(n.dot(s), 1.0, 1e-12);
}

TEST(OptimalNormal, TargetNeedNotBeUnit) {
  const OpticalConeAngleOptimizer opt(optical_preset("acs3"));
  std::mt19937_64 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d s = random_unit(rng);
    const Eigen::Vector3d q = random_unit(rng);
    EXPECT_TRUE(optimal_normal_ideal(s, 7e6 * q).isApprox(optimal_normal_ideal(s, q), 1e-14));
    EXPECT_TRUE(optimal_normal_optical(opt, s, 1e-3 * q).isApprox(optimal_normal_optical(opt, s, q), 1e-14));
  }
}

// No attitude from 10 000 random normals (n̂·ŝ ≥ 0) pushes harder along q̂ than the optimiser's.
TEST(OptimalNormal, NoRandomAttitudeBeatsTheOptimiser) {
  std::mt19937_64 rng(42);
  for (const char* preset : {"acs3", "acs3-literal", "ideal"}) {
    const auto sail = optical_preset(preset);
    const OpticalConeAngleOptimizer opt(sail);
    const FrontOptics o = front_optics(sail);
    for (int pair = 0; pair < 20; ++pair) {
      const Eigen::Vector3d s = random_unit(rng);
      const Eigen::Vector3d q = random_unit(rng);
      const Eigen::Vector3d n_opt = optimal_normal_optical(opt, s, q);
      const double best = srp_force(o, n_opt, s).dot(q);
      double sampled_max = 0.0;  // feathering (zero force) is always available
      for (int k = 0; k < 10000; ++k) {
        Eigen::Vector3d n = random_unit(rng);
        if (n.dot(s) < 0.0) n = -n;  // the convention n̂·ŝ ≥ 0 (front lit)
        sampled_max = std::max(sampled_max, srp_force(o, n, s).dot(q));
      }
      EXPECT_LE(sampled_max, best + 1e-12) << preset << " pair " << pair;
      // And the sample comes reasonably close (sanity of the sampler, not of the optimiser).
      EXPECT_GT(sampled_max, best - 0.05) << preset << " pair " << pair;
    }
  }
}

TEST(ConeClock, ConeFromSunlightClockFromReferenceProjection) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d s = random_unit(rng);
    const Eigen::Vector3d ref = 2.5 * random_unit(rng);
    std::uniform_real_distribution<double> cone_d(0.0, 0.5 * kPi), clock_d(-kPi, kPi);
    const double cone = cone_d(rng), clock = clock_d(rng);
    const Eigen::Vector3d n = normal_from_cone_clock(s, ref, cone, clock);
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_NEAR(angle_between(s, n), cone, 1e-12);
    // Clock: the angle, right-handed about ŝ, from the reference's projection to n̂'s.
    const Eigen::Vector3d ref_p = ref - ref.dot(s) * s;
    const Eigen::Vector3d n_p = n - n.dot(s) * s;
    const double measured = std::atan2(ref_p.cross(n_p).dot(s), ref_p.dot(n_p));
    if (cone > 1e-6) {
      EXPECT_NEAR(std::remainder(measured - clock, 2.0 * kPi), 0.0, 1e-9);
    }
  }
  // Hand examples: ŝ = x̂, reference ẑ: clock 0 tilts towards +z; clock 90° towards x̂ × ẑ = −ŷ.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  const double c30 = std::cos(30 * kDeg), s30 = std::sin(30 * kDeg);
  EXPECT_TRUE(normal_from_cone_clock(x, z, 30 * kDeg, 0.0).isApprox(Eigen::Vector3d(c30, 0, s30), 1e-15));
  EXPECT_TRUE(normal_from_cone_clock(x, z, 30 * kDeg, 90 * kDeg).isApprox(Eigen::Vector3d(c30, -s30, 0), 1e-15));
  EXPECT_TRUE(normal_from_cone_clock(x, 5.0 * z, 0.0, 1.0).isApprox(x, 1e-15));
  // Reference ∥ ŝ: falls back to a fixed ⊥ direction, still a valid cone angle.
  const Eigen::Vector3d n = normal_from_cone_clock(x, x, 30 * kDeg, 0.3);
  EXPECT_NEAR(n.dot(x), c30, 1e-15);
}

TEST(RotationFromNormal, RightHandedWithNormalAsThirdColumn) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d n = random_unit(rng);
    const Eigen::Vector3d ref = 3.0 * random_unit(rng);
    const Eigen::Matrix3d rot = rotation_from_normal(n, ref);
    EXPECT_TRUE((rot.transpose() * rot).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
    EXPECT_NEAR(rot.determinant(), 1.0, 1e-14);
    EXPECT_TRUE(rot.col(2).isApprox(n, 1e-15));
    // Body x: in the (n̂, ref) plane, towards ref.
    EXPECT_NEAR(rot.col(0).dot(n.cross(ref).normalized()), 0.0, 1e-14);
    EXPECT_GT(rot.col(0).dot(ref), 0.0);
    // Maps body +z to n̂.
    EXPECT_TRUE((rot * Eigen::Vector3d::UnitZ()).isApprox(n, 1e-15));
  }
  const Eigen::Matrix3d rot = rotation_from_normal(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(rot.determinant(), 1.0, 1e-15);
  EXPECT_TRUE(rot.col(2).isApprox(Eigen::Vector3d::UnitZ(), 0.0));
}

TEST(RotationAboutNormal, OrthonormalRightHandedWithTheNormalAsGiven) {
  // Random normals, the axes and normals near ±z, where the basis switches its sign branch.
  std::mt19937_64 rng(7);
  std::vector<Eigen::Vector3d> normals;
  for (int i = 0; i < 500; ++i) normals.push_back(random_unit(rng));
  for (const Eigen::Vector3d& n :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1),
        Eigen::Vector3d(1e-9, 0, -1).normalized(), Eigen::Vector3d(0, 1e-12, 1).normalized(),
        Eigen::Vector3d(0.3, 0.4, -0.0).normalized()})
    normals.push_back(n);
  for (const Eigen::Vector3d& n : normals) {
    const Eigen::Matrix3d rot = rotation_about_normal(n);
    EXPECT_TRUE((rot.transpose() * rot).isApprox(Eigen::Matrix3d::Identity(), 1e-14)) << n.transpose();
    EXPECT_NEAR(rot.determinant(), 1.0, 1e-14) << n.transpose();
    EXPECT_EQ(rot.col(2), n);  // exactly the given normal
    EXPECT_NEAR(rot.col(0).cross(rot.col(1)).dot(n), 1.0, 1e-14) << n.transpose();
  }
}

TEST(PerpendicularUnit, IsUnitAndOrthogonal) {
  std::mt19937_64 rng(9);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d u = random_unit(rng);
    const Eigen::Vector3d p = perpendicular_unit(u);
    EXPECT_NEAR(p.norm(), 1.0, 1e-15);
    EXPECT_NEAR(p.dot(u), 0.0, 1e-15);
  }
}

// Circular orbit from elements (i, Ω, u): r = R3(Ω) R1(i) (cos u, sin u, 0) r0.
struct Orbit {
  Eigen::Vector3d r, v, h_hat;
};
Orbit orbit_from_elements(double inc, double raan, double u) {
  const double r0 = 7.0931363e6;
  const double v0 = std::sqrt(3.986004415e14 / r0);
  const Eigen::Matrix3d rot =
      (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(inc, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return {rot * Eigen::Vector3d(std::cos(u), std::sin(u), 0.0) * r0,
          rot * Eigen::Vector3d(-std::sin(u), std::cos(u), 0.0) * v0, rot.col(2)};
}

double inclination(const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
  const Eigen::Vector3d h = r.cross(v);
  return std::acos(h.z() / h.norm());
}

TEST(SteeringTargets, OrbitRaisingTargetIsVelocityDirection) {
  const Orbit o = orbit_from_elements(98.249 * kDeg, 0.7, 1.3);
  EXPECT_TRUE(orbit_raising_target(o.r, o.v).isApprox(o.v.normalized(), 1e-15));
  EXPECT_NEAR(orbit_raising_target(o.r, o.v).norm(), 1.0, 1e-15);
}

TEST(SteeringTargets, ArgumentOfLatitudeFromState) {
  for (double inc : {0.3, 98.249 * kDeg, 2.9}) {
    for (double raan : {0.0, 1.1, 4.0}) {
      for (int k = 0; k < 36; ++k) {
        const double u = k * 10.0 * kDeg + 0.01;
        const Orbit o = orbit_from_elements(inc, raan, u);
        EXPECT_NEAR(cos_argument_of_latitude(o.r, o.v), std::cos(u), 1e-14);
      }
    }
  }
  // Equatorial orbit: the node is taken at x̂, so u is the true longitude.
  const Orbit eq = orbit_from_elements(0.0, 0.0, 0.8);
  EXPECT_NEAR(cos_argument_of_latitude(eq.r, eq.v), std::cos(0.8), 1e-14);
}

TEST(SteeringTargets, InclinationTargetIncreasesOrDecreasesInclination) {
  for (double inc : {0.3, 98.249 * kDeg, 2.9}) {
    for (int k = 0; k < 36; ++k) {
      const double u = k * 10.0 * kDeg + 0.05;
      const Orbit o = orbit_from_elements(inc, 2.2, u);
      const double sign = std::cos(u) >= 0.0 ? 1.0 : -1.0;
      const Eigen::Vector3d up = inclination_change_target(o.r, o.v, true);
      const Eigen::Vector3d down = inclination_change_target(o.r, o.v, false);
      EXPECT_TRUE(up.isApprox(sign * o.h_hat, 1e-14));
      EXPECT_TRUE(down.isApprox(-up, 0.0));
      // A small impulse along the target changes i in the intended direction, at the rate of
      // Gauss' equation di = r cos u Δv/h.
      const double dv = 1e-3;
      const double h = o.r.cross(o.v).norm();
      const double expected = o.r.norm() * std::abs(std::cos(u)) * dv / h;
      const double di_up = inclination(o.r, o.v + dv * up) - inclination(o.r, o.v);
      const double di_down = inclination(o.r, o.v + dv * down) - inclination(o.r, o.v);
      EXPECT_NEAR(di_up, expected, 1e-9 + 1e-3 * expected);
      EXPECT_NEAR(di_down, -expected, 1e-9 + 1e-3 * expected);
    }
  }
}

}  // namespace
