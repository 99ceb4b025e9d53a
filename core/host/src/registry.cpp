#include <sailforce/host/registry.hpp>

#include <sailforce/plugin_abi.h>
#include <sailforce/build_id.hpp>
#include <sailforce/host/elf_check.hpp>

#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string_view>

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

namespace {

// Model and law names alike: what a scenario can spell unquoted in messages and file names.
bool valid_entry_name(const std::string& name) {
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

// What to do about a file exporting another ABI's descriptor alias (sailforce_force_plugin_v<N>):
// the alias names the ABI it was built for, so say which and what to do.
std::string hint_for_other_abi(const std::vector<std::string>& aliases) {
  static const std::string prefix = "sailforce_force_plugin_v";
  if (aliases.size() != 1 || aliases[0].size() <= prefix.size() || aliases[0].size() > prefix.size() + 9) return "";
  const std::string digits = aliases[0].substr(prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return "";
  const unsigned long abi = std::stoul(digits);
  const std::string host = std::to_string(SAILFORCE_FORCE_PLUGIN_ABI);
  if (abi < SAILFORCE_FORCE_PLUGIN_ABI)
    return ": built for plugin ABI " + digits + "; this sailprop loads ABI " + host +
           ": rebuild it against the current SDK";
  return ": built for plugin ABI " + digits + "; this sailprop loads ABI " + host + ": use a sailprop of ABI " +
         digits + ", or rebuild the plugin against this one's SDK";
}

constexpr std::uint32_t kMaxEntries = 4096;  // per table; a damaged count must not make us read on

}  // namespace

const char* to_string(EntryKind kind) { return kind == EntryKind::kForceModel ? "force model" : "attitude law"; }

struct PluginRegistry::Impl {
  template <class Create>
  struct Factory {
    Create create;
    std::shared_ptr<const boost::dll::shared_library> library;
    std::size_t entry_index;  // into report_
    int tier;
  };
  std::map<std::string, Factory<sailforce_force_create_fn>> models;
  std::map<std::string, Factory<sailforce_attitude_create_fn>> laws;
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

namespace {

// The names of one descriptor table into `names`; "" or why the table is refused.
template <class Entry>
std::string read_names(const Entry* table, std::uint32_t count, const char* what, std::vector<std::string>& names) {
  if (table == nullptr) return "";
  if (count > kMaxEntries)
    return "the " + std::string(what) + " table claims " + std::to_string(count) + " entries (at most " +
           std::to_string(kMaxEntries) + ")";
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string name = table[i].name ? table[i].name : "";
    names.push_back(name);
    if (!valid_entry_name(name) || table[i].create == nullptr)
      return "invalid " + std::string(what) + " name \"" + name +
             "\" (lowercase, digits, '.', '_', '-'; with a factory)";
  }
  return "";
}

}  // namespace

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
    const std::vector<std::string> aliases = exported_symbols(file, "sailforce_force_plugin_v");
    std::string found;
    for (const auto& a : aliases) found += (found.empty() ? "" : ", ") + a;
    if (found.empty()) found = "none";
    entry.expected = SAILFORCE_FORCE_PLUGIN_ALIAS_NAME;
    entry.found = found;
    std::string msg = "no entry point: expected symbol " + entry.expected + ", found " + found;
    if (found != "none") {
      const std::string hint = hint_for_other_abi(aliases);
      msg += hint.empty() ? " (built for another plugin ABI)" : hint;
    }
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
  if (std::string why = read_names(info.models, info.model_count, "model", entry.models); !why.empty())
    return finish(LoadStage::kModelName, why);
  if (std::string why = read_names(info.laws, info.law_count, "attitude law", entry.laws); !why.empty())
    return finish(LoadStage::kModelName, why);
  if (entry.models.empty() && entry.laws.empty())
    return finish(LoadStage::kModelName, "plugin provides no force models and no attitude laws");
  // A name earlier in the search path wins; the same name twice in one directory is an error.
  auto clash = [&](const auto& table, const std::vector<std::string>& names, const char* what) -> std::string {
    for (const auto& name : names) {
      auto it = table.find(name);
      if (it == table.end()) continue;
      const LoadEntry& other = report_[it->second.entry_index];
      entry.found = other.file.string();
      return std::string(what) + " \"" + name + "\" is already provided by " + other.file.string() +
             (it->second.tier == tier ? " (same search directory: an error; remove one of them)"
                                      : " (earlier in the search path; this file is ignored)");
    }
    return "";
  };
  if (std::string why = clash(impl_->models, entry.models, "model"); !why.empty())
    return finish(LoadStage::kDuplicate, why);
  if (std::string why = clash(impl_->laws, entry.laws, "attitude law"); !why.empty())
    return finish(LoadStage::kDuplicate, why);
  const std::size_t index = report_.size();
  for (std::size_t i = 0; i < entry.models.size(); ++i)
    impl_->models[entry.models[i]] = {info.models[i].create, lib, index, tier};
  for (std::size_t i = 0; i < entry.laws.size(); ++i)
    impl_->laws[entry.laws[i]] = {info.laws[i].create, lib, index, tier};
  std::string list;
  for (const auto& n : entry.models) list += (list.empty() ? "" : ", ") + n;
  for (const auto& n : entry.laws) list += (list.empty() ? "" : ", ") + n + " (attitude law)";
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

std::vector<std::string> PluginRegistry::law_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : impl_->laws) out.push_back(k);
  return out;
}

bool PluginRegistry::has_law(const std::string& name) const { return impl_->laws.count(name) > 0; }

const LoadEntry* PluginRegistry::law_provider(const std::string& name) const {
  auto it = impl_->laws.find(name);
  return it == impl_->laws.end() ? nullptr : &report_[it->second.entry_index];
}

namespace {

// The parts of creating a model and a law that are the same: the unknown-name message at `key`
// and the factory call, whose failures become ConfigErrors naming the plugin and the entry.
template <class Ptr, class Table, class Context>
Ptr create_entry(const Table& table, const std::vector<LoadEntry>& report, const char* what, const char* key,
                 const std::string& name, const ConfigView& cfg, const Context& ctx) {
  auto it = table.find(name);
  if (it == table.end()) {
    std::vector<std::string> names;
    for (const auto& [n, f] : table) names.push_back(n);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    std::string rule =
        "unknown " + std::string(what) + "; available: " + (list.empty() ? std::string("(none loaded)") : list);
    const std::string near = nearest_spelling(name, names);
    if (!near.empty()) rule += " (did you mean \"" + near + "\"?)";
    const bool law = std::string_view(key) == "law";
    for (const auto& e : report) {
      const auto& claimed = law ? e.laws : e.models;
      if (!e.ok() && std::find(claimed.begin(), claimed.end(), name) != claimed.end())
        rule += "; " + e.file.string() + " would provide it but was refused (" + to_string(e.stage) + ")";
    }
    cfg.fail(key, rule);
  }
  const auto& f = it->second;
  const LoadEntry& provider = report[f.entry_index];
  const std::string who =
      std::string(what) + " \"" + name + "\" (plugin " + provider.plugin_name + ", " + provider.file.string() + ")";
  typename Ptr::pointer raw = nullptr;
  try {
    raw = f.create(cfg, ctx);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    // fail_table(): "FILE:LINE: forces[i] (model): ..." (the table's own position, if any).
    cfg.fail_table(who + " failed to initialise: " + e.what());
  } catch (...) {
    cfg.fail_table(who + " failed to initialise with an unknown (non-std) exception");
  }
  if (!raw) cfg.fail_table(who + " factory returned null");
  return Ptr(raw, LibraryHoldingDeleter{f.library});
}

}  // namespace

ModelPtr PluginRegistry::create(const std::string& name, const ConfigView& cfg, const PluginContext& ctx) const {
  return create_entry<ModelPtr>(impl_->models, report_, "model", "model", name, cfg, ctx);
}

LawPtr PluginRegistry::create_law(const std::string& name, const ConfigView& cfg, const LawContext& ctx) const {
  return create_entry<LawPtr>(impl_->laws, report_, "attitude law", "law", name, cfg, ctx);
}

}  // namespace sailforce::host
