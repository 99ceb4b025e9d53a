#pragma once
/// \file
/// Settings and diagnostics shared by the spherical PRP plugins (prp.spherical.optical and
/// prp.spherical.ideal): one parser, so the two never disagree on a key.

#include <sailforce/config.hpp>
#include <sailforce/diagnostics.hpp>
#include <sailforce/earth/knocke.hpp>
#include <sailforce/eval_context.hpp>
#include <sailforce/plugin_context.hpp>
#include <sailforce/radiation/optics.hpp>

namespace sailforce::prp_spherical {

struct SphericalPrpSettings {
  radiation::OpticalSail sail;  ///< the typed spacecraft's (ctx.craft)
  double a_c_mps2 = 4.5e-5;     ///< the typed spacecraft's (ctx.craft)
  earth::FluxModel flux;        ///< from the [[forces]] table
};

/// Takes optics and a_c from ctx.craft and reads the flux keys; rejects any other key of the table.
SphericalPrpSettings parse_spherical_prp_settings(const ConfigView& cfg, const PluginContext& ctx);

/// The planetary flux S at the evaluation context (albedo and infrared parts) [W/m²].
earth::FluxSplit flux_at(const earth::FluxModel& flux, const EvalContext& ctx);

/// Reports flux_albedo_wpm2, flux_infrared_wpm2, flux_total_wpm2 and the flux model name.
void report_flux(const earth::FluxModel& flux, const earth::FluxSplit& s, DiagnosticSink& out);

}  // namespace sailforce::prp_spherical
