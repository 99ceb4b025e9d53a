// [orbit] ltan_frame: the frame of elements given with an LTAN. Checked against ERFA's own
// precession matrix (eraPmat06) and the angular momentum of the resulting GCRF state, not against
// the scenario reader's arithmetic.
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/time.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/host/scenario.hpp>

#include <erfa.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::kDegToRad;
using sailforce::host::load_scenario;

namespace {

class LtanFrame : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sailforce-ltan-frame-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A scenario with the given [orbit] lines (after the elements every case shares).
  fs::path write(const std::string& orbit_extra) {
    const fs::path p = dir_ / "case.toml";
    std::ofstream(p) << "name = \"ltan\"\n[epoch]\nutc = \"2023-03-01T00:00:00\"\n"
                     << "[orbit]\naltitude_km = 715.0\ninclination_deg = 98.3\n"
                     << orbit_extra << "\n[spacecraft]\nname = \"sail\"\n[attitude]\nlaw = \"sun-pointing\"\n"
                     << "[[forces]]\nmodel = \"gravity\"\n[propagation]\nduration_days = 1.0\n";
    return p;
  }
  std::string error_of(const std::string& orbit_extra) {
    try {
      (void)load_scenario(write(orbit_extra));
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << orbit_extra;
    return {};
  }
  fs::path dir_;
};

struct NodeAndInclination {
  double raan_rad, inclination_rad;
};

// Node right ascension and inclination of the orbit plane of (r, v), with r and v first rotated
// by `m` (row-major 3×3: v' = m · v).
NodeAndInclination plane_of(const sailforce::host::State& x, const double m[3][3]) {
  Eigen::Vector3d r(x[0], x[1], x[2]), v(x[3], x[4], x[5]), rr, vv;
  for (int i = 0; i < 3; ++i) {
    rr(i) = m[i][0] * r(0) + m[i][1] * r(1) + m[i][2] * r(2);
    vv(i) = m[i][0] * v(0) + m[i][1] * v(1) + m[i][2] * v(2);
  }
  const Eigen::Vector3d h = rr.cross(vv).normalized();
  return {std::atan2(h.x(), -h.y()), std::acos(h.z())};
}

double wrapped_difference_rad(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

}  // namespace

TEST_F(LtanFrame, GcrfUsesTheNodeOfDateAsTheGcrfNode) {
  const auto sc = load_scenario(write("ltan_h = 10.5"));
  const auto sc_explicit = load_scenario(write("ltan_h = 10.5\nltan_frame = \"gcrf\""));
  const auto sc_j2000 = load_scenario(write("ltan_h = 10.5\nltan_frame = \"j2000\""));
  const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto p = plane_of(sc.orbit.state, identity);
  const double expected = sailforce::astro::ltan_to_raan_rad(10.5, sc.t0_tt_s);
  EXPECT_NEAR(wrapped_difference_rad(p.raan_rad, expected), 0.0, 1e-12);
  EXPECT_NEAR(p.inclination_rad, 98.3 * kDegToRad, 1e-12);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(sc.orbit.state[k], sc_explicit.orbit.state[k]) << k;
    EXPECT_EQ(sc.orbit.state[k], sc_j2000.orbit.state[k]) << k;
  }
}

TEST_F(LtanFrame, OfDatePutsNodeAndPoleInTheMeanEquatorOfDate) {
  const auto sc = load_scenario(write("ltan_h = 10.5\nltan_frame = \"of-date\""));
  const auto gcrf = load_scenario(write("ltan_h = 10.5"));
  // GCRF -> mean of date with ERFA directly (the epoch as a two-part TT Julian date from J2000).
  double rbp[3][3];
  eraPmat06(2451545.0, sc.t0_tt_s / 86400.0, rbp);
  const auto p = plane_of(sc.orbit.state, rbp);
  const double expected = sailforce::astro::ltan_to_raan_rad(10.5, sc.t0_tt_s);
  EXPECT_NEAR(wrapped_difference_rad(p.raan_rad, expected), 0.0, 1e-12);
  EXPECT_NEAR(p.inclination_rad, 98.3 * kDegToRad, 1e-12);
  // The same radius and speed; in GCRF the node of "of-date" lies west of the "gcrf" one by the
  // precession since J2000 (ζ_A + z_A ≈ 1.2812°/century × 0.2316 century ≈ 0.297° in early 2023,
  // projected on a near-polar plane: within 0.28-0.32°).
  const double identity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double shift_deg = wrapped_difference_rad(plane_of(gcrf.orbit.state, identity).raan_rad,
                                                  plane_of(sc.orbit.state, identity).raan_rad) /
                           kDegToRad;
  EXPECT_GT(shift_deg, 0.28);
  EXPECT_LT(shift_deg, 0.32);
  const Eigen::Vector3d r(sc.orbit.state[0], sc.orbit.state[1], sc.orbit.state[2]);
  const Eigen::Vector3d r2(gcrf.orbit.state[0], gcrf.orbit.state[1], gcrf.orbit.state[2]);
  EXPECT_NEAR(r.norm(), r2.norm(), 1e-6);
}

TEST_F(LtanFrame, BadValuesAndRaanOrbitsAreRefused) {
  const std::string typo = error_of("ltan_h = 6.0\nltan_frame = \"ofdate\"");
  EXPECT_NE(typo.find("ltan_frame"), std::string::npos) << typo;
  EXPECT_NE(typo.find("of-date"), std::string::npos) << typo;
  EXPECT_NE(typo.find("case.toml:"), std::string::npos) << typo;
  const std::string with_raan = error_of("raan_deg = 20.0\nltan_frame = \"of-date\"");
  EXPECT_NE(with_raan.find("\"ltan_frame\""), std::string::npos) << with_raan;
  EXPECT_NE(with_raan.find("ltan_h only"), std::string::npos) << with_raan;
  const std::string not_string = error_of("ltan_h = 6.0\nltan_frame = 2");
  EXPECT_NE(not_string.find("ltan_frame"), std::string::npos) << not_string;
}
