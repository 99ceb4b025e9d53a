#pragma once
/// \file
/// The plugin host: discovers plugin modules, checks their ABI, and creates force models and
/// attitude laws by name. Apps and tests link this; plugins never do.

#include <sailforce/attitude_law.hpp>
#include <sailforce/config.hpp>
#include <sailforce/force_model.hpp>
#include <sailforce/plugin_context.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sailforce::host {

/// Frees the model or law with the plugin's own code, then releases the library handle: the
/// shared library stays mapped for as long as any object it created lives.
struct LibraryHoldingDeleter {
  std::shared_ptr<const void> library;  // a boost::dll::shared_library, type-erased
  /// Runs the plugin's destructor while the library is mapped, then drops the handle (reset()
  /// on a ModelPtr keeps its deleter object, so the handle must be released here).
  void operator()(ForceModel* m) {
    delete m;
    library.reset();
  }
  void operator()(AttitudeLaw* law) {
    delete law;
    library.reset();
  }
};
using ModelPtr = std::unique_ptr<ForceModel, LibraryHoldingDeleter>;
using LawPtr = std::unique_ptr<AttitudeLaw, LibraryHoldingDeleter>;

/// What a descriptor entry provides (`sailprop plugins` shows it per entry).
enum class EntryKind { kForceModel, kAttitudeLaw };
const char* to_string(EntryKind kind);  ///< "force model", "attitude law"

/// How far loading one file got. kFileCheck: refused before dlopen (not a regular file, or a
/// damaged or foreign ELF file; see elf_check.hpp).
enum class LoadStage {
  kFileCheck,
  kOpen,
  kEntryPoint,
  kAbiVersion,
  kInfoSize,
  kBuildId,
  kModelName,
  kDuplicate,
  kLoaded
};
const char* to_string(LoadStage stage);

/// One line of the load report.
struct LoadEntry {
  std::filesystem::path file;
  LoadStage stage = LoadStage::kOpen;
  std::string expected, found;  ///< for version / size / build-id mismatches
  std::string message;          ///< full sentence naming file, stage, expected and found
  std::string plugin_name, plugin_version, build_id;
  std::vector<std::string> models;  ///< force models this file provides (or claimed, if refused)
  std::vector<std::string> laws;    ///< attitude laws this file provides (or claimed, if refused)
  bool ok() const { return stage == LoadStage::kLoaded; }
};

/// Where to look, in priority order (earlier tiers win a model- or law-name clash).
struct SearchPath {
  std::vector<std::filesystem::path> files;  ///< --plugin FILE
  std::vector<std::filesystem::path> dirs;   ///< --plugin-dir DIR, then SAILFORCE_PLUGIN_PATH, then default
};

/// The default search path: `extra_dirs` (e.g. --plugin-dir), then each entry of the
/// SAILFORCE_PLUGIN_PATH environment variable (colon-separated), then
/// <dir of the running program>/../lib/sailforce/plugins-<abi>.
SearchPath default_search_path(const std::vector<std::filesystem::path>& extra_files,
                               const std::vector<std::filesystem::path>& extra_dirs);

/// The default data directories: SAILFORCE_DATA_PATH entries, then
/// <dir of the running program>/../share/sailforce, then the source tree's share/ (build tree only).
std::vector<std::filesystem::path> default_data_dirs();

/// The host's own build fingerprint (SAILFORCE_BUILD_ID as compiled into the host).
std::string host_build_id();

/// Model name → factory and law name → factory, filled from plugin modules. Models and laws have
/// names of their own: a law may share a name with a model.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Loads every plugin module found on `path`. Never throws for a bad file: each file gets a
  /// LoadEntry. Files are `libsailforce_force_*<suffix>` in each directory, sorted by name;
  /// a file seen twice is skipped.
  void load(const SearchPath& path);
  /// Loads one file (appends its entry; `tier` orders clashes). Returns the entry.
  const LoadEntry& load_file(const std::filesystem::path& file, int tier = 0);

  const std::vector<LoadEntry>& report() const { return report_; }
  std::vector<std::string> model_names() const;
  bool has_model(const std::string& name) const;
  /// The load entry of the file that provides `name`, or nullptr.
  const LoadEntry* provider(const std::string& name) const;

  /// Creates a model. Throws ConfigError for an unknown name (listing the available models, the
  /// nearest spelling and any refused file that claimed it); exceptions from the plugin's factory
  /// are rethrown as ConfigError naming the plugin and model.
  ModelPtr create(const std::string& name, const ConfigView& cfg, const PluginContext& ctx) const;

  std::vector<std::string> law_names() const;
  bool has_law(const std::string& name) const;
  /// The load entry of the file that provides law `name`, or nullptr.
  const LoadEntry* law_provider(const std::string& name) const;
  /// Creates the law `name` from its `[attitude]` table `cfg`. Throws ConfigError at cfg's "law"
  /// for an unknown name (the available laws, the nearest spelling, any refused file that claimed
  /// it); exceptions from the factory are rethrown as ConfigError naming the plugin and law.
  LawPtr create_law(const std::string& name, const ConfigView& cfg, const LawContext& ctx) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<LoadEntry> report_;
};

}  // namespace sailforce::host
