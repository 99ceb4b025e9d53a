#pragma once
/// \file
/// What the host hands a plugin when it creates a model.

#include <sailforce/force_api_export.h>
#include <sailforce/config.hpp>
#include <sailforce/spacecraft.hpp>

#include <spdlog/logger.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce {

/// Host services for a model being created. Valid during create(); copy what you keep
/// (the logger is a shared_ptr: keep it).
struct SAILFORCE_FORCE_API PluginContext {
  /// An unregistered child of the host's logger, sharing its sinks and level. Log through it,
  /// never through spdlog's default registry (it splits across shared libraries).
  std::shared_ptr<spdlog::logger> logger;
  /// Data directories, searched in order by resolve_data().
  std::vector<std::filesystem::path> data_dirs;
  /// The scenario's [spacecraft] table as the host parsed and checked it: mass, sail area, a_c
  /// and optics. Read these here, never from `spacecraft` (one parser for every model and law).
  Spacecraft craft;
  /// The same table as written, for a plugin's own keys (`drag_coefficient`): a key a composed
  /// model or law looks up here is accepted in the scenario, any other is refused.
  ConfigView spacecraft;
  /// The model name being created (`prp.gridded`).
  std::string model_name;
  /// Directory of the scenario file (relative data paths are tried there first).
  std::filesystem::path scenario_dir;

  /// Finds a data file: absolute paths as given; relative ones in scenario_dir, then each of
  /// data_dirs. Throws ConfigError naming `key`, the value and every directory searched.
  std::filesystem::path resolve_data(std::string_view relative, const ConfigView& cfg, std::string_view key) const;
};

}  // namespace sailforce
