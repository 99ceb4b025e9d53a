// End to end through the built `sailprop` binary: run, eval and plugins on the shipped
// two-body-leo scenario, outputs checked against the scenario's own numbers and an analytic
// Kepler solution written here; a bad scenario must fail cleanly.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sailprop_test_support.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Earth GM of the paper (Wertz & Larson, model.md §1), km³/s²; the gravity model's default.
constexpr double kMu_km3ps2 = 398600.4415;
constexpr double kRe_km = 6378.1363;

// share/scenarios/two-body-leo.toml, as written there.
constexpr double kA_km = 7000.0, kE = 0.001, kInc_deg = 51.6, kRaan_deg = 30.0, kArgp_deg = 45.0;
constexpr double kDuration_s = 86400.0, kOutputStep_s = 60.0;

const fs::path kScenario = fs::path(SAILFORCE_SOURCE_DIR) / "share" / "scenarios" / "two-body-leo.toml";

// Kepler position [km] of the scenario's orbit at t (starts at perigee, ν0 = M0 = 0).
std::array<double, 3> kepler_position_km(double t_s) {
  const double n = std::sqrt(kMu_km3ps2 / (kA_km * kA_km * kA_km));
  const double m = std::fmod(n * t_s, 2 * kPi);
  double ea = m;
  for (int k = 0; k < 50; ++k) ea -= (ea - kE * std::sin(ea) - m) / (1 - kE * std::cos(ea));
  const double xp = kA_km * (std::cos(ea) - kE), yp = kA_km * std::sqrt(1 - kE * kE) * std::sin(ea);
  const double cO = std::cos(kRaan_deg * kDeg), sO = std::sin(kRaan_deg * kDeg), cw = std::cos(kArgp_deg * kDeg),
               sw = std::sin(kArgp_deg * kDeg), ci = std::cos(kInc_deg * kDeg), si = std::sin(kInc_deg * kDeg);
  const double P[3] = {cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si};
  const double Q[3] = {-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si};
  return {xp * P[0] + yp * Q[0], xp * P[1] + yp * Q[1], xp * P[2] + yp * Q[2]};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

using Result = sailforce::test::ProgramResult;

class Sailprop : public ::testing::Test {
 protected:
  void SetUp() override { tmp_ = fresh_test_folder("sailprop-e2e"); }
  void TearDown() override { fs::remove_all(tmp_); }

  // sailprop ARGS, standard input from /dev/null.
  static Result sailprop(const std::vector<std::string>& args) { return run_sailprop(args); }

  fs::path tmp_;
};

TEST_F(Sailprop, RunTwoBodyLeoWritesDocumentedOutputs) {
  ASSERT_TRUE(fs::exists(kScenario)) << kScenario;
  const fs::path out = tmp_ / "out";
  const Result r = sailprop({"run", kScenario, "--output", out});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(out / "trajectory.oem"));
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  for (const char* f : {"trajectory.csv.tmp", "trajectory.oem.tmp", "summary.json.tmp"})
    EXPECT_FALSE(fs::exists(out / f)) << f;

  // --- summary.json
  const json j = json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(j.at("scenario"), "two-body-leo");
  EXPECT_EQ(j.at("status"), "completed");
  const char* element_keys[] = {"semi_major_axis_km", "eccentricity",     "inclination_deg",   "raan_deg",
                                "arg_perigee_deg",    "true_anomaly_deg", "radial_altitude_km"};
  for (const char* side : {"initial", "final"})
    for (const char* k : element_keys) EXPECT_TRUE(j.at(side).contains(k)) << side << "." << k;
  for (const char* k : {"altitude_change_km", "inclination_change_deg", "run_time_s", "steps", "function_evaluations"})
    EXPECT_TRUE(j.contains(k)) << k;
  const json& ini = j.at("initial");
  EXPECT_NEAR(ini.at("semi_major_axis_km").get<double>(), kA_km, 1e-6);
  EXPECT_NEAR(ini.at("eccentricity").get<double>(), kE, 1e-10);
  EXPECT_NEAR(ini.at("inclination_deg").get<double>(), kInc_deg, 1e-9);
  EXPECT_NEAR(ini.at("raan_deg").get<double>(), kRaan_deg, 1e-9);
  EXPECT_NEAR(ini.at("arg_perigee_deg").get<double>(), kArgp_deg, 1e-6);
  const double ta0 = ini.at("true_anomaly_deg").get<double>();
  EXPECT_LT(std::min(ta0, 360.0 - ta0), 1e-6);
  // At perigee: r = a (1 − e) = 6993 km → 614.8637 km above the 6378.1363 km sphere.
  EXPECT_NEAR(ini.at("radial_altitude_km").get<double>(), kA_km * (1 - kE) - kRe_km, 1e-9);
  // Two-body: the final state is the Kepler state one day later (r = a (1 − e cos E)).
  const auto rf = kepler_position_km(kDuration_s);
  const double alt_f = std::sqrt(rf[0] * rf[0] + rf[1] * rf[1] + rf[2] * rf[2]) - kRe_km;
  const json& fin = j.at("final");
  EXPECT_NEAR(fin.at("radial_altitude_km").get<double>(), alt_f, 1e-3);
  EXPECT_NEAR(fin.at("semi_major_axis_km").get<double>(), kA_km, 1e-6);
  EXPECT_NEAR(fin.at("inclination_deg").get<double>(), kInc_deg, 1e-8);
  // The altitude change is that of h = a − R (two-body: none), not of the radial altitude.
  EXPECT_NEAR(j.at("altitude_change_km").get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j.at("altitude_change_km").get<double>(),
              fin.at("semi_major_axis_km").get<double>() - ini.at("semi_major_axis_km").get<double>(), 1e-12);
  EXPECT_NEAR(j.at("inclination_change_deg").get<double>(), 0.0, 1e-8);
  EXPECT_GE(j.at("run_time_s").get<double>(), 0.0);
  const long long steps = j.at("steps").get<long long>();
  EXPECT_GT(steps, 0);
  EXPECT_GE(j.at("function_evaluations").get<long long>(), 6 * steps);  // dp54: ≥ 6 new stages per step
  ASSERT_TRUE(j.at("plugins").is_array());
  ASSERT_EQ(j.at("plugins").size(), 1u);
  for (const auto& p : j.at("plugins")) {
    EXPECT_EQ(p.at("model"), "gravity");
    EXPECT_EQ(p.at("plugin"), "gravity");
    EXPECT_TRUE(p.at("version").is_string());
    EXPECT_FALSE(p.at("version").get<std::string>().empty());
  }

  // --- trajectory.csv
  const auto csv = lines_of(read_file(out / "trajectory.csv"));
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(
      csv[0],
      "epoch_utc,t_s,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s,a_km,e,i_deg,raan_deg,argp_deg,ta_deg,radial_altitude_km");
  const std::size_t rows = static_cast<std::size_t>(kDuration_s / kOutputStep_s) + 1;  // 1441
  ASSERT_EQ(csv.size() - 1, rows);
  std::vector<std::string> csv_epochs;
  double prev_t = -1.0;
  for (std::size_t k = 1; k < csv.size(); ++k) {
    const auto f = split(csv[k], ',');
    ASSERT_EQ(f.size(), 15u) << csv[k];
    csv_epochs.push_back(f[0]);
    const double t = std::stod(f[1]);
    EXPECT_GT(t, prev_t) << "row " << k;
    EXPECT_DOUBLE_EQ(t, kOutputStep_s * static_cast<double>(k - 1)) << "row " << k;
    prev_t = t;
  }
  // First and last rows against the Kepler positions (CSV has 1e-9 km resolution; 1 m at the end).
  for (const std::size_t k : {std::size_t{1}, csv.size() - 1}) {
    const auto f = split(csv[k], ',');
    const auto ref = kepler_position_km(std::stod(f[1]));
    const double d = std::hypot(std::stod(f[2]) - ref[0], std::stod(f[3]) - ref[1], std::stod(f[4]) - ref[2]);
    EXPECT_LT(d, k == 1 ? 1e-8 : 1e-3) << csv[k];
  }
  EXPECT_EQ(csv_epochs.front(), "2023-01-15T00:00:00.000Z");
  EXPECT_EQ(csv_epochs.back(), "2023-01-16T00:00:00.000Z");

  // --- trajectory.oem
  const auto oem = lines_of(read_file(out / "trajectory.oem"));
  ASSERT_FALSE(oem.empty());
  EXPECT_EQ(oem[0].rfind("CCSDS_OEM_VERS", 0), 0u) << oem[0];
  auto find_line = [&](const std::string& prefix) {
    for (std::size_t k = 0; k < oem.size(); ++k)
      if (oem[k].rfind(prefix, 0) == 0) return static_cast<long>(k);
    return -1L;
  };
  const long meta_start = find_line("META_START"), meta_stop = find_line("META_STOP");
  ASSERT_GE(meta_start, 0);
  ASSERT_GT(meta_stop, meta_start);
  const long ref_frame = find_line("REF_FRAME"), time_system = find_line("TIME_SYSTEM");
  EXPECT_GT(ref_frame, meta_start);
  EXPECT_LT(ref_frame, meta_stop);
  EXPECT_GT(time_system, meta_start);
  EXPECT_LT(time_system, meta_stop);
  std::vector<std::string> oem_epochs;
  for (std::size_t k = static_cast<std::size_t>(meta_stop) + 1; k < oem.size(); ++k) {
    if (oem[k].empty() || oem[k].rfind("COMMENT", 0) == 0) continue;
    std::istringstream in(oem[k]);
    std::vector<std::string> f;
    for (std::string w; in >> w;) f.push_back(w);
    ASSERT_EQ(f.size(), 7u) << oem[k];  // epoch x y z vx vy vz
    oem_epochs.push_back(f[0]);
  }
  EXPECT_EQ(oem_epochs.size(), rows);
  EXPECT_EQ(oem_epochs, csv_epochs);
}

TEST_F(Sailprop, PluginsJsonListsGravityAsLoaded) {
  const Result r = sailprop({"plugins", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  bool found = false;
  for (const auto& f : j.at("files")) {
    if (f.at("plugin") != "gravity") continue;
    found = true;
    EXPECT_EQ(f.at("status"), "loaded") << f.dump();
    const auto models = f.at("models").get<std::vector<std::string>>();
    EXPECT_NE(std::find(models.begin(), models.end(), "gravity"), models.end());
  }
  EXPECT_TRUE(found) << r.out;
}

// At perigee r = a (1 − e) = 6993 km, so |a| = μ/r² = 398600.4415/6993² km/s² = 8.1509967 m/s²,
// directed to the Earth's centre.
TEST_F(Sailprop, EvalPrintsPointMassAccelerationAtInitialPosition) {
  const double r_km = kA_km * (1 - kE);
  const double g = kMu_km3ps2 / (r_km * r_km) * 1e3;  // m/s²
  const auto r0 = kepler_position_km(0.0);

  const Result text = sailprop({"eval", kScenario});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  const std::size_t line = text.out.find("gravity");
  ASSERT_NE(line, std::string::npos) << text.out;
  const std::size_t bar = text.out.find("|a| = ", line);
  ASSERT_NE(bar, std::string::npos) << text.out;
  EXPECT_NEAR(std::stod(text.out.substr(bar + 6)), g, 1e-9 * g) << text.out;  // printed with 10 digits

  const Result js = sailprop({"eval", kScenario, "--json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  const json j = json::parse(js.out);
  const auto pos = j.at("position_gcrf_km").get<std::vector<double>>();
  ASSERT_EQ(pos.size(), 3u);
  EXPECT_LT(std::hypot(pos[0] - r0[0], pos[1] - r0[1], pos[2] - r0[2]), 1e-8);
  ASSERT_EQ(j.at("models").size(), 1u);
  const json& m = j.at("models")[0];
  EXPECT_EQ(m.at("model"), "gravity");
  EXPECT_NEAR(m.at("magnitude_mps2").get<double>(), g, 1e-12 * g);
  const auto a = m.at("acceleration_gcrf_mps2").get<std::vector<double>>();
  ASSERT_EQ(a.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], -g * r0[k] / r_km, 1e-11 * g) << k;
}

TEST_F(Sailprop, BadScenarioFailsNamingTheKeyAndWritesNoSummary) {
  std::string good = read_file(kScenario);
  ASSERT_NE(good.find("rel_tol = 1e-12"), std::string::npos);
  struct Case {
    std::string from, to, key;
  };
  const Case cases[] = {
      {"rel_tol = 1e-12", "rel_tl = 1e-12", "\"rel_tl\""},                   // load_scenario()
      {"model = \"gravity\"", "model = \"gravty\"", "\"gravty\""},           // compose()
      {"duration_days = 1.0", "duration_days = -1.0", "\"duration_days\""},  // range check
  };
  for (const Case& c : cases) {
    std::string text = good;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const fs::path scenario = tmp_ / "bad.toml";
    std::ofstream(scenario) << text;
    const fs::path out = tmp_ / "out-bad";
    fs::remove_all(out);
    fs::create_directories(out);
    const Result r = sailprop({"run", scenario, "--output", out});
    EXPECT_NE(r.exit_code, 0) << c.to;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.to << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(scenario.string()), std::string::npos) << "stderr: " << r.err;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << c.to;
  }
}

}  // namespace
