#include "srp_optical.hpp"

#include <sailforce/constants.hpp>

namespace sailforce::srp_optical {

SrpSettings parse_srp_settings(const ConfigView& cfg, const PluginContext& ctx) {
  // The shadow is the scenario's, one setting for every model: a key per model would let two
  // models of one run see different shadows.
  if (cfg.has("shadow"))
    cfg.fail("shadow",
             "has moved to [environment] shadow, the one shadow setting for every model (\"conical-hard\", the "
             "default, \"conical\" or \"none\"): set it there and remove it here");
  cfg.allow_only({"model", "scale_sun_distance"});
  SrpSettings s;
  s.sail = ctx.craft.optics;
  s.a_c_mps2 = radiation::characteristic_acceleration_mps2(ctx.craft, ctx.spacecraft);
  s.scale_sun_distance = cfg.boolean_or("scale_sun_distance", false);
  return s;
}

}  // namespace sailforce::srp_optical
