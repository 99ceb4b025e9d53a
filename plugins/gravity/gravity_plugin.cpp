// The `gravity` force model as a plugin: point mass plus optional zonal terms.
#include "gravity.hpp"

#include <sailforce/plugin.hpp>

namespace {

class Gravity final : public sailforce::ForceModel {
 public:
  Gravity(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
      : s_(sailforce::gravity::parse_gravity_settings(cfg)) {
    if (ctx.logger)
      ctx.logger->debug("gravity: mu = {} m^3/s^2, zonal degree {}", s_.mu_m3ps2, s_.max_degree);
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override {
    return sailforce::gravity::point_mass_acceleration_mps2(ctx.r_gcrf_m, s_.mu_m3ps2) +
           sailforce::gravity::zonal_acceleration_mps2(ctx.r_gcrf_m, s_);
  }
  // Point mass and zonal terms about the GCRF z axis read the position only. (A field model in
  // Earth-fixed coordinates would add EvalNeeds::kEarthRotation.)
  sailforce::EvalNeeds needs() const override { return sailforce::EvalNeeds::kNone; }
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override {
    out.vector("a_point_mass_gcrf_mps2", sailforce::gravity::point_mass_acceleration_mps2(ctx.r_gcrf_m, s_.mu_m3ps2));
    out.vector("a_zonal_gcrf_mps2", sailforce::gravity::zonal_acceleration_mps2(ctx.r_gcrf_m, s_));
    out.scalar("zonal_degree", s_.max_degree);
  }

 private:
  const sailforce::gravity::GravitySettings s_;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("gravity", "1.0.0", sailforce::model_entry<Gravity>("gravity"))
