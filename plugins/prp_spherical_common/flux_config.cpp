#include "flux_config.hpp"

#include <sailforce/earth/maps.hpp>
#include <sailforce/earth/zonal_fit.hpp>

#include <memory>

namespace sailforce::prp_spherical {

using namespace earth;

const std::vector<std::string>& flux_config_keys() {
  static const std::vector<std::string> keys = {"flux",
                                                "albedo_W_m2",
                                                "infrared_W_m2",
                                                "averaging",
                                                "albedo",
                                                "infrared",
                                                "albedo_integration",
                                                "seasonal",
                                                "scale_sun_distance",
                                                "olr_map",
                                                "albedo_map",
                                                "zonal_degree",
                                                "map_time_interpolation"};
  return keys;
}

FluxModel parse_flux_model(const ConfigView& cfg, const PluginContext& ctx) {
  FluxModel m;
  m.kind = cfg.choice("flux",
                      {{"knocke", FluxModelKind::kKnocke},
                       {"constant", FluxModelKind::kConstant},
                       {"map-zonal", FluxModelKind::kMapZonal}},
                      FluxModelKind::kKnocke);
  m.albedo_enabled = cfg.boolean_or("albedo", true);
  m.infrared_enabled = cfg.boolean_or("infrared", true);
  m.weighting = cfg.choice("averaging", {{"area", CapWeighting::kArea}, {"solid-angle", CapWeighting::kSolidAngle}},
                           CapWeighting::kArea);
  m.albedo_integration = cfg.choice(
      "albedo_integration",
      {{"product", AlbedoCapIntegration::kProductOfAverages}, {"exact", AlbedoCapIntegration::kExactQuadrature}},
      AlbedoCapIntegration::kProductOfAverages);
  m.scale_sun_distance = cfg.boolean_or("scale_sun_distance", false);
  m.knocke_seasonal = cfg.boolean_or("seasonal", true);
  const bool constant = m.kind == FluxModelKind::kConstant;
  for (const char* key : {"albedo_W_m2", "infrared_W_m2"})
    if (cfg.has(key) && !constant) cfg.fail(key, "only used with flux = \"constant\"");
  if (constant) {
    m.constant_albedo_wpm2 = cfg.number("albedo_W_m2");
    m.constant_infrared_wpm2 = cfg.number("infrared_W_m2");
    cfg.require(m.constant_albedo_wpm2 >= 0.0 && m.constant_albedo_wpm2 < 2000.0, "albedo_W_m2",
                "must be in [0, 2000)");
    cfg.require(m.constant_infrared_wpm2 >= 0.0 && m.constant_infrared_wpm2 < 2000.0, "infrared_W_m2",
                "must be in [0, 2000)");
  }
  const bool zonal = m.kind == FluxModelKind::kMapZonal;
  for (const char* key : {"olr_map", "albedo_map", "zonal_degree", "map_time_interpolation"})
    if (cfg.has(key) && !zonal) cfg.fail(key, "only used with flux = \"map-zonal\"");
  if (zonal) {
    const long long degree = cfg.integer_or("zonal_degree", 2);
    cfg.require(degree >= 1 && degree <= 8, "zonal_degree", "must be in [1, 8]");
    m.zonal_time_interpolation = cfg.choice(
        "map_time_interpolation", {{"linear", TimeInterpolation::kLinear}, {"nearest", TimeInterpolation::kNearest}},
        TimeInterpolation::kLinear);
    const auto load = [&](const char* key, const char* fallback) {
      const std::string file = cfg.text_or(key, fallback);
      const auto path = ctx.resolve_data(file, cfg, key);
      try {
        return std::make_shared<const ZonalFitSeries>(
            fit_zonal_series(EarthMap::load(path.string()), static_cast<int>(degree)));
      } catch (const std::exception& e) {
        cfg.fail(key, e.what());
      }
    };
    m.zonal_olr = load("olr_map", kShippedOlrMap);
    m.zonal_albedo = load("albedo_map", kShippedAlbedoMap);
  }
  try {
    validate_flux_model(m);
  } catch (const std::exception& e) {
    cfg.fail("flux", e.what());
  }
  return m;
}

}  // namespace sailforce::prp_spherical
