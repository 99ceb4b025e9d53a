#include <sailforce/plugin_context.hpp>

#include <system_error>

namespace sailforce {

std::filesystem::path PluginContext::resolve_data(std::string_view relative, const ConfigView& cfg,
                                                  std::string_view key) const {
  namespace fs = std::filesystem;
  const fs::path wanted{std::string(relative)};
  std::error_code ec;
  if (wanted.is_absolute()) {
    if (fs::is_regular_file(wanted, ec)) return wanted;
    cfg.fail(key, "file not found");
  }
  std::vector<fs::path> tried;
  if (!scenario_dir.empty()) tried.push_back(scenario_dir);
  tried.insert(tried.end(), data_dirs.begin(), data_dirs.end());
  for (const auto& dir : tried) {
    const fs::path candidate = dir / wanted;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  std::string where;
  for (const auto& dir : tried) where += (where.empty() ? "" : ", ") + dir.string();
  cfg.fail(key, "file not found; searched: " + (where.empty() ? std::string("(no directories)") : where));
}

}  // namespace sailforce
