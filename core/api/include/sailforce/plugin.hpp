#pragma once
/// \file
/// What a plugin's one .cpp needs to export its models:
///
///     SAILFORCE_FORCE_PLUGIN("gravity", "1.0.0", sailforce::model_entry<Gravity>("gravity"))
///
/// A model type T must be constructible as T(const ConfigView& cfg, const PluginContext& ctx)
/// and throw ConfigError for bad settings.

#include <sailforce/plugin_abi.h>
#include <sailforce/build_id.hpp>
#include <sailforce/config.hpp>
#include <sailforce/force_model.hpp>
#include <sailforce/plugin_context.hpp>

#include <boost/dll/alias.hpp>

namespace sailforce {

template <class T>
ForceModel* create_model(const ConfigView& cfg, const PluginContext& ctx) {
  return new T(cfg, ctx);
}

/// The descriptor entry for model T under `name`.
template <class T>
constexpr sailforce_force_model_entry model_entry(const char* name) {
  return sailforce_force_model_entry{name, &create_model<T>};
}

}  // namespace sailforce

/// Exports the plugin descriptor under sailforce_force_plugin_v<ABI>. Use once per module.
#define SAILFORCE_FORCE_PLUGIN(PLUGIN_NAME, PLUGIN_VERSION, ...)                                           \
  namespace sailforce_plugin_detail {                                                                      \
  static const sailforce_force_model_entry kModels[] = {__VA_ARGS__};                                      \
  const sailforce_force_plugin_info kInfo = {SAILFORCE_FORCE_PLUGIN_ABI,                                   \
                                             static_cast<uint32_t>(sizeof(sailforce_force_plugin_info)),   \
                                             SAILFORCE_BUILD_ID,                                           \
                                             PLUGIN_NAME,                                                  \
                                             PLUGIN_VERSION,                                               \
                                             kModels,                                                      \
                                             static_cast<uint32_t>(sizeof(kModels) / sizeof(kModels[0]))}; \
  }                                                                                                        \
  BOOST_DLL_ALIAS(sailforce_plugin_detail::kInfo, SAILFORCE_FORCE_PLUGIN_ALIAS)
