// libFuzzer target: TOML text → scenario load, as `sailprop run` does before it loads plugins
// (read_toml_text + scenario_from_tree), then the parts of compose() that need no force model: the
// attitude law (through the shipped attitude_laws plugin, loaded once) and the sail optics. The documented failure is
// sailforce::ConfigError; anything else escaping (another exception, a crash, a sanitizer report) is a finding.
#include <sailforce/config.hpp>
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/toml_reader.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sailforce::ConfigNode root = sailforce::host::read_toml_text(text, "fuzz.toml");
    const sailforce::host::Scenario sc = sailforce::host::scenario_from_tree(std::move(root), "fuzz.toml");
    // A scenario that loads must be one a run can start from.
    for (double v : sc.orbit.state)
      if (!std::isfinite(v)) __builtin_trap();
    if (!(sc.propagation.duration_s > 0.0)) __builtin_trap();
    static sailforce::host::PluginRegistry laws;
    static const bool loaded = laws.load_file(SAILFORCE_ATTITUDE_LAWS_PLUGIN).ok();
    if (!loaded) __builtin_trap();
    const auto law = sailforce::host::create_attitude_law(sc, laws, nullptr, {});
    // The typed spacecraft was parsed with the scenario: a loaded a_c is a usable one.
    if (sc.craft.characteristic_acceleration_mps2 && !(*sc.craft.characteristic_acceleration_mps2 > 0.0))
      __builtin_trap();
  } catch (const sailforce::ConfigError&) {
    // the documented outcome for bad input
  }
  return 0;
}
