#include <sailforce/host/registry.hpp>

#include <sailforce/plugin_abi.h>
#include <sailforce/build_id.hpp>
#include <sailforce/host/elf_check.hpp>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>

#ifndef SAILFORCE_SOURCE_SHARE_DIR
#define SAILFORCE_SOURCE_SHARE_DIR ""
#endif

namespace sailforce::host {
namespace fs = std::filesystem;

const char* to_string(LoadStage stage) {
  switch (stage) {
    case LoadStage::kFileCheck:
      return "file check";
    case LoadStage::kOpen:
      return "open";
    case LoadStage::kEntryPoint:
      return "entry point";
    case LoadStage::kAbiVersion:
      return "abi version";
    case LoadStage::kInfoSize:
      return "info size";
    case LoadStage::kBuildId:
      return "build id";
    case LoadStage::kModelName:
      return "model name";
    case LoadStage::kDuplicate:
      return "duplicate";
    case LoadStage::kLoaded:
      return "loaded";
  }
  return "?";
}

std::string host_build_id() { return SAILFORCE_BUILD_ID; }

namespace {

fs::path program_dir() {
  std::error_code ec;
  fs::path p = boost::dll::program_location(ec);
  return ec ? fs::path{} : p.parent_path();
}

std::vector<fs::path> split_path_list(const char* value) {
  std::vector<fs::path> out;
  if (!value) return out;
  std::string s(value);
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = s.find(':', start);
    const std::string item = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!item.empty()) out.emplace_back(item);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

bool valid_model_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  if (!std::islower(static_cast<unsigned char>(name.front()))) return false;
  for (char c : name)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '.' ||
          c == '_' || c == '-'))
      return false;
  return name.back() != '.';
}

std::string hint_for_build_id(const std::string& expected, const std::string& found) {
  if (expected.find("align-16") != std::string::npos && found.find("align-32") != std::string::npos)
    return " (built with -mavx or -march=native?)";
  if (found.find("align-") != std::string::npos && expected.find("align-") != std::string::npos &&
      found.substr(found.find("align-")) != expected.substr(expected.find("align-")))
    return " (different Eigen alignment or versions)";
  return "";
}

}  // namespace

SearchPath default_search_path(const std::vector<fs::path>& extra_files, const std::vector<fs::path>& extra_dirs) {
  SearchPath sp;
  sp.files = extra_files;
  sp.dirs = extra_dirs;
  for (auto& d : split_path_list(std::getenv("SAILFORCE_PLUGIN_PATH"))) sp.dirs.push_back(d);
  const fs::path here = program_dir();
  if (!here.empty())
    // The build tree mirrors the install tree, so one relative path serves both (bin/ → <libdir>/).
    sp.dirs.push_back(here / ".." / SAILFORCE_LIBDIR / "sailforce" /
                      ("plugins-" + std::to_string(SAILFORCE_FORCE_PLUGIN_ABI)));
  return sp;
}

std::vector<fs::path> default_data_dirs() {
  std::vector<fs::path> dirs = split_path_list(std::getenv("SAILFORCE_DATA_PATH"));
  const fs::path here = program_dir();
  std::error_code ec;
  if (!here.empty()) {
    const fs::path installed = here / ".." / "share" / "sailforce";
    if (fs::is_directory(installed, ec)) dirs.push_back(fs::weakly_canonical(installed, ec));
  }
  const fs::path source_share = SAILFORCE_SOURCE_SHARE_DIR;
  if (!source_share.empty() && fs::is_directory(source_share, ec)) dirs.push_back(source_share);
  return dirs;
}

struct PluginRegistry::Impl {
  struct Model {
    sailforce_force_create_fn create;
    std::shared_ptr<const boost::dll::shared_library> library;
    std::size_t entry_index;  // into report_
    int tier;
  };
  std::map<std::string, Model> models;
  std::set<fs::path> seen;
  std::vector<int> tiers;  // tier of each report entry
};

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::load(const SearchPath& path) {
  int tier = 0;
  for (const auto& f : path.files) load_file(f, tier);
  for (const auto& dir : path.dirs) {
    ++tier;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    const std::string suffix = boost::dll::shared_library::suffix().string();
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("libsailforce_force_", 0) != 0) continue;
      if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      if (name == "libsailforce_force_api" + suffix) continue;  // the API library itself
      files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) load_file(f, tier);
  }
}

const LoadEntry& PluginRegistry::load_file(const fs::path& file_in, int tier) {
  LoadEntry entry;
  std::error_code ec;
  fs::path file = fs::weakly_canonical(file_in, ec);
  if (ec) file = file_in;
  entry.file = file;
  // A link in a plugin folder is named as found there, with what it points to.
  const std::string shown =
      fs::is_symlink(file_in, ec) ? file_in.string() + " (link to " + file.string() + ")" : file.string();
  auto finish = [&](LoadStage stage, std::string message) -> const LoadEntry& {
    entry.stage = stage;
    entry.message = shown + ": " + to_string(stage) + ": " + message;
    report_.push_back(std::move(entry));
    impl_->tiers.push_back(tier);
    return report_.back();
  };
  if (impl_->seen.count(file)) {
    // Same file reached twice through the search path: not an error, nothing to record.
    static const LoadEntry kSkipped{};
    return kSkipped;
  }
  impl_->seen.insert(file);
  if (!fs::exists(file, ec)) return finish(LoadStage::kOpen, "no such file");
  // dlopen() trusts the file's headers (a truncated copy dies with SIGBUS): check them first.
  if (std::string why = check_plugin_file(file); !why.empty()) return finish(LoadStage::kFileCheck, why);

  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code lec;
  lib->load(file, lec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (lec || !lib->is_loaded()) {
    // Boost 1.74 reports every failed open as bad_file_descriptor and clears dlerror(): repeat
    // the open with dlopen just to record why ("undefined symbol: ...", "invalid ELF header").
    std::string why = lec ? lec.message() : "not loaded";
    if (void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      ::dlclose(h);
    } else if (const char* err = ::dlerror()) {
      why = err;
    }
    return finish(LoadStage::kOpen, "cannot load: " + why);
  }
  if (!lib->has(SAILFORCE_FORCE_PLUGIN_ALIAS_NAME)) {
    // Our own bounded reader, not boost::dll::library_info (which trusts section sizes).
    std::string found;
    for (const auto& a : exported_symbols(file, "sailforce_force_plugin_v")) found += (found.empty() ? "" : ", ") + a;
    if (found.empty()) found = "none";
    entry.expected = SAILFORCE_FORCE_PLUGIN_ALIAS_NAME;
    entry.found = found;
    std::string msg = "no entry point: expected symbol " + entry.expected + ", found " + found;
    if (found != "none") msg += " (built for another plugin ABI)";
    return finish(LoadStage::kEntryPoint, msg);
  }
  const auto& info = lib->get_alias<const sailforce_force_plugin_info>(SAILFORCE_FORCE_PLUGIN_ALIAS_NAME);
  if (info.abi_version != SAILFORCE_FORCE_PLUGIN_ABI) {
    entry.expected = std::to_string(SAILFORCE_FORCE_PLUGIN_ABI);
    entry.found = std::to_string(info.abi_version);
    return finish(LoadStage::kAbiVersion,
                  "plugin ABI version mismatch: expected " + entry.expected + ", found " + entry.found);
  }
  if (info.info_size != sizeof(sailforce_force_plugin_info)) {
    entry.expected = std::to_string(sizeof(sailforce_force_plugin_info));
    entry.found = std::to_string(info.info_size);
    return finish(LoadStage::kInfoSize,
                  "descriptor size mismatch: expected " + entry.expected + " bytes, found " + entry.found);
  }
  entry.expected = host_build_id();
  entry.found = info.build_id ? info.build_id : "(null)";
  if (entry.found != entry.expected) {
    return finish(LoadStage::kBuildId, "build id mismatch: expected \"" + entry.expected + "\", found \"" +
                                           entry.found + "\"" + hint_for_build_id(entry.expected, entry.found));
  }
  entry.expected.clear();
  entry.found.clear();
  // Copy the descriptor strings: they live in the plugin's .rodata.
  entry.plugin_name = info.plugin_name ? info.plugin_name : "";
  entry.plugin_version = info.plugin_version ? info.plugin_version : "";
  entry.build_id = info.build_id;
  if (info.model_count == 0 || info.models == nullptr)
    return finish(LoadStage::kModelName, "plugin provides no models");
  for (std::uint32_t i = 0; i < info.model_count; ++i) {
    const auto& m = info.models[i];
    const std::string name = m.name ? m.name : "";
    entry.models.push_back(name);
    if (!valid_model_name(name) || m.create == nullptr)
      return finish(LoadStage::kModelName,
                    "invalid model name \"" + name + "\" (lowercase, digits, '.', '_', '-'; with a factory)");
  }
  for (const auto& name : entry.models) {
    auto it = impl_->models.find(name);
    if (it != impl_->models.end()) {
      const LoadEntry& other = report_[it->second.entry_index];
      const bool same_tier = it->second.tier == tier;
      entry.found = other.file.string();
      return finish(LoadStage::kDuplicate, "model \"" + name + "\" is already provided by " + other.file.string() +
                                               (same_tier ? " (same search directory: an error; remove one of them)"
                                                          : " (earlier in the search path; this file is ignored)"));
    }
  }
  const std::size_t index = report_.size();
  for (std::uint32_t i = 0; i < info.model_count; ++i)
    impl_->models[entry.models[i]] = Impl::Model{info.models[i].create, lib, index, tier};
  std::string list;
  for (const auto& n : entry.models) list += (list.empty() ? "" : ", ") + n;
  return finish(LoadStage::kLoaded, "plugin " + entry.plugin_name + " " + entry.plugin_version + ": " + list);
}

std::vector<std::string> PluginRegistry::model_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : impl_->models) out.push_back(k);
  return out;
}

bool PluginRegistry::has_model(const std::string& name) const { return impl_->models.count(name) > 0; }

const LoadEntry* PluginRegistry::provider(const std::string& name) const {
  auto it = impl_->models.find(name);
  return it == impl_->models.end() ? nullptr : &report_[it->second.entry_index];
}

ModelPtr PluginRegistry::create(const std::string& name, const ConfigView& cfg, const PluginContext& ctx) const {
  auto it = impl_->models.find(name);
  if (it == impl_->models.end()) {
    const auto names = model_names();
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::string rule = "unknown model; available: " + (list.empty() ? std::string("(none loaded)") : list);
    const std::string near = nearest_spelling(name, names);
    if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
    for (const auto& e : report_)
      if (!e.ok() && std::find(e.models.begin(), e.models.end(), name) != e.models.end())
        rule += "; " + e.file.string() + " would provide it but was refused (" + to_string(e.stage) + ")";
    cfg.fail("model", rule);
  }
  const auto& m = it->second;
  const LoadEntry& provider_entry = report_[m.entry_index];
  ForceModel* raw = nullptr;
  try {
    raw = m.create(cfg, ctx);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // fail_table(): "FILE:LINE: forces[i] (model): ..." (the table's own position, if any).
    cfg.fail_table("model \"" + name + "\" (plugin " + provider_entry.plugin_name + ", " +
                   provider_entry.file.string() + ") failed to initialise: " + e.what());
  } catch (...) {
    cfg.fail_table("model \"" + name + "\" (plugin " + provider_entry.plugin_name + ", " +
                   provider_entry.file.string() + ") failed to initialise with an unknown (non-std) exception");
  }
  if (!raw)
    cfg.fail_table("model \"" + name + "\" (plugin " + provider_entry.plugin_name + ", " +
                   provider_entry.file.string() + ") factory returned null");
  return ModelPtr(raw, LibraryHoldingDeleter{m.library});
}

}  // namespace sailforce::host
