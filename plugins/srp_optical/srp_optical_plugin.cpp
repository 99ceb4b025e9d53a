// The `srp.optical` force model as a plugin.
#include "srp_optical.hpp"

#include <sailforce/plugin.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <cmath>

namespace {
using namespace sailforce;

class SrpOptical final : public ForceModel {
 public:
  SrpOptical(const ConfigView& cfg, const PluginContext& ctx)
      : s_(srp_optical::parse_srp_settings(cfg, ctx)), response_(radiation::sail_response(s_.sail)) {
    if (ctx.logger)
      ctx.logger->debug("srp.optical: optics {}, a_c = {} m/s^2, kappa = {}", s_.sail.preset, s_.a_c_mps2,
                        radiation::kappa(s_.sail));
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    return srp_optical::srp_acceleration_gcrf_mps2(s_, response_, ctx);
  }
  // ν (whichever shadow the scenario chose) and the sunlight direction, at the sail's normal.
  EvalNeeds needs() const override { return EvalNeeds::kSailNormal | EvalNeeds::kSun | EvalNeeds::kShadowFactor; }
  void diagnostics(const EvalContext& ctx, DiagnosticSink& out) const override {
    const Eigen::Vector3d& s_hat = ctx.s_hat_gcrf;
    const Eigen::Vector3d n_hat = ctx.n_hat_gcrf();
    const Eigen::Vector3d a = acceleration_gcrf_mps2(ctx);
    const double cos_pitch = std::clamp(n_hat.dot(s_hat), -1.0, 1.0);
    out.scalar("shadow_factor", ctx.shadow_factor);
    // The conical geometry itself, whatever the scenario's shadow setting applies.
    out.scalar("sun_fraction_geometric", radiation::fractional_shadow_factor(ctx.r_gcrf_m, ctx.r_sun_gcrf_m));
    out.scalar("pitch_rad", std::acos(cos_pitch));
    out.scalar("sun_distance_scale", srp_optical::sun_distance_scale(s_, ctx));
    out.scalar("kappa", radiation::kappa(s_.sail));
    out.text("optics_preset", s_.sail.preset);
    // Split along n̂ and the in-plane transversal direction t̂ (Eq. 3).
    const double an = a.dot(n_hat);
    out.scalar("a_normal_mps2", an);
    out.scalar("a_transversal_mps2", (a - an * n_hat).norm());
    out.vector("a_srp_gcrf_mps2", a);
  }

 private:
  const srp_optical::SrpSettings s_;
  const radiation::SailResponse response_;
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("srp_optical", "1.0.0", sailforce::model_entry<SrpOptical>("srp.optical"))
