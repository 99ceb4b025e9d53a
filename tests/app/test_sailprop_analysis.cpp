// The analyst's outputs of `sailprop run` (issue 14), end to end through the built binary:
// eclipse events against the geometry of a circular orbit with the Sun in its plane, mean
// elements (two-body and J2 secular theory), the headline Δ(a − R), the OEM header
// (INTERPOLATION, OBJECT_ID), no negative zeros, and the command line (--version, global
// options after the subcommand).
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <sailprop_test_support.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#ifndef SAILFORCE_PROJECT_VERSION
#error "SAILFORCE_PROJECT_VERSION must be the version of project()"
#endif

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

constexpr double kPi = std::numbers::pi;
constexpr double kMu_km3s2 = 398600.4415;  // the gravity plugin's default
constexpr double kRe_km = 6378.1363;       // the Earth radius of the outputs and the shadow

using Result = sailforce::test::ProgramResult;

struct Scenario {
  std::string epoch = "2023-01-15T00:00:00";
  std::string orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.0\ninclination_deg = 51.6\nraan_deg = 30.0\n";
  std::string spacecraft = "[spacecraft]\nname = \"sail\"\ncharacteristic_acceleration_mm_s2 = 0.045\n";
  std::string forces = "[[forces]]\nmodel = \"gravity\"\n";
  std::string propagation = "[propagation]\nduration_days = 1.0\noutput_step_s = 60.0\n";
  std::string text() const {
    return "name = \"analysis\"\n\n[epoch]\nutc = \"" + epoch + "\"\n\n" + orbit + "\n" + spacecraft +
           "\n[attitude]\nlaw = \"sun-pointing\"\n\n" + forces + "\n" + propagation;
  }
};

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
CsvTable read_csv(const fs::path& p) {
  CsvTable t;
  std::istringstream in(read_file(p));
  bool first = true;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (first)
      t.header = cells;
    else
      t.rows.push_back(cells);
    first = false;
  }
  return t;
}

class SailpropAnalysis : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fresh_test_folder("sailprop-analysis");
    out_ = tmp_ / "out";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  fs::path write(const Scenario& s) {
    const fs::path p = tmp_ / "s.toml";
    std::ofstream(p) << s.text();
    return p;
  }
  // sailprop ARGS in tmp (its default results/ folder lands there).
  Result sailprop(const std::vector<std::string>& args) { return run_sailprop(args, {.cwd = tmp_}); }
  Result run(const Scenario& s) { return sailprop({"run", write(s), "--output", out_}); }

  fs::path tmp_, out_;
};

// A 1-day two-body circular orbit (a = 7000 km) in a plane that holds the Sun: polar, node at
// RA 0 at the March equinox 2023 (20 March 21:24 UTC), so the Sun (RA ≈ 0, dec ≈ 0) lies in
// the x-z plane. The satellite starts at the node, the subsolar point; the shadow's centre is
// at argument of latitude u = π + δ(t) (the Sun's declination, rising 0.39°/day), and the
// out-of-plane angle β is the Sun's right ascension (≈ 0.90°/day). Cylindrical shadow:
// duration T/π·acos(√(1 − (R/r)²)/cos β); the conical penumbra lasts a few seconds longer,
// the umbra a few seconds shorter (≈ ±9 s in total at 622 km).
TEST_F(SailpropAnalysis, EclipsesOfACircularOrbitWithTheSunInItsPlaneMatchTheGeometry) {
  Scenario s;
  s.epoch = "2023-03-20T21:24:00";
  s.orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.0\ninclination_deg = 90.0\nraan_deg = 0.0\n"
      "arg_perigee_deg = 0.0\ntrue_anomaly_deg = 0.0\n";
  const Result r = run(s);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  ASSERT_TRUE(fs::exists(out_ / "events.csv"));
  const CsvTable ev = read_csv(out_ / "events.csv");
  ASSERT_EQ(ev.header, (std::vector<std::string>{"epoch_utc", "t_s", "event"}));

  const double a = 7000.0, duration = 86400.0;
  const double n = std::sqrt(kMu_km3s2 / (a * a * a)), period = 2 * kPi / n;
  const double ddelta = 0.3979 * 2 * kPi / 365.2422 / 86400.0;  // dδ/dt [rad/s] at the equinox
  const double dalpha = 0.9175 * 2 * kPi / 365.2422 / 86400.0;  // dα/dt [rad/s] (cos ε · dλ/dt)
  // Eclipse k is centred where n t = π + δ(t) + 2πk.
  std::vector<double> centres;
  for (int k = 0;; ++k) {
    const double tc = (kPi + 2 * kPi * k) / (n - ddelta);
    if (tc > duration + period) break;
    centres.push_back(tc);
  }
  const auto cylinder = [&](double t) {
    const double beta = dalpha * t;
    return period / kPi * std::acos(std::sqrt(1 - (kRe_km / a) * (kRe_km / a)) / std::cos(beta));
  };
  // Entries whose start falls inside the run: the count the geometry gives.
  int expected_entries = 0;
  for (double tc : centres) expected_entries += tc - cylinder(tc) / 2 <= duration;
  ASSERT_GE(expected_entries, 14);  // 14.8 orbits

  // Well-formed, sorted, in the cycle penumbra → umbra → umbra exit → penumbra exit.
  const std::vector<std::string> cycle = {"penumbra_entry", "umbra_entry", "umbra_exit", "penumbra_exit"};
  const std::regex epoch_re(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z?)");
  double last_t = -1.0;
  std::vector<double> t_pen_in, t_umb_in, t_umb_out, t_pen_out;
  for (std::size_t i = 0; i < ev.rows.size(); ++i) {
    const auto& row = ev.rows[i];
    ASSERT_EQ(row.size(), 3u) << "events.csv row " << i + 2;
    EXPECT_TRUE(std::regex_match(row[0], epoch_re)) << row[0];
    const double t = std::stod(row[1]);
    EXPECT_GT(t, last_t) << "events.csv row " << i + 2 << " not after the previous one";
    last_t = t;
    EXPECT_EQ(row[2], cycle[i % 4]) << "events.csv row " << i + 2;
    (i % 4 == 0 ? t_pen_in : i % 4 == 1 ? t_umb_in : i % 4 == 2 ? t_umb_out : t_pen_out).push_back(t);
  }
  EXPECT_EQ(static_cast<int>(t_umb_in.size()), expected_entries);
  EXPECT_EQ(static_cast<int>(t_pen_in.size()), expected_entries);
  ASSERT_EQ(t_umb_out.size(), t_umb_in.size());  // the last eclipse ends before the run does
  ASSERT_EQ(t_pen_out.size(), t_pen_in.size());
  double shadow_total = 0.0, umbra_total = 0.0;
  for (std::size_t k = 0; k < t_umb_in.size(); ++k) {
    SCOPED_TRACE("eclipse " + std::to_string(k));
    const double cyl = cylinder(centres[k]);
    const double umbra = t_umb_out[k] - t_umb_in[k], shadow = t_pen_out[k] - t_pen_in[k];
    EXPECT_NEAR(umbra, cyl, 20.0);
    EXPECT_NEAR(shadow, cyl, 20.0);
    EXPECT_LT(umbra, cyl);
    EXPECT_GT(shadow, cyl);
    EXPECT_NEAR(0.5 * (t_umb_in[k] + t_umb_out[k]), centres[k], 20.0);
    shadow_total += shadow;
    umbra_total += umbra;
  }
  const json j = json::parse(read_file(out_ / "summary.json"));
  const json& e = j.at("eclipses");
  EXPECT_EQ(e.at("umbra_entries").get<int>(), expected_entries);
  EXPECT_EQ(e.at("penumbra_entries").get<int>(), expected_entries);
  EXPECT_NEAR(e.at("time_in_shadow_s").get<double>(), shadow_total, 0.01 * expected_entries);
  EXPECT_NEAR(e.at("time_in_umbra_s").get<double>(), umbra_total, 0.01 * expected_entries);
}

TEST_F(SailpropAnalysis, EveryRunWritesEventsCsvAndRemovesAStaleOne) {
  // An orbit that never sees the shadow in 0.02 d (starts at the subsolar point, 29 min): a
  // header only; a planted events.csv of an earlier run is gone.
  fs::create_directories(out_);
  std::ofstream(out_ / "events.csv") << "stale\n";
  Scenario s;
  s.epoch = "2023-03-20T21:24:00";
  s.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.0\ninclination_deg = 90.0\nraan_deg = 0.0\n";
  s.propagation = "[propagation]\nduration_days = 0.02\noutput_step_s = 60.0\n";
  const Result r = run(s);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(read_file(out_ / "events.csv"), "epoch_utc,t_s,event\n");
  const json j = json::parse(read_file(out_ / "summary.json"));
  EXPECT_EQ(j.at("eclipses").at("umbra_entries").get<int>(), 0);
  EXPECT_EQ(j.at("eclipses").at("time_in_shadow_s").get<double>(), 0.0);
}

TEST_F(SailpropAnalysis, TwoBodyMeanElementsAreTheOsculatingOnes) {
  Scenario s;
  s.orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.01\ninclination_deg = 51.6\nraan_deg = 30.0\n"
      "arg_perigee_deg = 40.0\n";
  const Result r = run(s);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const json j = json::parse(read_file(out_ / "summary.json"));
  const json& m = j.at("mean_elements");
  ASSERT_FALSE(m.at("initial").is_null()) << m.dump();
  ASSERT_FALSE(m.at("final").is_null()) << m.dump();
  const double period = 2 * kPi * std::sqrt(7000.0 * 7000.0 * 7000.0 / kMu_km3s2);
  for (const char* which : {"initial", "final"}) {
    SCOPED_TRACE(which);
    const json& w = m.at(which);
    EXPECT_NEAR(w.at("a_km").get<double>(), 7000.0, 1e-4);
    EXPECT_NEAR(w.at("e").get<double>(), 0.01, 1e-7);
    EXPECT_NEAR(w.at("i_deg").get<double>(), 51.6, 1e-7);
    EXPECT_NEAR(w.at("raan_deg").get<double>(), 30.0, 1e-7);
    EXPECT_NEAR(w.at("argp_deg").get<double>(), 40.0, 1e-5);
    EXPECT_NEAR(w.at("window_end_s").get<double>() - w.at("window_start_s").get<double>(), period, 1e-2);
  }
  EXPECT_EQ(m.at("initial").at("window_start_s").get<double>(), 0.0);
  EXPECT_NEAR(m.at("final").at("window_end_s").get<double>(), 86400.0, 1e-6);
  EXPECT_NEAR(j.at("mean_altitude_change_km").get<double>(), 0.0, 1e-4);
  // Δ(a − R) is Δa; the radial altitude |r| − R of the initial state is a(1 − e) − R at perigee.
  EXPECT_DOUBLE_EQ(j.at("altitude_change_km").get<double>(), j.at("semi_major_axis_change_km").get<double>());
  EXPECT_NEAR(j.at("initial").at("radial_altitude_km").get<double>(), 7000.0 * 0.99 - kRe_km, 1e-6);
  EXPECT_FALSE(j.at("initial").contains("altitude_km"));
  EXPECT_CONTAINS(r.out, "altitude change (a - R): ");
  EXPECT_CONTAINS(r.out, "mean elements");
}

// Secular J2 theory: dΩ/dt = −(3/2) n J2 (R/p)² cos i, dω/dt = (3/4) n J2 (R/p)² (5 cos² i − 1),
// ⟨a⟩ constant. Over 1 day at 7000 km, i = 51.6°: ΔΩ ≈ −4.6°; the osculating a swings by
// ±(3/2) J2 R²/a sin² i ≈ ±5 km twice an orbit, the mean a must not.
TEST_F(SailpropAnalysis, J2MeanElementsFollowSecularTheory) {
  Scenario s;
  s.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.001\ninclination_deg = 51.6\nraan_deg = 30.0\n";
  s.forces = "[[forces]]\nmodel = \"gravity\"\nj2 = 1.08263e-3\n";
  const Result r = run(s);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const json j = json::parse(read_file(out_ / "summary.json"));
  const json& m0 = j.at("mean_elements").at("initial");
  const json& m1 = j.at("mean_elements").at("final");
  ASSERT_FALSE(m0.is_null() || m1.is_null()) << j.at("mean_elements").dump();
  const double a = m0.at("a_km").get<double>(), i = m0.at("i_deg").get<double>() * kPi / 180.0;
  const double n = std::sqrt(kMu_km3s2 / (a * a * a)), j2 = 1.08263e-3, k = j2 * (kRe_km / a) * (kRe_km / a);
  const double dt = 0.5 * (m1.at("window_start_s").get<double>() + m1.at("window_end_s").get<double>()) -
                    0.5 * (m0.at("window_start_s").get<double>() + m0.at("window_end_s").get<double>());
  const double draan_theory = -1.5 * n * k * std::cos(i) * dt * 180.0 / kPi;
  double draan = m1.at("raan_deg").get<double>() - m0.at("raan_deg").get<double>();
  if (draan > 180.0) draan -= 360.0;
  EXPECT_NEAR(draan, draan_theory, 0.01 * std::abs(draan_theory)) << "theory " << draan_theory << " deg";
  EXPECT_NEAR(j.at("mean_altitude_change_km").get<double>(), 0.0, 0.05);
  EXPECT_NEAR(m1.at("i_deg").get<double>(), m0.at("i_deg").get<double>(), 1e-3);
}

TEST_F(SailpropAnalysis, MeanElementsAreNullWithAReasonWhenTheyCannotBeFormed) {
  Scenario shortrun;
  shortrun.propagation = "[propagation]\nduration_days = 0.02\noutput_step_s = 60.0\n";
  ASSERT_EQ(run(shortrun).exit_code, 0);
  json j = json::parse(read_file(out_ / "summary.json"));
  EXPECT_TRUE(j.at("mean_elements").at("initial").is_null());
  EXPECT_TRUE(j.at("mean_elements").at("final").is_null());
  EXPECT_TRUE(j.at("mean_altitude_change_km").is_null());
  EXPECT_CONTAINS(j.at("mean_elements").at("reason").get<std::string>(), "shorter than one orbital period");

  Scenario coarse;  // T = 5828.5 s: 1000 s gives 5 samples in a period
  coarse.propagation = "[propagation]\nduration_days = 1.0\noutput_step_s = 1000.0\n";
  const Result r = run(coarse);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  j = json::parse(read_file(out_ / "summary.json"));
  EXPECT_TRUE(j.at("mean_elements").at("initial").is_null());
  EXPECT_CONTAINS(j.at("mean_elements").at("reason").get<std::string>(), "at least 8 needed");
  EXPECT_CONTAINS(r.out, "mean elements: none (");
}

TEST_F(SailpropAnalysis, OemHasInterpolationObjectIdAndNoNegativeZeros) {
  // Equatorial orbit: z and vz are zero (or a rounding away from it) at every sample.
  Scenario s;
  s.orbit = "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.0\ninclination_deg = 0.0\nraan_deg = 0.0\n";
  s.spacecraft += "object_id = \"2024-001A\"\n";
  s.propagation = "[propagation]\nduration_days = 0.1\noutput_step_s = 60.0\n";
  const Result r = run(s);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const std::string oem = read_file(out_ / "trajectory.oem");
  EXPECT_CONTAINS(oem, "\nOBJECT_NAME = sail\n");
  EXPECT_CONTAINS(oem, "\nOBJECT_ID = 2024-001A\n");
  EXPECT_CONTAINS(oem,
                  "\nSTOP_TIME = 2023-01-15T02:24:00.000Z\nINTERPOLATION = HERMITE\nINTERPOLATION_DEGREE = 5\n"
                  "META_STOP\n");
  const std::string csv = read_file(out_ / "trajectory.csv");
  const std::regex negative_zero(R"((^|[ ,])-0\.0+(e[+-]\d+)?([ ,\n]|$))");
  EXPECT_FALSE(std::regex_search(oem, negative_zero)) << oem.substr(0, 2000);
  EXPECT_FALSE(std::regex_search(csv, negative_zero)) << csv.substr(0, 2000);
  EXPECT_CONTAINS(oem, " 0.000000000 ");  // z is printed, as a zero without sign
  EXPECT_EQ(read_csv(out_ / "trajectory.csv").header.back(), "radial_altitude_km");

  // Default UNKNOWN; a newline is refused naming the key.
  Scenario d;
  d.propagation = "[propagation]\nduration_days = 0.01\noutput_step_s = 60.0\n";
  ASSERT_EQ(run(d).exit_code, 0);
  EXPECT_CONTAINS(read_file(out_ / "trajectory.oem"), "\nOBJECT_ID = UNKNOWN\n");
  Scenario bad = d;
  bad.spacecraft += "object_id = \"A\\nREF_FRAME = ITRF\"\n";
  const Result rb = run(bad);
  EXPECT_EQ(rb.exit_code, 2) << rb.all();
  EXPECT_CONTAINS(rb.err, "object_id");
  EXPECT_CONTAINS(rb.err, "cannot be the OEM OBJECT_ID");
}

TEST_F(SailpropAnalysis, VersionIsTheProjectVersion) {
  const Result r = sailprop({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(r.out, std::string("sailprop ") + SAILFORCE_PROJECT_VERSION + "\n");
}

TEST_F(SailpropAnalysis, GlobalOptionsAreAcceptedAfterTheSubcommand) {
  Scenario s;
  s.propagation = "[propagation]\nduration_days = 0.01\noutput_step_s = 60.0\n";
  const fs::path f = write(s);
  // info logs the run's start line; warn does not: the option after the subcommand takes effect.
  const Result info = sailprop({"run", f, "--output", out_, "--log-level", "info"});
  ASSERT_EQ(info.exit_code, 0) << info.all();
  EXPECT_CONTAINS(info.err, "[info]");
  const Result warn = sailprop({"run", f, "--log-level", "warn", "--output", out_});
  ASSERT_EQ(warn.exit_code, 0) << warn.all();
  EXPECT_EQ(warn.err.find("[info]"), std::string::npos) << warn.err;
  // --plugin-dir after the subcommand: an empty directory is searched first, the run still works.
  fs::create_directories(tmp_ / "empty");
  const Result dir = sailprop({"run", f, "--plugin-dir", tmp_ / "empty", "--output", out_});
  EXPECT_EQ(dir.exit_code, 0) << dir.all();
  const Result plugins = sailprop({"plugins", "--json", "--plugin-dir", tmp_ / "empty"});
  ASSERT_EQ(plugins.exit_code, 0) << plugins.all();
  const json pj = json::parse(plugins.out);
  ASSERT_FALSE(pj.at("search_dirs").empty());
  EXPECT_EQ(fs::path(pj.at("search_dirs").front().get<std::string>()), tmp_ / "empty");
  // A bad value or an unknown option after the subcommand is still refused.
  const Result bad = sailprop({"run", f, "--log-level", "loud"});
  EXPECT_NE(bad.exit_code, 0) << bad.all();
  EXPECT_EQ(bad.exit_code, sailprop({"--log-level", "loud", "run", f}).exit_code);  // as before the subcommand
  EXPECT_CONTAINS(bad.all(), "--log-level: loud not in");
  const Result unknown = sailprop({"run", f, "--frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.all();
  EXPECT_CONTAINS(unknown.err, "--frobnicate");
}

}  // namespace
