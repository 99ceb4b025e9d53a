// `prp.gridded`: the gridded-map planetary radiation pressure (model.md §7), the reference model
// of the accuracy sweep. The sum over the visible cap (cell by cell on the map's grid, or Gauss
// rings in the nadir angle × azimuth cut at the sail plane and the albedo terminator) lives in
// sailforce::earth (gridded_prp.hpp); this file reads the settings, loads the maps once and fills
// the exitance of each evaluation. The PRP is not multiplied by the sail's shadow factor
// (model.md §4.2).
//
// Keys of the [[forces]] table (all optional):
//   olr_map                   file name, resolved through the data directories; OLR map [W/m²]
//                             used directly as exitance. Default the shipped CERES map
//                             "maps/ceres_syn1deg_ed4a_olr_monthly_1deg.sfmap.gz".
//   albedo_map                same for the albedo-coefficient map [1], which multiplies
//                             E_sun max(0, cos ζ). Default
//                             "maps/ceres_syn1deg_ed4a_albedo_monthly_1deg.sfmap.gz".
//   quadrature                "rings" (default: n_beta × n_psi Gauss rings; up to 9e-3 per
//                             evaluation on the 1° maps at 16 × 32) | "cells" (on the map's own
//                             grid, cell by cell: 2.8e-6 per evaluation at worst, ≈ 11× the
//                             cost of 16 × 32 rings; docs/model.md §7).
//   map_spatial_interpolation "bilinear" (default) | "cell" (each map cell a uniform emitter, a
//                             different Earth) | "nearest" (the same Earth as "cell").
//   map_time_interpolation    "linear" (default, between mid-month instants) | "nearest" month
//                             (same key and choices as the spherical models' map-zonal flux).
//   n_beta                    "rings" only: integer in [1, 2000], Gauss nodes across the cap
//                             (placed through the sail's nadir angle), default 16.
//   n_psi                     "rings" only: integer in [3, 8000], azimuth nodes per ring, default 32.
//   albedo                    bool, reflected short-wave part on/off, default true.
//   infrared                  bool, emitted long-wave part on/off, default true.
//   scale_sun_distance        bool, E_sun = S_sun (1 AU/d)² instead of S_sun = 1367 W/m² (the
//                             paper's constant, as the spherical models), default false.
// Sail optics and a_c are the host's typed spacecraft's (ctx.craft), as for every radiation model.
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/plugin.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace {
using namespace sailforce;

struct Settings {
  radiation::OpticalSail sail;
  double a_c_mps2 = 0.0;
  earth::SpatialInterpolation space = earth::SpatialInterpolation::kBilinear;
  earth::TimeInterpolation time = earth::TimeInterpolation::kLinear;
  earth::GriddedResolution resolution{16, 32};
  earth::GriddedScheme scheme = earth::GriddedScheme::kRings;
  bool albedo = true, infrared = true, scale_sun_distance = false;
};

Settings parse(const ConfigView& cfg, const PluginContext& ctx) {
  cfg.allow_only({"model", "olr_map", "albedo_map", "map_spatial_interpolation", "map_time_interpolation", "quadrature",
                  "n_beta", "n_psi", "albedo", "infrared", "scale_sun_distance"});
  Settings s;
  s.sail = ctx.craft.optics;
  s.a_c_mps2 = radiation::characteristic_acceleration_mps2(ctx.craft, ctx.spacecraft);
  // "cell" and "nearest" are one Earth (the value of the cell containing the point).
  s.space = cfg.choice("map_spatial_interpolation",
                       {{"bilinear", earth::SpatialInterpolation::kBilinear},
                        {"cell", earth::SpatialInterpolation::kNearest},
                        {"nearest", earth::SpatialInterpolation::kNearest}},
                       earth::SpatialInterpolation::kBilinear);
  s.scheme =
      cfg.choice("quadrature", {{"rings", earth::GriddedScheme::kRings}, {"cells", earth::GriddedScheme::kCells}},
                 earth::GriddedScheme::kRings);
  s.time = cfg.choice("map_time_interpolation",
                      {{"linear", earth::TimeInterpolation::kLinear}, {"nearest", earth::TimeInterpolation::kNearest}},
                      earth::TimeInterpolation::kLinear);
  const long long n_beta = cfg.integer_or("n_beta", s.resolution.n_beta);
  cfg.require(n_beta >= 1 && n_beta <= earth::kMaxBetaNodes, "n_beta",
              "must be in [1, " + std::to_string(earth::kMaxBetaNodes) + "]");
  const long long n_psi = cfg.integer_or("n_psi", s.resolution.n_psi);
  cfg.require(n_psi >= 3 && n_psi <= earth::kMaxPsiNodes, "n_psi",
              "must be in [3, " + std::to_string(earth::kMaxPsiNodes) + "]");
  s.resolution = {static_cast<int>(n_beta), static_cast<int>(n_psi)};
  s.albedo = cfg.boolean_or("albedo", true);
  s.infrared = cfg.boolean_or("infrared", true);
  s.scale_sun_distance = cfg.boolean_or("scale_sun_distance", false);
  return s;
}

// Loads and checks one map; every failure names the key (and, through the loader, the file).
std::unique_ptr<const earth::PairedMonthMap> load_map(const ConfigView& cfg, const PluginContext& ctx, const char* key,
                                                      const char* fallback, earth::MapQuantity quantity,
                                                      earth::SpatialInterpolation space, bool cell_weights) {
  const std::string file = cfg.text_or(key, fallback);
  const auto path = ctx.resolve_data(file, cfg, key);
  try {
    const earth::EarthMap map = earth::EarthMap::load(path.string());
    if (map.quantity() != quantity)
      throw std::runtime_error(path.string() + ": holds \"" + map.header().quantity + "\", expected \"" +
                               (quantity == earth::MapQuantity::kAlbedo ? "albedo" : "olr") + "\"");
    return std::make_unique<const earth::PairedMonthMap>(map, space, cell_weights);
  } catch (const std::exception& e) {
    cfg.fail(key, e.what());
  }
}

class PrpGridded final : public ForceModel {
 public:
  PrpGridded(const ConfigView& cfg, const PluginContext& ctx)
      : s_(parse(cfg, ctx)), response_(radiation::sail_response(s_.sail)), quadrature_(s_.resolution, s_.scheme) {
    const bool cells = s_.scheme == earth::GriddedScheme::kCells;
    if (s_.infrared)
      olr_ =
          load_map(cfg, ctx, "olr_map", earth::kShippedOlrMap, earth::MapQuantity::kOutgoingLongwave, s_.space, cells);
    if (s_.albedo)
      albedo_ =
          load_map(cfg, ctx, "albedo_map", earth::kShippedAlbedoMap, earth::MapQuantity::kAlbedo, s_.space, cells);
    // The rings read both maps in one pass when they share a grid (the shipped maps do) on CPUs
    // where that is faster.
    if (!cells && olr_ && albedo_ && earth::InterleavedMonthMaps::faster_here() &&
        earth::InterleavedMonthMaps::compatible(*olr_, *albedo_))
      interleaved_ = std::make_unique<const earth::InterleavedMonthMaps>(*olr_, *albedo_);
    if (ctx.logger)
      ctx.logger->debug("prp.gridded: optics {}, quadrature {}, n_beta {}, n_psi {}, albedo {}, infrared {}",
                        s_.sail.preset, s_.scheme == earth::GriddedScheme::kCells ? "cells" : "rings",
                        s_.resolution.n_beta, s_.resolution.n_psi, s_.albedo, s_.infrared);
  }

  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    return evaluate(ctx).acceleration_mps2;
  }

  // The maps are Earth-fixed (the whole rotation), lit by the Sun, seen by the attitude.
  EvalNeeds needs() const override { return EvalNeeds::kSailNormal | EvalNeeds::kSun | EvalNeeds::kEarthRotation; }

  void diagnostics(const EvalContext& ctx, DiagnosticSink& out) const override {
    const earth::GriddedPrp p = evaluate(ctx);
    const Eigen::Vector3d n = ctx.n_hat_gcrf();
    const Eigen::Vector3d a_normal = p.acceleration_mps2.dot(n) * n;
    const Eigen::Vector3d a_transversal = p.acceleration_mps2 - a_normal;
    const double h2 = p.h_ratio * p.h_ratio;
    out.scalar("shadow_factor", ctx.shadow_factor);  // reported, not applied (model.md §4.2)
    out.scalar("elements", p.elements);
    out.text("quadrature", s_.scheme == earth::GriddedScheme::kCells ? "cells" : "rings");
    out.scalar("n_beta", s_.resolution.n_beta);
    out.scalar("n_psi", s_.resolution.n_psi);
    out.scalar("pca_rad", std::atan2(p.sin_pca, p.cos_pca));
    out.scalar("view_angle_rad", std::asin(p.h_ratio));
    out.text("in_side", p.front_in ? "front" : "back");
    out.scalar("solar_flux_wpm2", solar_flux_wpm2(ctx));
    out.scalar("irradiance_albedo_wpm2", p.irradiance_albedo_wpm2);
    out.scalar("irradiance_infrared_wpm2", p.irradiance_infrared_wpm2);
    // Irradiance / H²: the uniform exitance with the same nadir irradiance, comparable to S of
    // the spherical models (flux_*_wpm2 there).
    out.scalar("flux_albedo_wpm2", p.irradiance_albedo_wpm2 / h2);
    out.scalar("flux_infrared_wpm2", p.irradiance_infrared_wpm2 / h2);
    out.scalar("flux_total_wpm2", (p.irradiance_albedo_wpm2 + p.irradiance_infrared_wpm2) / h2);
    out.vector("a_normal_gcrf_mps2", a_normal);
    out.vector("a_transversal_gcrf_mps2", a_transversal);
    out.scalar("a_normal_mps2", a_normal.norm());
    out.scalar("a_transversal_mps2", a_transversal.norm());
  }

 private:
  double solar_flux_wpm2(const EvalContext& ctx) const {
    if (!s_.scale_sun_distance) return kSolarFlux1Au_wpm2;
    const double q = kAstronomicalUnit_m / ctx.r_sun_gcrf_m.norm();
    return kSolarFlux1Au_wpm2 * q * q;
  }

  earth::GriddedPrp evaluate(const EvalContext& ctx) const {
    earth::GriddedExitance ex;
    // One month blend per evaluation, shared by every element.
    const double f = earth::fractional_month_from_utc_seconds(ctx.t_utc_s);
    if (olr_) {
      ex.olr = olr_.get();
      ex.olr_blend = earth::month_blend(f, olr_->nmonths(), s_.time);
    }
    if (albedo_) {
      ex.albedo = albedo_.get();
      ex.albedo_blend = earth::month_blend(f, albedo_->nmonths(), s_.time);
      ex.solar_flux_wpm2 = solar_flux_wpm2(ctx);
      ex.sun_hat_gcrf = ctx.r_sun_gcrf_m.normalized();
    }
    ex.interleaved = interleaved_.get();
    ex.rot_itrf_from_gcrf = ctx.rot_itrf_from_gcrf;
    return earth::gridded_prp(ctx.r_gcrf_m, ctx.n_hat_gcrf(), response_, s_.a_c_mps2, ex, quadrature_);
  }

  const Settings s_;
  const radiation::SailResponse response_;
  const earth::GriddedQuadrature quadrature_;
  std::unique_ptr<const earth::PairedMonthMap> olr_, albedo_;
  std::unique_ptr<const earth::InterleavedMonthMaps> interleaved_;
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("prp_gridded", "1.0.0", sailforce::model_entry<PrpGridded>("prp.gridded"))
