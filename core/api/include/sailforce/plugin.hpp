#pragma once
/// \file
/// What a plugin's one .cpp needs to export its force models and attitude laws:
///
///     SAILFORCE_FORCE_PLUGIN("gravity", "1.0.0", sailforce::model_entry<Gravity>("gravity"))
///     SAILFORCE_FORCE_PLUGIN("my_laws", "1.0.0", sailforce::law_entry<Cone>("my.cone"),
///                            sailforce::model_entry<Push>("my.push"))
///
/// A model type T must be constructible as T(const ConfigView& cfg, const PluginContext& ctx), a
/// law type L as L(const ConfigView& attitude, const LawContext& ctx); both throw ConfigError for
/// bad settings. Entries of either kind may come in any order.

#include <sailforce/plugin_abi.h>
#include <sailforce/attitude_law.hpp>
#include <sailforce/build_id.hpp>
#include <sailforce/config.hpp>
#include <sailforce/force_model.hpp>
#include <sailforce/plugin_context.hpp>

#include <boost/dll/alias.hpp>

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>

namespace sailforce {

template <class T>
ForceModel* create_model(const ConfigView& cfg, const PluginContext& ctx) {
  return new T(cfg, ctx);
}

template <class L>
AttitudeLaw* create_law(const ConfigView& cfg, const LawContext& ctx) {
  return new L(cfg, ctx);
}

/// The descriptor entry for model T under `name`.
template <class T>
constexpr sailforce_force_model_entry model_entry(const char* name) {
  return sailforce_force_model_entry{name, &create_model<T>};
}

/// The descriptor entry for attitude law L under `name` (the scenario's `[attitude] law`).
template <class L>
constexpr sailforce_attitude_law_entry law_entry(const char* name) {
  return sailforce_attitude_law_entry{name, &create_law<L>};
}

namespace plugin_detail {

/// The entries of type E among the macro's arguments, in their order, as a constant array (the
/// descriptor's tables are plain C arrays: the macro sorts the mixed list into them).
template <class E, class... A>
constexpr auto entries_of(const std::tuple<A...>& all) {
  constexpr std::size_t n = (std::size_t{0} + ... + (std::is_same_v<A, E> ? 1 : 0));
  std::array<E, n> out{};
  std::size_t i = 0;
  std::apply(
      [&](const A&... a) {
        (
            [&](const auto& e) {
              if constexpr (std::is_same_v<std::decay_t<decltype(e)>, E>) out[i++] = e;
            }(a),
            ...);
      },
      all);
  return out;
}

template <class E>
inline constexpr bool is_entry_v =
    std::is_same_v<E, sailforce_force_model_entry> || std::is_same_v<E, sailforce_attitude_law_entry>;

template <class... A>
constexpr bool only_entries(const std::tuple<A...>&) {
  return (is_entry_v<A> && ...);
}

}  // namespace plugin_detail
}  // namespace sailforce

/// Exports the plugin descriptor under sailforce_force_plugin_v<ABI>. Use once per module; the
/// arguments after the version are model_entry<T>(...) and law_entry<L>(...) calls.
#define SAILFORCE_FORCE_PLUGIN(PLUGIN_NAME, PLUGIN_VERSION, ...)                                           \
  namespace sailforce_plugin_detail {                                                                      \
  constexpr auto kEntries = std::make_tuple(__VA_ARGS__);                                                  \
  static_assert(sailforce::plugin_detail::only_entries(kEntries),                                          \
                "SAILFORCE_FORCE_PLUGIN: list sailforce::model_entry<T>(...) and law_entry<L>(...) only"); \
  constexpr auto kModels = sailforce::plugin_detail::entries_of<sailforce_force_model_entry>(kEntries);    \
  constexpr auto kLaws = sailforce::plugin_detail::entries_of<sailforce_attitude_law_entry>(kEntries);     \
  const sailforce_force_plugin_info kInfo = {SAILFORCE_FORCE_PLUGIN_ABI,                                   \
                                             static_cast<uint32_t>(sizeof(sailforce_force_plugin_info)),   \
                                             SAILFORCE_BUILD_ID,                                           \
                                             PLUGIN_NAME,                                                  \
                                             PLUGIN_VERSION,                                               \
                                             kModels.data(),                                               \
                                             static_cast<uint32_t>(kModels.size()),                        \
                                             kLaws.data(),                                                 \
                                             static_cast<uint32_t>(kLaws.size())};                         \
  }                                                                                                        \
  BOOST_DLL_ALIAS(sailforce_plugin_detail::kInfo, SAILFORCE_FORCE_PLUGIN_ALIAS)
