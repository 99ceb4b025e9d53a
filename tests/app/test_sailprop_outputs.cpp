// `sailprop run` and its output folder, end to end through the built binary (issue 12,
// docs/hardening.md): names that would escape results/, OEM header injection, planted symlinks,
// a run owning its folder (no stale file beside a new summary), the folder checked before the
// propagation, and impacts reported as "impact" even when a model faults below the surface.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <sailprop_test_support.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef SAILFORCE_BAD_PLUGIN_DIR
#error "SAILFORCE_BAD_PLUGIN_DIR must name the directory of tests/bad_plugins"
#endif

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

// A short LEO run (0.02 d, 60 s output); each test replaces what it needs.
struct Scenario {
  std::string name = "\"outputs\"";  // as written in TOML
  std::string spacecraft = "[spacecraft]\nname = \"sail\"\ncharacteristic_acceleration_mm_s2 = 0.045\n";
  std::string orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.001\ninclination_deg = 51.6\nraan_deg = 30.0\n";
  std::string forces = "[[forces]]\nmodel = \"gravity\"\n";
  std::string propagation = "[propagation]\nduration_days = 0.02\noutput_step_s = 60.0\n";
  std::string output;
  std::string text() const {
    return "name = " + name + "\n\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n\n" + orbit + "\n" + spacecraft +
           "\n[attitude]\nlaw = \"sun-pointing\"\n\n" + forces + "\n" + propagation + "\n" + output;
  }
};
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

using Result = sailforce::test::ProgramResult;

class SailpropOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fresh_test_folder("sailprop-outputs");
    fs::create_directories(tmp_ / "work");
    out_ = tmp_ / "out";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  fs::path write(const Scenario& s, const std::string& file = "s.toml") {
    const fs::path p = tmp_ / file;
    std::ofstream(p) << s.text();
    return p;
  }
  // `sailprop [--plugin-dir BAD] run FILE [--output DIR]` in tmp/work (no --output: default).
  Result run(const fs::path& scenario, const fs::path& output, bool bad_plugins = false) {
    std::vector<std::string> args;
    if (bad_plugins) args = {"--plugin-dir", SAILFORCE_BAD_PLUGIN_DIR};
    args.insert(args.end(), {"run", scenario});
    if (!output.empty()) args.insert(args.end(), {"--output", output});
    return run_sailprop(args, {.cwd = tmp_ / "work"});
  }
  // Every entry below `dir`, for "nothing was written" checks.
  static std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(fs::relative(e.path(), dir).string());
    return out;
  }

  fs::path tmp_, out_;
};

TEST_F(SailpropOutputs, NamesThatWouldEscapeResultsAreRefusedAndNothingIsWritten) {
  // Default output folder results/<name>: none of these may write anything anywhere.
  const std::vector<std::string> names = {"\"..\"",       "\".\"", "\"../x\"",  "\"a/b\"",
                                          "\"/tmp/abs\"", "\"\"",  "\"a\\nb\"", "\"" + std::string(201, 'n') + "\"",
                                          "'a\\b'"};
  for (const auto& n : names) {
    SCOPED_TRACE(n);
    Scenario s;
    s.name = n;
    const Result r = run(write(s), {});
    EXPECT_EQ(r.exit_code, 2) << r.all();
    EXPECT_CONTAINS(r.err, "\"name\" = ");
    EXPECT_CONTAINS(r.err, "cannot be the output folder name");
    EXPECT_TRUE(listing(tmp_ / "work").empty()) << r.all();
    EXPECT_FALSE(fs::exists(tmp_ / "summary.json"));
    EXPECT_FALSE(fs::exists(tmp_ / "x"));
  }
}

TEST_F(SailpropOutputs, OemHeaderHasOneLinePerKeyAndNoInjectedLines) {
  // A newline in the spacecraft name would add a second REF_FRAME: refused, no output.
  Scenario bad;
  bad.spacecraft = "[spacecraft]\nname = \"sail\\nREF_FRAME = ITRF\"\n";
  const Result rb = run(write(bad), out_);
  EXPECT_EQ(rb.exit_code, 2) << rb.all();
  EXPECT_CONTAINS(rb.err, "cannot be the OEM OBJECT_NAME");
  EXPECT_FALSE(fs::exists(out_ / "trajectory.oem"));
  // Valid names with spaces and commas: one OBJECT_NAME, one REF_FRAME, the name as written.
  Scenario good;
  good.name = quoted("run, with comma");
  good.spacecraft = "[spacecraft]\nname = \"ACS3, test = 1\"\n";
  const Result r = run(write(good), out_);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const std::string oem = read_file(out_ / "trajectory.oem");
  std::istringstream in(oem);
  int ref_frames = 0, object_names = 0;
  for (std::string l; std::getline(in, l);) {
    ref_frames += l.rfind("REF_FRAME", 0) == 0;
    object_names += l.rfind("OBJECT_NAME", 0) == 0;
  }
  EXPECT_EQ(ref_frames, 1);
  EXPECT_EQ(object_names, 1);
  EXPECT_CONTAINS(oem, "OBJECT_NAME = ACS3, test = 1\n");
  // Without a spacecraft name the scenario name is the OBJECT_NAME (never empty).
  Scenario unnamed;
  unnamed.spacecraft = "[spacecraft]\ncharacteristic_acceleration_mm_s2 = 0.045\n";
  ASSERT_EQ(run(write(unnamed), out_).exit_code, 0);
  EXPECT_CONTAINS(read_file(out_ / "trajectory.oem"), "OBJECT_NAME = outputs\n");
}

TEST_F(SailpropOutputs, PlantedSymlinksAreNeverFollowed) {
  // Links at the old temporary names and at the output names themselves, all to a victim file.
  const fs::path victim = tmp_ / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_directories(out_);
  for (const std::string f : {"summary.json.tmp", "trajectory.csv.tmp", "trajectory.oem.tmp", ".summary.json.tmp",
                              "summary.json", "trajectory.csv", "trajectory.oem", "events.csv"})
    fs::create_symlink(victim, out_ / f);
  const Result r = run(write(Scenario{}), out_);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(read_file(victim), "precious\n");
  for (const std::string f : {"summary.json", "trajectory.csv", "trajectory.oem", "events.csv"}) {
    EXPECT_FALSE(fs::is_symlink(out_ / f)) << f;
    EXPECT_TRUE(fs::is_regular_file(out_ / f)) << f;
  }
  EXPECT_EQ(json::parse(read_file(out_ / "summary.json")).at("status"), "completed");
}

TEST_F(SailpropOutputs, ARunRemovesEveryOutputItDoesNotWriteThisTime) {
  ASSERT_EQ(run(write(Scenario{}), out_).exit_code, 0);
  ASSERT_TRUE(fs::exists(out_ / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(out_ / "trajectory.oem"));
  for (const auto& [csv, oem] : std::vector<std::pair<bool, bool>>{{false, true}, {true, false}, {false, false}}) {
    ASSERT_EQ(run(write(Scenario{}), out_).exit_code, 0);  // both again
    Scenario s;
    s.output =
        std::string("[output]\ncsv = ") + (csv ? "true" : "false") + "\noem = " + (oem ? "true" : "false") + "\n";
    const Result r = run(write(s), out_);
    ASSERT_EQ(r.exit_code, 0) << r.all();
    EXPECT_EQ(json::parse(read_file(out_ / "summary.json")).at("status"), "completed");
    EXPECT_EQ(fs::exists(out_ / "trajectory.csv"), csv);
    EXPECT_EQ(fs::exists(out_ / "trajectory.oem"), oem);
  }
}

TEST_F(SailpropOutputs, FailedValidationLeavesNoSummaryInTheDefaultFolder) {
  // Each bad scenario keeps the name "own": whatever fails (a key, the epoch after the name, a
  // model, the law, a duplicate), results/own/summary.json of the earlier good run must go.
  const fs::path summary = tmp_ / "work" / "results" / "own" / "summary.json";
  std::vector<Scenario> bad(6);
  bad[0].propagation = "[propagation]\nduration_dayz = 0.02\n";
  bad[1].orbit = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 0.0, 0.0]\n";
  bad[2].forces += "\n[[forces]]\nmodel = \"no.such.model\"\n";
  bad[3].forces += "\n[[forces]]\nmodel = \"gravity\"\n";
  bad[4].spacecraft = "[spacecraft]\nname = \"\"\n";
  bad[5].forces = "[[forces]]\nmodel = \"gravity\"\nzonal_degree = 99\n";
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(i);
    Scenario good;
    good.name = quoted("own");
    ASSERT_EQ(run(write(good, "good.toml"), {}).exit_code, 0);
    ASSERT_TRUE(fs::exists(summary));
    bad[i].name = quoted("own");
    const Result r = run(write(bad[i], "bad.toml"), {});
    EXPECT_EQ(r.exit_code, 2) << r.all();
    EXPECT_FALSE(fs::exists(summary)) << r.all();
  }
  // The name from the file stem (no name key) is found too.
  Scenario stem_good;
  stem_good.name = quoted("stem");
  ASSERT_EQ(run(write(stem_good), {}).exit_code, 0);
  ASSERT_TRUE(fs::exists(tmp_ / "work" / "results" / "stem" / "summary.json"));
  std::string text = bad[0].text();
  text.replace(0, text.find('\n') + 1, "");  // drop the name line
  std::ofstream(tmp_ / "stem.toml") << text;
  EXPECT_EQ(run(tmp_ / "stem.toml", {}).exit_code, 2);
  EXPECT_FALSE(fs::exists(tmp_ / "work" / "results" / "stem" / "summary.json"));
}

TEST_F(SailpropOutputs, OutputFolderIsCheckedBeforeThePropagation) {
  // 30 days would take a while: the error must come at once, naming the path.
  Scenario s;
  s.propagation = "[propagation]\nduration_days = 30.0\noutput_step_s = 60.0\n";
  const fs::path file = tmp_ / "plain-file";
  std::ofstream(file) << "keep\n";
  for (const fs::path& out : {file, file / "sub"}) {
    SCOPED_TRACE(out);
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run(write(s), out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 2) << r.all();
    EXPECT_CONTAINS(r.err, "output folder " + out.string() + ": ");
    EXPECT_LT(seconds, 5.0) << "the output folder was checked only after the propagation";
    EXPECT_EQ(read_file(file), "keep\n");
  }
  // A missing folder (and its parents) is created.
  const Result ok = run(write(Scenario{}), tmp_ / "new" / "deep");
  EXPECT_EQ(ok.exit_code, 0) << ok.all();
  EXPECT_TRUE(fs::exists(tmp_ / "new" / "deep" / "summary.json"));
}

// ---- impacts: detected before the models are asked (a model may fault below the surface)

struct ImpactCase {
  const char* what;
  std::string orbit, forces, propagation;
  double min_altitude_km;
};

TEST_F(SailpropOutputs, ImpactIsImpactEvenWhenAModelFaultsBelowTheImpactRadius) {
  // From apogee of a = 6500 km, e = 0.0125 (perigee altitude 40.6 km): the descent crosses
  // 100 km. A fault model throws or returns NaN below 6500 km radius (121.86 km altitude) and
  // 30 km; a real PRP model on a Cartesian orbit that falls into the Earth (perigee 3234 km).
  const std::string eccentric =
      "[orbit]\nsemi_major_axis_km = 6500.0\neccentricity = 0.0125\ninclination_deg = 51.6\n"
      "raan_deg = 30.0\ntrue_anomaly_deg = 180.0\n";
  const std::string falling = "[orbit]\nposition_km = [7000.0, 0.0, 0.0]\nvelocity_km_s = [0.0, 6.0, 1.0]\n";
  const auto fault = [](const std::string& model, double below_km) {
    return "\n[[forces]]\nmodel = \"" + model + "\"\nbelow_altitude_km = " + std::to_string(below_km) + "\n";
  };
  const std::string prp = "\n[[forces]]\nmodel = \"prp.spherical.optical\"\n";
  const std::string srp = "\n[[forces]]\nmodel = \"srp.optical\"\n";
  const auto prop = [](double min_alt, const std::string& integrator) {
    return "[propagation]\nduration_days = 0.1\nintegrator = \"" + integrator +
           "\"\nmin_altitude_km = " + std::to_string(min_alt) + "\n";
  };
  const std::vector<ImpactCase> cases = {
      {"throw below 6500 km radius, dp54", eccentric, fault("fault.throw_on_eval", 121.8637), prop(150.0, "dp54"),
       150.0},
      {"throw below 6500 km radius, rkf78", eccentric, fault("fault.throw_on_eval", 121.8637), prop(150.0, "rkf78"),
       150.0},
      {"NaN below 100 km, dp54", eccentric, fault("fault.nan", 100.0), prop(100.0, "dp54"), 100.0},
      {"Inf below 100 km, rkf78", eccentric, fault("fault.inf_after", 100.0), prop(100.0, "rkf78"), 100.0},
      {"PRP + SRP falling into the Earth, dp54", falling, prp + srp, prop(0.0, "dp54"), 0.0},
      {"PRP falling into the Earth, rkf78", falling, prp, prop(0.0, "rkf78"), 0.0},
      {"PRP falling to 50 km, shadow events", falling, prp + srp, prop(50.0, "dp54") + "shadow_events = true\n", 50.0},
  };
  for (const ImpactCase& c : cases) {
    SCOPED_TRACE(c.what);
    Scenario s;
    s.orbit = c.orbit;
    s.forces += c.forces;
    s.propagation = c.propagation;
    const Result r = run(write(s), out_, true);
    EXPECT_EQ(r.exit_code, 3) << r.all();
    const json j = json::parse(read_file(out_ / "summary.json"));
    EXPECT_EQ(j.at("status"), "impact") << j.dump(2);
    EXPECT_CONTAINS(j.at("message").get<std::string>(), "altitude fell below");
    EXPECT_NEAR(j.at("final").at("radial_altitude_km").get<double>(), c.min_altitude_km, 1e-3);  // located
    EXPECT_GE(j.at("events").get<long long>(), 1);
    EXPECT_LT(j.at("duration_done_days").get<double>(), 0.1);
  }
}

}  // namespace
