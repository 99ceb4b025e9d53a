#pragma once
/* The plugin ABI: one C struct, exported under an alias that carries the ABI major.
 *
 * Standard layout; abi_version and info_size come first and never move. The host reads no field
 * before the check guarding it: alias present, abi_version, info_size, build_id (string equality),
 * entry names, and only then create. Bump SAILFORCE_FORCE_PLUGIN_ABI (top-level CMakeLists.txt,
 * the one place) when this struct or a factory signature changes; bump
 * SAILFORCE_FORCE_API_REVISION (below) when EvalContext, PluginContext, LawContext, ConfigView,
 * ConfigNode, DiagnosticSink, AttitudeInput or the virtual functions of ForceModel or AttitudeLaw
 * change.
 *
 * ABI 2 added the attitude-law table (laws, law_count): a plugin provides force models, attitude
 * laws or both. ABI 1 had the model table only. */

#include <stdint.h>

/* The revision of the C++ types behind the descriptor (EvalContext, ForceModel, PluginContext,
 * ConfigView, DiagnosticSink, AttitudeLaw, AttitudeInput, LawContext) within one ABI major. It
 * enters SAILFORCE_BUILD_ID, so a plugin built against another revision is refused at load time
 * ("build id mismatch") while the plugin directory (plugins-<abi>) stays. Bump it when one of those
 * types changes layout or virtuals. 2: ForceModel::needs(), EvalNeeds, EvalContext::s_hat_gcrf.
 * 3: PluginContext::craft (the typed Spacecraft); EvalContext::shadow_factor, the shadow factor of
 * the scenario's [environment] shadow (EvalNeeds::kShadowFactor).
 * 4: AttitudeLaw::switch_count() and switching_function(in, k) in place of has_switch() and
 * switching_function(in); AttitudeInput::branch one entry per switch; AttitudeLaw::normal_gcrf()
 * (a new virtual) and EvalNeeds::kSailNormal; kShadowFactor no longer implies sun_fraction (with
 * shadow events the hard shadow skips the geometry). */
#define SAILFORCE_FORCE_API_REVISION 4

#ifdef __cplusplus
namespace sailforce {
class ForceModel;
class AttitudeLaw;
class ConfigView;
struct PluginContext;
struct LawContext;
}  // namespace sailforce
typedef sailforce::ForceModel* (*sailforce_force_create_fn)(const sailforce::ConfigView&,
                                                            const sailforce::PluginContext&);
typedef sailforce::AttitudeLaw* (*sailforce_attitude_create_fn)(const sailforce::ConfigView&,
                                                                const sailforce::LawContext&);
#else
typedef void* (*sailforce_force_create_fn)(const void*, const void*);
typedef void* (*sailforce_attitude_create_fn)(const void*, const void*);
#endif

/* One model a plugin provides: its scenario name (lowercase, dotted) and its factory. */
struct sailforce_force_model_entry {
  const char* name;
  sailforce_force_create_fn create;
};

/* One attitude law a plugin provides: its `[attitude] law` name and its factory. */
struct sailforce_attitude_law_entry {
  const char* name;
  sailforce_attitude_create_fn create;
};

/* The descriptor each plugin exports. Either table may be empty (count 0), not both. */
struct sailforce_force_plugin_info {
  uint32_t abi_version; /* SAILFORCE_FORCE_PLUGIN_ABI the plugin was built against */
  uint32_t info_size;   /* sizeof(struct sailforce_force_plugin_info) in the plugin */
  const char* build_id; /* SAILFORCE_BUILD_ID expanded in the plugin's translation unit */
  const char* plugin_name;
  const char* plugin_version;
  const struct sailforce_force_model_entry* models;
  uint32_t model_count;
  const struct sailforce_attitude_law_entry* laws;
  uint32_t law_count;
};

#define SAILFORCE_PP_CAT_(a, b) a##b
#define SAILFORCE_PP_CAT(a, b) SAILFORCE_PP_CAT_(a, b)
#define SAILFORCE_PP_STR_(a) #a
#define SAILFORCE_PP_STR(a) SAILFORCE_PP_STR_(a)

/* The exported alias: sailforce_force_plugin_v<ABI>. An old plugin lacks the new alias. */
#define SAILFORCE_FORCE_PLUGIN_ALIAS SAILFORCE_PP_CAT(sailforce_force_plugin_v, SAILFORCE_FORCE_PLUGIN_ABI)
#define SAILFORCE_FORCE_PLUGIN_ALIAS_NAME SAILFORCE_PP_STR(SAILFORCE_FORCE_PLUGIN_ALIAS)
