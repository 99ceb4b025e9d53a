// Integrator events, end to end through the built binary. Steering-law switches: the optical
// orbit-raising law jumps to feathered where the best SRP force along v̂ reaches zero (twice an
// orbit for a noon-midnight orbit); with `switch_events` the jump is located, so the altitude gain
// converges with the tolerance like a smooth problem's: the claim checked here is that 1e-11 and
// 1e-13 agree to a few millimetres over 2 days, where steps straddling the jump (the attitude
// and with it the PRP force jump; the SRP's force along v̂ is zero there) cost 19 cm. Shadow
// boundaries: in a grazing season every penumbra pass is one entry and one exit, also passes
// shorter than a step (the sign of the shadow function at the step's ends misses those).
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sailprop_test_support.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

// ACS3 at 715 km, sun-synchronous, LTAN 12:00 (the Sun near the orbit plane: the law feathers
// twice an orbit), gravity + optical SRP + optical PRP (Knocke flux), no shadow, 2 days.
// Tolerances as TOML text: rel_tol, and abs_tol 1e3 × rel_tol (m, m/s), as the fast sweep pairs them.
std::string scenario(const std::string& law, const std::string& optimizer, const std::string& rel_tol,
                     const std::string& abs_tol, bool events, const std::string& shadow = "none", double ltan_h = 12.0,
                     double days = 2.0) {
  return "name = \"switches\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
         "[orbit]\nsemi_major_axis_km = 7093.1363\neccentricity = 0.0\ninclination_deg = 98.2490\nltan_h = " +
         std::to_string(ltan_h) +
         "\n"
         "arg_perigee_deg = 0.0\ntrue_anomaly_deg = 0.0\n"
         "[spacecraft]\nname = \"ACS3\"\ncharacteristic_acceleration_mm_s2 = 0.045\noptics = \"acs3\"\n"
         "[attitude]\nlaw = \"" +
         law + "\"\noptimizer = \"" + optimizer + "\"\n[environment]\nshadow = \"" + shadow +
         "\"\n"
         "[[forces]]\nmodel = \"gravity\"\n[[forces]]\nmodel = \"srp.optical\"\n"
         "[[forces]]\nmodel = \"prp.spherical.optical\"\nflux = \"knocke\"\n"
         "[propagation]\nduration_days = " +
         std::to_string(days) + "\nintegrator = \"rkf78\"\nrel_tol = " + rel_tol + "\nabs_tol = " + abs_tol +
         "\noutput_step_s = 60.0\nswitch_events = " + (events ? "true" : "false") +
         "\nshadow_events = " + (shadow == "none" ? "false" : "true") + "\n";
}

class SwitchEvents : public ::testing::Test {
 protected:
  void SetUp() override { tmp_ = fresh_test_folder("sailprop-switch-events"); }
  void TearDown() override { fs::remove_all(tmp_); }

  json run(const std::string& text, const std::string& tag) {
    const fs::path file = tmp_ / (tag + ".toml");
    std::ofstream(file) << text;
    const fs::path out = tmp_ / tag;
    const auto r = run_sailprop({"--log-level", "warn", "run", file.string(), "--output", out.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    last_events_csv_ = read_file(out / "events.csv");
    return json::parse(read_file(out / "summary.json"));
  }
  std::string last_events_csv_;
  fs::path tmp_;
};

TEST_F(SwitchEvents, OrbitRaisingGainConvergesWithTheFeatheringLocated) {
  const json loose = run(scenario("orbit-raising", "optical", "1e-11", "1e-8", true), "loose");
  const json tight = run(scenario("orbit-raising", "optical", "1e-13", "1e-10", true), "tight");
  const double d_m =
      1e3 * std::abs(loose["altitude_change_km"].get<double>() - tight["altitude_change_km"].get<double>());
  EXPECT_LT(d_m, 0.01) << "1e-11 vs 1e-13 altitude gain, m";
  // Two feathering switches an orbit (period ≈ 99 min: 29 orbits), each located once: the same
  // count at both tolerances (no spurious restarts after an event).
  const int n = loose["events"].get<int>();
  EXPECT_GE(n, 56);
  EXPECT_LE(n, 60);
  EXPECT_EQ(tight["events"].get<int>(), n);
}

TEST_F(SwitchEvents, IdealOptimizerHasNoFeatheringSwitch) {
  // The ideal sail's optimum reaches the edge-on attitude continuously: nothing to locate.
  const json r = run(scenario("orbit-raising", "ideal", "1e-10", "1e-7", true), "ideal");
  EXPECT_EQ(r["events"].get<int>(), 0);
}

TEST_F(SwitchEvents, InclinationChangeLocatesItsTargetFlipEveryHalfOrbit) {
  const json r = run(scenario("inclination-change", "optical", "1e-10", "1e-7", true), "inclination");
  const int n = r["events"].get<int>();  // cos u = 0 twice an orbit; the Sun stays ~90° off ±ĥ
  EXPECT_GE(n, 56);
  EXPECT_LE(n, 60);
}

TEST_F(SwitchEvents, EveryGrazingPenumbraPassIsLocatedOnce) {
  // LTAN 20:00 in January: 61 penumbra passes of 2–3 min in 10 days, none reaching the umbra
  // after the first, comparable to the 1e-10 steps (≈ 160 s). The shadow events alone (the
  // ideal optimizer has no switch): as many integrator events as penumbra crossings in
  // events.csv (located independently, on the output samples); without the dip scan passes
  // inside one step were missed, and after an event at a rounding-level root restarts doubled
  // the count (178 for these 123 crossings).
  const json r = run(scenario("orbit-raising", "ideal", "1e-10", "1e-7", false, "conical-hard", 20.0, 10.0), "graze");
  int crossings = 0;
  for (std::size_t at = 0; (at = last_events_csv_.find("penumbra_", at)) != std::string::npos; ++at) ++crossings;
  EXPECT_GT(crossings, 100);
  EXPECT_EQ(r["events"].get<int>(), crossings);
  // And the gain agrees with a tight run's (4 cm apart; 3.9 m when passes inside a step were
  // missed): a missed pass, or a segment left frozen on the wrong side, moves it by metres to
  // kilometres.
  const json tight =
      run(scenario("orbit-raising", "ideal", "1e-12", "1e-9", false, "conical-hard", 20.0, 10.0), "graze-tight");
  EXPECT_LT(1e3 * std::abs(r["altitude_change_km"].get<double>() - tight["altitude_change_km"].get<double>()), 0.1);
}

}  // namespace
