// The `drag` force model as a plugin: flat-plate drag in a co-rotating Harris–Priester,
// exponential or constant atmosphere. The math is in drag.hpp and atmosphere.hpp.
#include <sailforce/plugin.hpp>

#include "drag.hpp"

namespace {

const char* atmosphere_name(sailforce::drag::Atmosphere a) {
  switch (a) {
    case sailforce::drag::Atmosphere::kHarrisPriester:
      return "harris-priester";
    case sailforce::drag::Atmosphere::kExponential:
      return "exponential";
    case sailforce::drag::Atmosphere::kConstant:
      return "constant";
  }
  return "?";
}

class Drag final : public sailforce::ForceModel {
 public:
  Drag(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
      : s_(sailforce::drag::parse_drag_settings(cfg, ctx)) {
    if (ctx.logger)
      ctx.logger->debug("drag: {} atmosphere, C_D = {}, A = {} m^2, m = {} kg, {}", atmosphere_name(s_.atmosphere),
                        s_.drag_coefficient, s_.area_m2, s_.mass_kg,
                        s_.rotating_atmosphere ? "co-rotating" : "non-rotating");
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override {
    return sailforce::drag::evaluate_drag(s_, ctx).acceleration_mps2;
  }
  // The projected area reads the sail normal, the Harris–Priester bulge the Sun, and the height
  // above the ellipsoid the Earth-fixed position (the co-rotation itself is about GCRF z).
  sailforce::EvalNeeds needs() const override {
    return sailforce::EvalNeeds::kSailNormal | sailforce::EvalNeeds::kSun | sailforce::EvalNeeds::kEarthRotation;
  }
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override {
    const sailforce::drag::DragState d = sailforce::drag::evaluate_drag(s_, ctx);
    out.text("atmosphere", atmosphere_name(s_.atmosphere));
    out.scalar("geodetic_altitude_km", d.altitude_km);
    out.scalar("density_kg_m3", d.density_kg_m3);
    out.scalar("v_rel_mps", d.v_rel_mps.norm());
    out.vector("v_rel_gcrf_mps", d.v_rel_mps);
    out.scalar("projected_area_m2", d.projected_area_m2);
    out.scalar("drag_coefficient", s_.drag_coefficient);
    if (s_.atmosphere == sailforce::drag::Atmosphere::kHarrisPriester)
      out.scalar("bulge_factor",
                 sailforce::drag::harris_priester_bulge_factor(ctx.r_gcrf_m, ctx.r_sun_gcrf_m, s_.hp_exponent));
    out.vector("a_drag_gcrf_mps2", d.acceleration_mps2);
  }

 private:
  const sailforce::drag::DragSettings s_;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("drag", "1.0.0", sailforce::model_entry<Drag>("drag"))
