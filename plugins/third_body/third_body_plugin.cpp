// The `third-body` force model as a plugin: point-mass Sun and Moon relative to the Earth
// (astro/third_body.hpp: Battin's cancellation-free form; DE440 GM values).
#include <sailforce/astro/moon.hpp>
#include <sailforce/astro/third_body.hpp>
#include <sailforce/plugin.hpp>

#include "third_body.hpp"

namespace {

using sailforce::astro::kMoonMuDe440_m3ps2;
using sailforce::astro::kSunMuDe440_m3ps2;
using sailforce::astro::third_body_acceleration_mps2;

class ThirdBody final : public sailforce::ForceModel {
 public:
  ThirdBody(const sailforce::ConfigView& cfg, const sailforce::PluginContext& ctx)
      : s_(sailforce::third_body::parse_third_body_settings(cfg)) {
    if (ctx.logger) ctx.logger->debug("third-body: sun {}, moon {}", s_.sun, s_.moon);
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    if (s_.sun) a += third_body_acceleration_mps2(ctx.r_gcrf_m, ctx.r_sun_gcrf_m, kSunMuDe440_m3ps2);
    if (s_.moon)
      a += third_body_acceleration_mps2(ctx.r_gcrf_m, sailforce::astro::moon_position_gcrf_m(ctx.t_tt_s),
                                        kMoonMuDe440_m3ps2);
    return a;
  }
  // The Sun from the host's ephemeris; the Moon computed here from the epoch.
  sailforce::EvalNeeds needs() const override {
    return s_.sun ? sailforce::EvalNeeds::kSun : sailforce::EvalNeeds::kNone;
  }
  void diagnostics(const sailforce::EvalContext& ctx, sailforce::DiagnosticSink& out) const override {
    if (s_.sun) {
      out.vector("a_sun_gcrf_mps2", third_body_acceleration_mps2(ctx.r_gcrf_m, ctx.r_sun_gcrf_m, kSunMuDe440_m3ps2));
      out.scalar("sun_distance_m", ctx.r_sun_gcrf_m.norm());
    }
    if (s_.moon) {
      const Eigen::Vector3d r_moon = sailforce::astro::moon_position_gcrf_m(ctx.t_tt_s);
      out.vector("a_moon_gcrf_mps2", third_body_acceleration_mps2(ctx.r_gcrf_m, r_moon, kMoonMuDe440_m3ps2));
      out.scalar("moon_distance_m", r_moon.norm());
    }
  }

 private:
  const sailforce::third_body::ThirdBodySettings s_;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("third-body", "1.0.0", sailforce::model_entry<ThirdBody>("third-body"))
