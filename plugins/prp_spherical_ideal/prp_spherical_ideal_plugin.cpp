// `prp.spherical.ideal`: the ideal-sail spherical PRP (model.md §5, the paper's Ref. [1]):
// a = (4/3) S/(cσ) [G_FNS,in − G_FNS,out] n̂_out. Its own short code path; a test holds it equal
// to prp.spherical.optical with the `ideal` optics preset. The sail is ideal by definition, so
// [spacecraft] optics are read (for validation) but not used.
#include "prp_spherical_settings.hpp"

#include <sailforce/plugin.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

namespace {
using namespace sailforce;

class PrpSphericalIdeal final : public ForceModel {
 public:
  PrpSphericalIdeal(const ConfigView& cfg, const PluginContext& ctx)
      : s_(prp_spherical::parse_spherical_prp_settings(cfg, ctx)) {}
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    const double flux = prp_spherical::flux_at(s_.flux, ctx).total_wpm2();
    return radiation::ideal_spherical_prp_mps2(ctx.r_gcrf_m, ctx.n_hat_gcrf(), flux, s_.a_c_mps2);
  }
  // The flux reads the Sun (albedo) and the spin axis (latitudes of the Knocke and zonal
  // models); the cap geometry reads the attitude.
  EvalNeeds needs() const override { return EvalNeeds::kSailNormal | EvalNeeds::kSun | EvalNeeds::kEarthPole; }
  void diagnostics(const EvalContext& ctx, DiagnosticSink& out) const override {
    const earth::FluxSplit f = prp_spherical::flux_at(s_.flux, ctx);
    const Eigen::Vector3d r_hat = ctx.r_gcrf_m.normalized();
    const double h = kEarthRadius_m / ctx.r_gcrf_m.norm();
    const double c = std::min(1.0, std::abs(ctx.n_hat_gcrf().dot(r_hat)));
    const radiation::ViewFactors g = radiation::view_factors(h, c);
    out.scalar("shadow_factor", ctx.shadow_factor);
    out.scalar("pca_rad", std::acos(c));
    out.scalar("view_angle_rad", std::asin(h));
    out.scalar("g_fns_in", g.g_fns_in);
    out.scalar("g_fns_out", g.g_fns_out);
    prp_spherical::report_flux(s_.flux, f, out);
    const Eigen::Vector3d a = acceleration_gcrf_mps2(ctx);
    out.scalar("a_normal_mps2", a.norm());  // the ideal sail has no transversal part
    out.scalar("a_transversal_mps2", 0.0);
  }

 private:
  const prp_spherical::SphericalPrpSettings s_;
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("prp_spherical_ideal", "1.0.0", sailforce::model_entry<PrpSphericalIdeal>("prp.spherical.ideal"))
