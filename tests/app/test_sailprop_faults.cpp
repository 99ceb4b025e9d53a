// Faults during `sailprop run`, end to end through the built binary (docs/hardening.md):
// - plugin faults (tests/bad_plugins/fault_models.cpp, loaded with --plugin-dir): a factory that
//   throws, an acceleration that throws (std and non-std), NaN and Inf results. The run must end
//   with a message naming the plugin, the model, the epoch and the state; never an abort;
// - numerical ends: impact, step-size underflow, too many steps, interruption by SIGTERM;
// - summary.json: written last, and never left claiming success after a failed run.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sailprop_test_support.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef SAILFORCE_BAD_PLUGIN_DIR
#error "SAILFORCE_BAD_PLUGIN_DIR must name the directory of tests/bad_plugins"
#endif

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using sailforce::test::fresh_test_folder;
using sailforce::test::read_file;
using sailforce::test::run_sailprop;

// A short LEO run (0.05 d = 72 min, 60 s output) with `extra` appended (more [[forces]] or keys),
// `propagation` replacing the [propagation] table and `orbit` the [orbit] table.
struct Scenario {
  std::string orbit =
      "[orbit]\nsemi_major_axis_km = 7000.0\neccentricity = 0.001\ninclination_deg = 51.6\nraan_deg = 30.0\n"
      "arg_perigee_deg = 45.0\ntrue_anomaly_deg = 0.0\n";
  std::string forces = "[[forces]]\nmodel = \"gravity\"\n";
  std::string propagation = "[propagation]\nduration_days = 0.05\noutput_step_s = 60.0\n";
  std::string text() const {
    return "name = \"faults\"\n\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n\n" + orbit +
           "\n[spacecraft]\nname = \"sail\"\n\n[attitude]\nlaw = \"sun-pointing\"\n\n" + forces + "\n" + propagation;
  }
};

using Result = sailforce::test::ProgramResult;

class SailpropFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = fresh_test_folder("sailprop-faults");
    out_ = tmp_ / "out";
  }
  void TearDown() override { fs::remove_all(tmp_); }

  fs::path write(const Scenario& s, const std::string& name = "faults.toml") {
    const fs::path p = tmp_ / name;
    std::ofstream(p) << s.text();
    return p;
  }
  // `sailprop [--plugin-dir BAD] run FILE --output OUT`.
  Result run(const fs::path& scenario, bool bad_plugins = true, const sailforce::test::RunOptions& options = {}) {
    std::vector<std::string> args;
    if (bad_plugins) args = {"--plugin-dir", SAILFORCE_BAD_PLUGIN_DIR};
    args.insert(args.end(), {"run", scenario, "--output", out_});
    return run_sailprop(args, options);
  }
  json summary() const { return json::parse(read_file(out_ / "summary.json")); }
  // A failed run: status, partial duration, no temporary files left.
  void expect_failed_summary(const std::string& status) {
    ASSERT_TRUE(fs::exists(out_ / "summary.json"));
    const json j = summary();
    EXPECT_EQ(j.at("status"), status) << j.dump(2);
    EXPECT_LT(j.at("duration_done_days").get<double>(), j.at("duration_requested_days").get<double>());
    EXPECT_TRUE(j.contains("message")) << j.dump(2);
    for (const auto& f : fs::directory_iterator(out_)) EXPECT_NE(f.path().extension(), ".tmp") << f.path();
  }

  fs::path tmp_, out_;
};

// What every run-time plugin fault message must say: plugin, model, epoch, state.
void expect_names_plugin_model_epoch_state(const std::string& msg, const std::string& model) {
  EXPECT_CONTAINS(msg, "model \"" + model + "\"");
  EXPECT_CONTAINS(msg, "plugin test_fault");
  EXPECT_CONTAINS(msg, "epoch 2023-01-15T");  // UTC epoch of the faulty evaluation
  EXPECT_CONTAINS(msg, "s TT from J2000");
  EXPECT_CONTAINS(msg, "r = [");
  EXPECT_CONTAINS(msg, "v = [");
}

TEST_F(SailpropFaults, AccelerationThatThrowsStopsTheRunNamingPluginModelEpochAndState) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.throw_on_eval\"\nafter_calls = 200\n";
  const Result r = run(write(s));
  EXPECT_FALSE(r.signalled()) << r.all();
  EXPECT_EQ(r.exit_code, 3) << r.all();
  EXPECT_CONTAINS(r.out, "faults: model_error");
  expect_failed_summary("model_error");
  const std::string msg = summary().at("message");
  expect_names_plugin_model_epoch_state(msg, "fault.throw_on_eval");
  EXPECT_CONTAINS(msg, "deliberate fault in the acceleration (call 201)");
  // The run went on until the fault (200 good calls = tens of steps), then stopped there.
  EXPECT_GT(summary().at("duration_done_days").get<double>(), 0.0);
  EXPECT_GT(summary().at("steps").get<long long>(), 0);
  EXPECT_CONTAINS(r.out, "plugin test_fault");  // printed too, not only in the file
}

TEST_F(SailpropFaults, NonStdExceptionFromTheAccelerationDoesNotAbort) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.throw_on_eval\"\nexception = \"int\"\nafter_calls = 10\n";
  const Result r = run(write(s));
  EXPECT_FALSE(r.signalled()) << r.all();
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("model_error");
  const std::string msg = summary().at("message");
  expect_names_plugin_model_epoch_state(msg, "fault.throw_on_eval");
  EXPECT_CONTAINS(msg, "unknown exception");
}

TEST_F(SailpropFaults, NaNAccelerationIsCaughtAtTheFirstEvaluation) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.nan\"\n";
  const Result r = run(write(s));
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("model_error");
  const json j = summary();
  const std::string msg = j.at("message");
  expect_names_plugin_model_epoch_state(msg, "fault.nan");
  EXPECT_CONTAINS(msg, "non-finite acceleration [nan, 0, 0] m/s^2");
  EXPECT_CONTAINS(msg, "epoch 2023-01-15T00:00:00.000Z");  // the very first evaluation
  EXPECT_EQ(j.at("duration_done_days").get<double>(), 0.0);
  // The reported final state is the last good one (the initial state), finite.
  EXPECT_NEAR(j.at("final").at("semi_major_axis_km").get<double>(), 7000.0, 1e-6);
}

TEST_F(SailpropFaults, InfAfterSomeCallsStopsMidRunWithTheLastGoodState) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.inf_after\"\nafter_calls = 300\n";
  const Result r = run(write(s));
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("model_error");
  const json j = summary();
  const std::string msg = j.at("message");
  expect_names_plugin_model_epoch_state(msg, "fault.inf_after");
  EXPECT_CONTAINS(msg, "non-finite acceleration [0, 0, inf] m/s^2");
  const double done = j.at("duration_done_days").get<double>();
  EXPECT_GT(done, 0.0);
  EXPECT_NEAR(j.at("final").at("semi_major_axis_km").get<double>(), 7000.0, 1e-3);  // two-body until then
  // The trajectory stops at the fault: fewer rows than the complete 73 (0..72 min).
  std::ifstream csv(out_ / "trajectory.csv");
  int rows = 0;
  for (std::string l; std::getline(csv, l);) ++rows;
  EXPECT_GT(rows, 1);
  EXPECT_LT(rows - 1, 73);
}

TEST_F(SailpropFaults, FaultTriggeredByAltitudeNamesThatState) {
  // Eccentric orbit from apogee: the model faults once the sail is below 1000 km.
  Scenario s;
  s.orbit =
      "[orbit]\nsemi_major_axis_km = 7800.0\neccentricity = 0.06\ninclination_deg = 51.6\nraan_deg = 30.0\n"
      "true_anomaly_deg = 180.0\n";
  s.forces += "\n[[forces]]\nmodel = \"fault.inf_after\"\nbelow_altitude_km = 1000.0\n";
  const Result r = run(write(s));
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("model_error");
  const json j = summary();
  expect_names_plugin_model_epoch_state(j.at("message"), "fault.inf_after");
  // Apogee altitude 1889.9 km, perigee 953.9 km; the fault comes on the way down, near 1000 km.
  const double alt = j.at("final").at("radial_altitude_km").get<double>();
  EXPECT_GT(alt, 1000.0);
  EXPECT_LT(alt, 1200.0);
}

TEST_F(SailpropFaults, FactoryThatThrowsNonStdFailsCleanlyNamingModelPluginAndLine) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.throw_in_factory\"\n";
  const fs::path file = write(s);
  const Result r = run(file);
  EXPECT_FALSE(r.signalled()) << r.all();
  EXPECT_EQ(r.exit_code, 2) << r.all();
  // Line of the second [[forces]] header in the text written above.
  const std::string text = s.text();
  const auto pos = text.find("[[forces]]", text.find("[[forces]]") + 1);
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  EXPECT_CONTAINS(r.err, file.string() + ":" + std::to_string(line) + ": forces[1] (fault.throw_in_factory): ");
  EXPECT_CONTAINS(r.err, "model \"fault.throw_in_factory\" (plugin test_fault, ");
  EXPECT_CONTAINS(r.err, "libsailforce_force_test_fault.so");
  EXPECT_CONTAINS(r.err, "failed to initialise with an unknown (non-std) exception");
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));
}

TEST_F(SailpropFaults, FactoryThatThrowsStdNamesItsMessage) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"test.throwing\"\n";
  const Result r = run(write(s));
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "forces[1] (test.throwing): model \"test.throwing\" (plugin bad_plugin, ");
  EXPECT_CONTAINS(r.err, "failed to initialise: deliberate failure in the factory");
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));
}

TEST_F(SailpropFaults, BadFaultModelKeyIsAConfigErrorOfThePlugin) {
  Scenario s;
  s.forces += "\n[[forces]]\nmodel = \"fault.nan\"\nexception = \"int\"\n";
  const Result r = run(write(s));
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "forces[1] (fault.nan): \"exception\" = \"int\": only used by fault.throw_on_eval");
}

TEST_F(SailpropFaults, FailedRunNeverLeavesAnEarlierSummaryClaimingSuccess) {
  const fs::path good = write(Scenario{}, "good.toml");
  ASSERT_EQ(run(good, false).exit_code, 0);
  ASSERT_EQ(summary().at("status"), "completed");

  // 1. A run-time fault into the same directory: its own summary, not "completed".
  Scenario nan;
  nan.forces += "\n[[forces]]\nmodel = \"fault.nan\"\n";
  EXPECT_EQ(run(write(nan, "nan.toml")).exit_code, 3);
  EXPECT_EQ(summary().at("status"), "model_error");

  // 2. Failures before the run (factory, unknown model, bad key): no summary at all.
  ASSERT_EQ(run(good, false).exit_code, 0);
  Scenario factory;
  factory.forces += "\n[[forces]]\nmodel = \"fault.throw_in_factory\"\n";
  EXPECT_EQ(run(write(factory, "factory.toml")).exit_code, 2);
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));

  ASSERT_EQ(run(good, false).exit_code, 0);
  Scenario typo;
  typo.propagation = "[propagation]\nduration_dayz = 0.05\n";
  EXPECT_EQ(run(write(typo, "typo.toml"), false).exit_code, 2);
  EXPECT_FALSE(fs::exists(out_ / "summary.json"));
}

// ---- numerical ends of a run (gravity only, no bad plugins)

TEST_F(SailpropFaults, ImpactStopsAtTheMinimumAltitude) {
  // From apogee of a = 6500 km, e = 0.0125 (perigee 6418.75 km = 40.6 km altitude) with
  // min_altitude_km = 100: the descent crosses 100 km before perigee.
  Scenario s;
  s.orbit =
      "[orbit]\nsemi_major_axis_km = 6500.0\neccentricity = 0.0125\ninclination_deg = 51.6\nraan_deg = 30.0\n"
      "true_anomaly_deg = 180.0\n";
  s.propagation = "[propagation]\nduration_days = 0.1\nmin_altitude_km = 100.0\n";
  const Result r = run(write(s), false);
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("impact");
  const json j = summary();
  EXPECT_CONTAINS(j.at("message").get<std::string>(), "altitude fell below 100.000000 km");
  EXPECT_NEAR(j.at("final").at("radial_altitude_km").get<double>(), 100.0, 1e-3);  // located event
  EXPECT_GE(j.at("events").get<long long>(), 1);
}

TEST_F(SailpropFaults, StartBelowTheMinimumAltitudeIsAnImmediateImpact) {
  Scenario s;
  s.orbit = "[orbit]\naltitude_km = 300.0\ninclination_deg = 51.6\nraan_deg = 30.0\n";
  s.propagation = "[propagation]\nduration_days = 0.05\nmin_altitude_km = 400.0\n";
  const Result r = run(write(s), false);
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("impact");
  EXPECT_CONTAINS(summary().at("message").get<std::string>(), "initial position is below the minimum altitude");
  EXPECT_EQ(summary().at("duration_done_days").get<double>(), 0.0);
}

TEST_F(SailpropFaults, StepSizeUnderflowIsAStatusForBothIntegrators) {
  // min_step_s = 50 s with tolerances that need ~1-10 s steps in LEO.
  for (const std::string integrator : {"dp54", "rkf78"}) {
    Scenario s;
    s.propagation = "[propagation]\nduration_days = 0.05\nintegrator = \"" + integrator +
                    "\"\nrel_tol = 1e-14\nabs_tol = 1e-12\ninitial_step_s = 100.0\nmin_step_s = 50.0\n";
    const Result r = run(write(s), false);
    EXPECT_EQ(r.exit_code, 3) << integrator << "\n" << r.all();
    expect_failed_summary("step_underflow");
    EXPECT_CONTAINS(summary().at("message").get<std::string>(), "step size fell below 50.000000 s");
  }
}

TEST_F(SailpropFaults, TooManyStepsIsAStatus) {
  Scenario s;
  s.propagation = "[propagation]\nduration_days = 0.05\nmax_steps = 5\n";
  const Result r = run(write(s), false);
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("max_steps");
  EXPECT_CONTAINS(summary().at("message").get<std::string>(), "too many steps (5)");
  EXPECT_EQ(summary().at("steps").get<long long>(), 5);
}

TEST_F(SailpropFaults, SigtermEndsTheRunAsInterruptedWithAFreshSummary) {
  // 1000 days without file output: far longer than the test waits. The log line "... model(s)"
  // comes after the signal handlers are installed; wait for it (bounded), then SIGTERM.
  Scenario s;
  s.propagation = "[propagation]\nduration_days = 1000.0\noutput_step_s = 86400.0\n";
  s.propagation += "\n[output]\ncsv = false\noem = false\n";
  const fs::path file = write(s);
  sailforce::test::RunOptions options;
  options.interrupt =
      sailforce::test::RunOptions::Interrupt{.when_stderr_has = "model(s)", .signal = SIGTERM, .delay_s = 1.0};
  options.timeout_s = 60.0;
  const Result r = run(file, false, options);
  EXPECT_FALSE(r.timed_out) << r.all();
  EXPECT_EQ(r.exit_code, 3) << r.all();
  expect_failed_summary("interrupted");
  EXPECT_EQ(summary().at("message"), "stopped by request");
}

}  // namespace
