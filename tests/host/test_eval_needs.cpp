// The evaluation context filled from the models' declared needs (ForceModel::needs()): for the
// shipped scenarios composed through the registry like sailprop, every model's acceleration at
// the reduced context equals, bit for bit, its acceleration at the full context, along the
// integrator's own trajectory (lit, penumbra and umbra arcs); a model that declares nothing gets
// everything.
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif

namespace {
namespace fs = std::filesystem;
using namespace sailforce;
using host::State;

class EvalNeedsScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EvalNeedsScenario, ReducedContextGivesTheSameAccelerations) {
  const host::Scenario sc = host::load_scenario(fs::path(SAILFORCE_SOURCE_DIR) / "share/scenarios" / GetParam());
  host::PluginRegistry reg;
  reg.load(host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  host::ComposedModels models = host::compose(sc, reg, nullptr, {fs::path(SAILFORCE_SOURCE_DIR) / "share"});
  host::Dynamics dyn(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s, 3 * 5900.0);
  EXPECT_NE(dyn.needs(), EvalNeeds::kAll) << "the shipped models declare their needs";
  host::PropagationSettings ps = sc.propagation;
  ps.duration_s = 3 * 5900.0;  // three orbits
  ps.output_step_s = 13.0;
  int checked = 0;
  host::propagate(dyn, sc.orbit.state, ps, [&](double t, const State& x) {
    const EvalContext full = dyn.context(t, x);
    // The normal alone (AttitudeLaw::normal_gcrf()) is the full frame's column 2.
    ASSERT_EQ(dyn.context(t, x, EvalNeeds::kSailNormal).n_hat_gcrf(), full.n_hat_gcrf()) << "t = " << t;
    for (const auto& f : models.forces) {
      // Each model with only what it declares: another model's needs must not mask a missing one.
      const EvalContext reduced = dyn.context(t, x, f.instance->needs());
      const Eigen::Vector3d a_full = f.instance->acceleration_gcrf_mps2(full);
      const Eigen::Vector3d a_reduced = f.instance->acceleration_gcrf_mps2(reduced);
      ASSERT_EQ(a_full, a_reduced) << f.model << " at t = " << t;
    }
    ++checked;
  });
  EXPECT_GT(checked, 1000);
}

INSTANTIATE_TEST_SUITE_P(Shipped, EvalNeedsScenario,
                         ::testing::Values("acs3-orbit-raising.toml", "acs3-j2.toml", "acs3-paper-base.toml",
                                           "acs3-orbit-raising-gridded.toml", "two-body-leo.toml",
                                           "acs3-with-drag.toml", "acs3-full-forces.toml"));

// A model that does not override needs() keeps getting every member.
class Silent final : public ForceModel {
 public:
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext&) const override { return Eigen::Vector3d::Zero(); }
};

class NoAttitude final : public host::AttitudeLaw {
 public:
  Eigen::Matrix3d rot_gcrf_from_body(const host::AttitudeInput&) const override { return Eigen::Matrix3d::Identity(); }
  std::string name() const override { return "none"; }
};

TEST(EvalNeeds, DefaultIsEverything) {
  std::vector<host::ForceTerm> forces(1);
  forces[0].instance = host::ModelPtr(new Silent, host::LibraryHoldingDeleter{});
  NoAttitude law;
  host::Dynamics dyn(forces, law, host::EnvironmentSettings{}, 727012869.184, 69.184, 86400.0);
  EXPECT_EQ(dyn.needs(), EvalNeeds::kAll);
  const State x{7.0e6, 0, 0, 0, 7.5e3, 0};
  const EvalContext a = dyn.context(100.0, x), b = dyn.context(100.0, x, dyn.needs());
  EXPECT_EQ(a.r_sun_gcrf_m, b.r_sun_gcrf_m);
  EXPECT_EQ(a.rot_itrf_from_gcrf, b.rot_itrf_from_gcrf);
  EXPECT_NE(b.rot_itrf_from_gcrf, Eigen::Matrix3d::Identity());
  EXPECT_EQ(a.sun_fraction, b.sun_fraction);
}

}  // namespace
