// Dependent variables (dependent.csv, host/dependent.hpp): RTN components against independent
// geometry (a constant force along v̂ from tests/bad_plugins' test.along_track, point-mass
// gravity −μ/r² r̂), cone/clock as the inverse of the fixed-pitch law's normal, the columns of the
// shipped default job present and finite, the sampling step and its checks, stale files removed.
#include <sailforce/config.hpp>
#include <sailforce/host/dependent.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/steering/attitude.hpp>

#include <gtest/gtest.h>
#include <unistd.h>
#include <run_test_support.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using namespace sailforce;
using host::State;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu_m3ps2 = 398600.4415e9;  // written into the scenario: not the plugin's default
constexpr double kA_mps2 = 2.0e-4;           // test.along_track's acceleration

using test::read_file;

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(std::size_t r, const std::string& name) const { return std::stod(rows[r][col(name)]); }
};

Table read_csv(const fs::path& p) {
  Table t;
  std::istringstream in(read_file(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) f.push_back(x);
    if (t.header.empty())
      t.header = f;
    else
      t.rows.push_back(f);
  }
  return t;
}

class Dependent : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = test::fresh_test_folder("sailforce-dependent");
    reg_.load(host::SearchPath{{fs::path(SAILFORCE_ALONG_TRACK_PLUGIN)}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  void TearDown() override { fs::remove_all(tmp_); }

  // A LEO scenario with point-mass gravity and test.along_track; `ecc` and `output` vary.
  fs::path scenario(double ecc, const std::string& output) {
    std::ostringstream s;
    s << "name = \"dep\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
      << "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = " << ecc
      << "\ninclination_deg = 51.6\nraan_deg = 30.0\narg_perigee_deg = 10.0\ntrue_anomaly_deg = 20.0\n"
      << "[spacecraft]\nname = \"t\"\ncharacteristic_acceleration_mm_s2 = 0.045\n"
      << "[attitude]\nlaw = \"sun-pointing\"\n"
      << "[[forces]]\nmodel = \"gravity\"\nmu_km3_s2 = 398600.4415\n"
      << "[[forces]]\nmodel = \"test.along_track\"\na_mps2 = " << kA_mps2 << "\n"
      << "[propagation]\nduration_days = 0.05\noutput_step_s = 60.0\n"
      << output;
    const fs::path p = tmp_ / "dep.toml";
    std::ofstream(p) << s.str();
    return p;
  }
  host::RunResult run(const host::Scenario& sc, const fs::path& out) {
    models_ = host::compose(sc, reg_, nullptr, {fs::path(SAILFORCE_SOURCE_DIR) / "share"});
    return host::run_scenario(sc, models_, out, host::RunOptions{});
  }

  fs::path tmp_;
  host::PluginRegistry reg_;
  host::ComposedModels models_;
};

TEST(DependentGeometry, RtnOfAKnownVector) {
  // r along x, v in the x–y plane with a radial part: R̂ = x̂, N̂ = ẑ, T̂ = ŷ.
  const Eigen::Vector3d r(7.0e6, 0, 0), v(300.0, 7500.0, 0);
  const Eigen::Vector3d rtn = host::rtn_components(r, v, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(rtn.x(), 1.0);
  EXPECT_DOUBLE_EQ(rtn.y(), 2.0);
  EXPECT_DOUBLE_EQ(rtn.z(), 3.0);
  // Retrograde in that plane: N̂ = −ẑ, T̂ = N̂ × R̂ = −ŷ.
  const Eigen::Vector3d back = host::rtn_components(r, Eigen::Vector3d(0, -7500.0, 0), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(back.y(), -2.0);
  EXPECT_DOUBLE_EQ(back.z(), -3.0);
}

TEST(DependentGeometry, ConeClockInvertsTheFixedPitchNormal) {
  const Eigen::Vector3d s = Eigen::Vector3d(0.3, -0.8, 0.52).normalized();
  const Eigen::Vector3d h = Eigen::Vector3d(-0.1, 0.4, 0.9);
  for (const double cone : {0.1, 0.5, 1.0, 1.4})
    for (const double clock : {-2.5, -0.7, 0.0, 0.3, 1.6, 3.0}) {
      const Eigen::Vector3d n = steering::normal_from_cone_clock(s, h, cone, clock);
      const host::ConeClock cc = host::cone_clock_of_normal(n, s, h);
      EXPECT_NEAR(cc.cone_rad, cone, 1e-12);
      EXPECT_NEAR(cc.clock_rad, clock, 1e-12) << "cone " << cone;
    }
  // clock = 0 tilts n̂ from ŝ towards ĥ: positive n̂·ĥ beyond ŝ·ĥ.
  const Eigen::Vector3d n0 = steering::normal_from_cone_clock(s, h, 0.5, 0.0);
  EXPECT_GT(n0.dot(h.normalized()), s.dot(h.normalized()));
}

TEST_F(Dependent, AlongTrackForceAndGravityInRtnAlongTheOrbit) {
  // Eccentric orbit: v̂ has a radial part a·(r̂·v̂) = a sin γ, computed here from the state.
  const host::Scenario sc = host::load_scenario(scenario(0.05, ""));
  models_ = host::compose(sc, reg_, nullptr, {});
  host::Dynamics dyn(models_.forces, *models_.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s,
                     sc.propagation.duration_s);
  const std::vector<std::string> cols = host::dependent_columns(dyn);
  ASSERT_EQ(cols[0], "epoch_utc");
  ASSERT_EQ(cols[1], "t_s");
  ASSERT_EQ(cols[2], "gravity.ax_gcrf_mps2");
  ASSERT_EQ(cols[8], "test.along_track.ax_gcrf_mps2");
  ASSERT_EQ(cols[12], "test.along_track.a_t_mps2");
  int rows = 0;
  host::propagate(dyn, sc.orbit.state, sc.propagation, [&](double t, const State& x) {
    const std::vector<double> v = host::dependent_values(dyn, t, x);
    ASSERT_EQ(v.size() + 2, cols.size());
    const Eigen::Vector3d r(x[0], x[1], x[2]), vel(x[3], x[4], x[5]);
    const double rn = r.norm(), vn = vel.norm();
    const double sin_gamma = r.dot(vel) / (rn * vn), cos_gamma = r.cross(vel).norm() / (rn * vn);
    // The values follow epoch_utc,t_s: gravity's six (a_r, a_t, a_n at 3..5), then the test model's.
    const double g = kMu_m3ps2 / (rn * rn);
    EXPECT_NEAR(v[3], -g, 1e-12 * g);
    EXPECT_NEAR(v[4], 0.0, 1e-12 * g);
    EXPECT_NEAR(v[5], 0.0, 1e-12 * g);
    EXPECT_NEAR(v[9], kA_mps2 * sin_gamma, 1e-14 * kA_mps2);
    EXPECT_NEAR(v[10], kA_mps2 * cos_gamma, 1e-14 * kA_mps2);
    EXPECT_NEAR(v[11], 0.0, 1e-14 * kA_mps2);
    EXPECT_GT(std::abs(sin_gamma), 1e-4);  // the radial part is really there
    ++rows;
  });
  EXPECT_GT(rows, 60);
}

TEST_F(Dependent, CircularOrbitAlongTrackIsAllTransverseInTheFile) {
  // Circular orbit: a_t = a, a_r = a sin γ stays tiny (e grows to ~1e-5 under the thrust).
  const host::Scenario sc = host::load_scenario(scenario(0.0, "[output]\ndependent = true\ndependent_step_s = 180\n"));
  EXPECT_TRUE(sc.output.dependent);
  const host::RunResult r = run(sc, tmp_ / "out");
  ASSERT_EQ(r.status, host::RunStatus::kCompleted) << r.message;
  const Table t = read_csv(tmp_ / "out/dependent.csv");
  // 0.05 d = 4320 s: t = 0, 180, …, 4320 (a multiple: the end is on the grid).
  ASSERT_EQ(t.rows.size(), 4320u / 180u + 1u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.num(i, "t_s"), 180.0 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(t.num(i, "test.along_track.a_t_mps2"), kA_mps2, 1e-8 * kA_mps2);
    EXPECT_LT(std::abs(t.num(i, "test.along_track.a_r_mps2")), 1e-3 * kA_mps2);
    EXPECT_LT(std::abs(t.num(i, "test.along_track.a_n_mps2")), 1e-13 * kA_mps2);
    const double a_norm =
        std::hypot(t.num(i, "test.along_track.ax_gcrf_mps2"), t.num(i, "test.along_track.ay_gcrf_mps2"),
                   t.num(i, "test.along_track.az_gcrf_mps2"));
    EXPECT_NEAR(a_norm, kA_mps2, 1e-11 * kA_mps2);
  }
  // The file disappears when the next run does not ask for it.
  run(host::load_scenario(scenario(0.0, "")), tmp_ / "out");
  EXPECT_FALSE(fs::exists(tmp_ / "out/dependent.csv"));
  EXPECT_TRUE(fs::exists(tmp_ / "out/summary.json"));
}

TEST_F(Dependent, StepMustBeAWholeMultipleOfTheOutputStep) {
  for (const std::string bad :
       {"dependent_step_s = 90", "dependent_step_s = 0", "dependent_step_s = -60", "dependent_step_s = 30"}) {
    try {
      host::load_scenario(scenario(0.0, "[output]\ndependent = true\n" + bad + "\n"));
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("dep.toml:"), std::string::npos) << m;
      EXPECT_NE(m.find("dependent_step_s"), std::string::npos) << m;
    }
  }
  EXPECT_NO_THROW(host::load_scenario(scenario(0.0, "[output]\ndependent = true\ndependent_step_s = 600\n")));
  // plots read trajectory.csv
  EXPECT_THROW(host::load_scenario(scenario(0.0, "[output]\ncsv = false\nplots = true\n")), ConfigError);
}

TEST_F(Dependent, DefaultJobColumnsPresentAndFinite) {
  host::Scenario sc = host::load_scenario(fs::path(SAILFORCE_SOURCE_DIR) / "share/scenarios/acs3-orbit-raising.toml");
  sc.propagation.duration_s = 3600.0;
  sc.output.dependent = true;
  const host::RunResult r = run(sc, tmp_ / "out");
  ASSERT_EQ(r.status, host::RunStatus::kCompleted) << r.message;
  const Table t = read_csv(tmp_ / "out/dependent.csv");
  ASSERT_EQ(t.rows.size(), 61u);
  EXPECT_EQ(t.rows[0][0], "2023-01-15T00:00:00.000Z");
  std::vector<std::string> want = {"epoch_utc", "t_s"};
  for (const std::string m : {"gravity", "srp.optical", "prp.spherical.optical"})
    for (const std::string c :
         {".ax_gcrf_mps2", ".ay_gcrf_mps2", ".az_gcrf_mps2", ".a_r_mps2", ".a_t_mps2", ".a_n_mps2"})
      want.push_back(m + c);
  for (const std::string c : {".flux_albedo_wpm2", ".flux_infrared_wpm2", ".normal_nadir_angle_deg"})
    want.push_back("prp.spherical.optical" + c);
  for (const std::string c :
       {"sail.nx_gcrf", "sail.ny_gcrf", "sail.nz_gcrf", "sail.cone_deg", "sail.clock_deg", "sun_fraction"})
    want.push_back(c);
  // Order: gravity's six, srp's six, prp's nine, the sail's, then the shadow factor.
  std::vector<std::string> got = t.header;
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    ASSERT_EQ(t.rows[i].size(), t.header.size());
    EXPECT_EQ(t.rows[i][0].size(), 24u) << t.rows[i][0];  // 2023-01-15T00:00:00.000Z
    for (std::size_t c = 1; c < t.header.size(); ++c)
      EXPECT_TRUE(std::isfinite(std::stod(t.rows[i][c]))) << t.header[c] << " row " << i;
    const double n = std::sqrt(std::pow(t.num(i, "sail.nx_gcrf"), 2) + std::pow(t.num(i, "sail.ny_gcrf"), 2) +
                               std::pow(t.num(i, "sail.nz_gcrf"), 2));
    EXPECT_NEAR(n, 1.0, 1e-12);
    EXPECT_GE(t.num(i, "sail.cone_deg"), 0.0);
    EXPECT_LE(t.num(i, "sail.cone_deg"), 90.0);
    EXPECT_GE(t.num(i, "sun_fraction"), 0.0);
    EXPECT_LE(t.num(i, "sun_fraction"), 1.0);
    EXPECT_GT(t.num(i, "prp.spherical.optical.flux_infrared_wpm2"), 100.0);  // Knocke OLR ~ 200 W/m²
    EXPECT_GE(t.num(i, "prp.spherical.optical.normal_nadir_angle_deg"), 0.0);
    EXPECT_LE(t.num(i, "prp.spherical.optical.normal_nadir_angle_deg"), 180.0);
    // SRP is on in full sunlight.
    const double srp = std::hypot(t.num(i, "srp.optical.ax_gcrf_mps2"), t.num(i, "srp.optical.ay_gcrf_mps2"),
                                  t.num(i, "srp.optical.az_gcrf_mps2"));
    if (t.num(i, "sun_fraction") == 1.0) {
      EXPECT_GT(srp, 1e-5);
    }
  }
}

}  // namespace
