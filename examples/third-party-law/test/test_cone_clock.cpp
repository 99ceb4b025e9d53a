// user.cone-clock against hand values: the limits of the cone and clock angles in simple
// geometries, the frame's orthonormality, and the settings' checks.
#include "cone_clock.hpp"

#include <sailforce/config.hpp>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>

namespace {

using sailforce::ConfigError;
using sailforce::ConfigNode;
using sailforce::ConfigView;

ConfigNode table(double cone_deg, double clock_deg, const char* reference) {
  ConfigNode t = ConfigNode::table();
  t.set("law", ConfigNode::string("user.cone-clock"));
  t.set("cone_deg", ConfigNode::number(cone_deg));
  t.set("clock_deg", ConfigNode::number(clock_deg));
  t.set("reference", ConfigNode::string(reference));
  return t;
}

// Sun along +x; r on +y, v along −x: ĥ = ŷ × (−x̂) = +ẑ, perpendicular to ŝ.
sailforce::AttitudeInput input() {
  sailforce::AttitudeInput in;
  in.r_gcrf_m = {0.0, 7.0e6, 0.0};
  in.v_gcrf_mps = {-7.5e3, 0.0, 0.0};
  in.s_hat_gcrf = {1.0, 0.0, 0.0};
  return in;
}

Eigen::Vector3d normal_of(double cone, double clock, const char* ref) {
  const ConfigNode t = table(cone, clock, ref);
  const cone_clock::ConeClockLaw law(ConfigView(&t, "attitude"), sailforce::LawContext{});
  return law.rot_gcrf_from_body(input()).col(2);
}

}  // namespace

TEST(ConeClock, LimitsOfTheAngles) {
  EXPECT_LT((normal_of(0, 40, "orbit-normal") - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);    // n̂ = ŝ
  EXPECT_LT((normal_of(90, 0, "orbit-normal") - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);    // n̂ = ĥ
  EXPECT_LT((normal_of(90, 90, "orbit-normal") - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);  // ŝ × ĥ = x̂ × ẑ
  // Reference v̂ = −x̂ is ∥ ŝ here: use a geometry where it is not. 45° towards v̂ ⊥ ŝ.
  sailforce::AttitudeInput in = input();
  in.v_gcrf_mps = {0.0, 0.0, 7.5e3};
  const ConfigNode t = table(45, 0, "velocity");
  const cone_clock::ConeClockLaw law(ConfigView(&t, "attitude"), sailforce::LawContext{});
  EXPECT_LT((law.rot_gcrf_from_body(in).col(2) - Eigen::Vector3d(M_SQRT1_2, 0, M_SQRT1_2)).norm(), 1e-15);
}

TEST(ConeClock, TheFrameIsARotation) {
  const ConfigNode t = table(35, 20, "orbit-normal");
  const cone_clock::ConeClockLaw law(ConfigView(&t, "attitude"), sailforce::LawContext{});
  sailforce::AttitudeInput in = input();
  in.s_hat_gcrf = Eigen::Vector3d(0.3, -0.9, 0.2).normalized();
  const Eigen::Matrix3d rot = law.rot_gcrf_from_body(in);
  EXPECT_LT((rot.transpose() * rot - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(rot.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(rot.col(2).dot(in.s_hat_gcrf), std::cos(35.0 * M_PI / 180.0), 1e-14);  // the cone angle
}

TEST(ConeClock, BadSettingsAreRefusedNamingTheKey) {
  const ConfigNode steep = table(95, 0, "orbit-normal");
  EXPECT_THROW(cone_clock::parse_settings(ConfigView(&steep, "attitude")), ConfigError);
  const ConfigNode ref = table(10, 0, "radial");
  try {
    cone_clock::parse_settings(ConfigView(&ref, "attitude"));
    FAIL() << "reference = \"radial\" must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("reference"), std::string::npos) << e.what();
  }
  ConfigNode typo = table(10, 0, "velocity");
  typo.set("cone", ConfigNode::number(10));
  EXPECT_THROW(cone_clock::parse_settings(ConfigView(&typo, "attitude")), ConfigError);
}
