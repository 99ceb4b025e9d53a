#pragma once
/// \file
/// What the host hands a plugin when it creates a model.

#include <sailforce/force_api_export.h>
#include <sailforce/config.hpp>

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
  /// The scenario's [spacecraft] table: sail optics and characteristic acceleration, shared by
  /// all radiation models.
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
