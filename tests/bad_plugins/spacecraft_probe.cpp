// A well-behaved model written as a third party would write it (it links the plugin API only):
// test.spacecraft_probe reports, as diagnostics, the typed spacecraft the host handed it
// (PluginContext::craft) and a [spacecraft] key of its own, `probe_gain` (dimensionless,
// default 1), read from the table as written (PluginContext::spacecraft). Its acceleration is
// zero. tests/host/test_typed_spacecraft.cpp composes it through the host.
#include <sailforce/plugin.hpp>

namespace {
using namespace sailforce;

class SpacecraftProbe final : public ForceModel {
 public:
  SpacecraftProbe(const ConfigView& cfg, const PluginContext& ctx) : craft_(ctx.craft) {
    cfg.allow_only({"model"});
    gain_ = ctx.spacecraft.number_or("probe_gain", 1.0);
    ctx.spacecraft.require(gain_ > 0.0, "probe_gain", "must be > 0");
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext&) const override { return Eigen::Vector3d::Zero(); }
  EvalNeeds needs() const override { return EvalNeeds::kNone; }
  void diagnostics(const EvalContext&, DiagnosticSink& out) const override {
    // -1 marks a value the scenario did not give (the host leaves the optional empty).
    out.scalar("mass_kg", craft_.mass_kg.value_or(-1.0));
    out.scalar("sail_area_m2", craft_.sail_area_m2.value_or(-1.0));
    out.scalar("a_c_mps2", craft_.characteristic_acceleration_mps2.value_or(-1.0));
    out.scalar("front_reflectivity", craft_.optics.front.reflectivity);
    out.scalar("back_emissivity", craft_.optics.back.emissivity);
    out.text("optics_preset", craft_.optics.preset);
    out.scalar("probe_gain", gain_);
  }

 private:
  Spacecraft craft_;  // a copy: the context is valid during construction only
  double gain_ = 1.0;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("test_spacecraft_probe", "0.0.1",
                       sailforce::model_entry<SpacecraftProbe>("test.spacecraft_probe"))
