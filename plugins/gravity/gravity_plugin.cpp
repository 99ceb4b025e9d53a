// The `gravity` force model as a plugin: point mass plus optional zonal terms or a field.
#include <sailforce/plugin.hpp>

#include "gravity.hpp"

namespace {

class Gravity final : public sailforce::ForceModel {
 public:
  Gravity(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
      : s_(sailforce::gravity::parse_gravity_settings(cfg)),
        field_(s_.field.empty() ? nullptr : sailforce::gravity::load_gravity_field(cfg, ctx, s_)) {
    if (ctx.logger)
      ctx.logger->debug("gravity: mu = {} m^3/s^2, zonal degree {}, field '{}' {}x{}", s_.mu_m3ps2, s_.max_degree,
                        s_.field, s_.field_degree, s_.field_order);
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override {
    Eigen::Vector3d a = sailforce::gravity::point_mass_acceleration_mps2(ctx.r_gcrf_m, s_.mu_m3ps2);
    // Without zonal terms, no call that adds a zero vector (the default job's point mass).
    if (s_.max_degree >= 2) a += sailforce::gravity::zonal_acceleration_mps2(ctx.r_gcrf_m, s_);
    if (field_) a += sailforce::gravity::field_acceleration_gcrf_mps2(*field_, ctx.r_gcrf_m, ctx.rot_itrf_from_gcrf);
    return a;
  }
  // Point mass and zonal terms about the GCRF z axis read the position only; a field is evaluated
  // in Earth-fixed coordinates and needs the whole Earth rotation.
  sailforce::EvalNeeds needs() const override {
    return field_ ? sailforce::EvalNeeds::kEarthRotation : sailforce::EvalNeeds::kNone;
  }
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override {
    out.vector("a_point_mass_gcrf_mps2", sailforce::gravity::point_mass_acceleration_mps2(ctx.r_gcrf_m, s_.mu_m3ps2));
    out.vector("a_zonal_gcrf_mps2", sailforce::gravity::zonal_acceleration_mps2(ctx.r_gcrf_m, s_));
    out.scalar("zonal_degree", s_.max_degree);
    if (field_) {
      out.vector("a_field_gcrf_mps2",
                 sailforce::gravity::field_acceleration_gcrf_mps2(*field_, ctx.r_gcrf_m, ctx.rot_itrf_from_gcrf));
      out.scalar("field_degree", field_->degree());
      out.scalar("field_order", field_->order());
    }
  }

 private:
  const sailforce::gravity::GravitySettings s_;
  // Shared, immutable after construction: evaluation only reads it (thread-safe).
  const std::shared_ptr<const sailforce::geopotential::SphericalHarmonicField> field_;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("gravity", "1.0.0", sailforce::model_entry<Gravity>("gravity"))
