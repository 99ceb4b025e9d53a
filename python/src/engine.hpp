#pragma once
// The host side of the Python module: scenarios as Python objects, plugin
// registries and composed models cached per search path, and running long C++
// work with the GIL released while still answering Ctrl-C.

#include <pybind11/pybind11.h>
#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <string>
#include <vector>

namespace sailforce::python {

namespace fs = std::filesystem;

/// Where plugins and data are looked for; resolved in Python
/// (sailforce/_search.py) so that the defaults are relative to the module, not
/// to the python3 executable.
struct SearchDirs {
  std::vector<fs::path> plugin_dirs;
  std::vector<fs::path> data_dirs;
  std::string key() const;  ///< identifies the plugin search path (one registry per key)
};

/// `sailforce.Scenario`: an immutable, checked scenario and the models composed
/// for it (one set per plugin search path, made on first use: composing can
/// load maps and costs milliseconds).
struct PyScenario {
  std::shared_ptr<const host::Scenario> sc;
  std::map<std::string, std::shared_ptr<host::ComposedModels>> composed;
  /// evaluate()'s host context per search path (over composed[key]): its Sun table costs about as
  /// much as 10^4 evaluations to build, so it is kept while the states' epochs fit its span.
  struct Context {
    std::shared_ptr<host::Dynamics> dynamics;
    double span_s = 0.0;
  };
  std::map<std::string, Context> contexts;
};

/// The module's logger (stderr; level "warn" unless set_log_level() says
/// otherwise).
std::shared_ptr<spdlog::logger> logger();
void set_log_level(const std::string& level);

/// The registry for a search path, loaded once per process and key (refusals
/// logged as warnings).
std::shared_ptr<host::PluginRegistry> registry_for(const SearchDirs& dirs);
/// The scenario's models for a search path (cached on the scenario). Call with
/// the GIL held.
std::shared_ptr<host::ComposedModels> composed_for(PyScenario& s, const SearchDirs& dirs);

/// Runs `work(stop)` on a worker thread with the GIL released. Every 50 ms the
/// calling (main) thread takes the GIL and runs Python's signal handlers: on
/// Ctrl-C it sets `stop`, waits for the worker to wind down, and raises
/// KeyboardInterrupt. Exceptions of `work` are rethrown here.
void run_interruptible(const std::function<void(const std::atomic<bool>& stop)>& work);

/// The module functions behind sailforce.run, .sweep and .plugins
/// (docs/python.md).
pybind11::dict run(PyScenario& s, const fs::path& output_dir, bool write_files, const SearchDirs& dirs, bool progress);
pybind11::dict sweep(const fs::path& sweep_file, const fs::path& output_dir, int jobs, bool resume, bool progress,
                     const SearchDirs& dirs);
pybind11::dict plugins(const SearchDirs& dirs);

}  // namespace sailforce::python
