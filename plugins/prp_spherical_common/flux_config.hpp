#pragma once
/// \file
/// One parser for the planetary-flux keys shared by the spherical PRP plugins (`flux = ...`).

#include <sailforce/config.hpp>
#include <sailforce/earth/knocke.hpp>
#include <sailforce/plugin_context.hpp>

#include <string>
#include <vector>

namespace sailforce::prp_spherical {

/// The keys parse_flux_model() reads (for allow_only lists):
/// flux ("knocke" | "constant" | "map-zonal"), albedo_W_m2, infrared_W_m2 (constant only),
/// averaging ("area" | "solid-angle"), albedo, infrared (bool: parts on/off),
/// albedo_integration ("product" | "exact"), seasonal (bool, knocke), scale_sun_distance (bool),
/// olr_map, albedo_map (map files for map-zonal; default the shipped CERES maps),
/// zonal_degree (2..8), map_time_interpolation ("linear" | "nearest").
const std::vector<std::string>& flux_config_keys();

/// Reads and validates the flux keys of a [[forces]] table. Map files are resolved through
/// ctx.resolve_data(); errors name the key.
earth::FluxModel parse_flux_model(const ConfigView& cfg, const PluginContext& ctx);

}  // namespace sailforce::prp_spherical
