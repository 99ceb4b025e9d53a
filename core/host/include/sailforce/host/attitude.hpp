#pragma once
/// \file
/// Attitude (steering) laws in the host: the interface is the plugin API's (attitude_law.hpp);
/// the laws themselves come from plugins (the shipped ones from plugins/attitude_laws), created
/// by name from `[attitude] law` like force models.

#include <sailforce/attitude_law.hpp>
#include <sailforce/host/registry.hpp>

#include <spdlog/logger.h>
#include <Eigen/Geometry>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sailforce::host {

// The host's own code and tests name these in sailforce::host, where they lived before.
using sailforce::AttitudeInput;
using sailforce::AttitudeLaw;
using sailforce::LawContext;

struct Scenario;

/// The context a plugin entry named `name` is created with: the `[spacecraft]` table, a child of
/// `log` named after the entry, `data_dirs` and the scenario's folder (force models and laws alike).
PluginContext plugin_context_for(const Scenario& sc, const std::string& name,
                                 const std::shared_ptr<spdlog::logger>& log,
                                 const std::vector<std::filesystem::path>& data_dirs);

/// Creates the scenario's `[attitude]` law through the registry: the law's context carries the
/// `[spacecraft]` table, a child of `log` named after the law, `data_dirs` and the run's epoch
/// and length. Throws ConfigError naming the key (an unknown law lists the loaded ones).
LawPtr create_attitude_law(const Scenario& sc, const PluginRegistry& registry,
                           const std::shared_ptr<spdlog::logger>& log,
                           const std::vector<std::filesystem::path>& data_dirs);

}  // namespace sailforce::host
