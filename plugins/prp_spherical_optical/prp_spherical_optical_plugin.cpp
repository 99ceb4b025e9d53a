// `prp.spherical.optical`: paper Eq. 18 — the analytical planetary radiation pressure on a
// two-sided optical sail from a uniformly radiating spherical Earth cap (model.md §4). The math
// (view factors, in/out mapping, guards) lives in sailforce::radiation; the flux S in
// sailforce::earth. The PRP is not multiplied by the sail's shadow factor (model.md §4.2).
#include "prp_spherical_settings.hpp"

#include <sailforce/plugin.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

namespace {
using namespace sailforce;

class PrpSphericalOptical final : public ForceModel {
 public:
  PrpSphericalOptical(const ConfigView& cfg, const PluginContext& ctx)
      : s_(prp_spherical::parse_spherical_prp_settings(cfg, ctx)), response_(radiation::sail_response(s_.sail)) {
    if (ctx.logger)
      ctx.logger->debug("prp.spherical.optical: optics {}, flux {}", s_.sail.preset,
                        earth::flux_model_kind_name(s_.flux.kind));
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    const double flux = prp_spherical::flux_at(s_.flux, ctx).total_wpm2();
    return radiation::spherical_prp_mps2(ctx.r_gcrf_m, ctx.n_hat_gcrf(), response_, flux, s_.a_c_mps2);
  }
  // The flux reads the Sun (albedo) and the spin axis (latitudes of the Knocke and zonal
  // models); the cap geometry reads the sail normal (not the rest of the body frame).
  EvalNeeds needs() const override { return EvalNeeds::kSailNormal | EvalNeeds::kSun | EvalNeeds::kEarthPole; }
  void diagnostics(const EvalContext& ctx, DiagnosticSink& out) const override {
    const earth::FluxSplit f = prp_spherical::flux_at(s_.flux, ctx);
    const radiation::SphericalPrp p =
        radiation::spherical_prp(ctx.r_gcrf_m, ctx.n_hat_gcrf(), response_, f.total_wpm2(), s_.a_c_mps2);
    out.scalar("shadow_factor", ctx.shadow_factor);  // reported, not applied (model.md §4.2)
    out.scalar("pca_rad", p.pca_rad());
    out.scalar("view_angle_rad", p.view_angle_rad());
    out.scalar("g_fns_in", p.factors.g_fns_in);
    out.scalar("g_fns_out", p.factors.g_fns_out);
    out.scalar("g_fnd_in", p.factors.g_fnd_in);
    out.scalar("g_fnd_out", p.factors.g_fnd_out);
    out.scalar("g_ft_in", p.factors.g_ft_in);
    out.scalar("g_ft_out", p.factors.g_ft_out);
    out.text("in_side", p.front_in ? "front" : "back");
    prp_spherical::report_flux(s_.flux, f, out);
    out.vector("a_normal_gcrf_mps2", p.normal_mps2);
    out.vector("a_emission_gcrf_mps2", p.emission_mps2);
    out.vector("a_transversal_gcrf_mps2", p.transversal_mps2);
    out.scalar("a_normal_mps2", (p.normal_mps2 + p.emission_mps2).norm());
    out.scalar("a_transversal_mps2", p.transversal_mps2.norm());
  }

 private:
  const prp_spherical::SphericalPrpSettings s_;
  const radiation::SailResponse response_;
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("prp_spherical_optical", "1.0.0",
                       sailforce::model_entry<PrpSphericalOptical>("prp.spherical.optical"))
