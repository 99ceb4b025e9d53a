#include <sailforce/plugin_context.hpp>

#include <string>
#include <system_error>

namespace sailforce {
namespace {

// What a path that exists but is not a regular file is, for "file not found"
// messages: a FIFO or a device under the wanted name is never handed to a
// reader (it would block or never end).
std::string not_regular(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st)) return {};
  const char* kind = fs::is_directory(st)        ? "a directory"
                     : fs::is_fifo(st)           ? "a FIFO (named pipe)"
                     : fs::is_character_file(st) ? "a character device"
                     : fs::is_block_file(st)     ? "a block device"
                     : fs::is_socket(st)         ? "a socket"
                                                 : "not a regular file";
  return p.string() + " is " + kind + ", not a regular file";
}

}  // namespace

std::filesystem::path PluginContext::resolve_data(std::string_view relative, const ConfigView& cfg,
                                                  std::string_view key) const {
  namespace fs = std::filesystem;
  const fs::path wanted{std::string(relative)};
  std::error_code ec;
  if (wanted.is_absolute()) {
    if (fs::is_regular_file(wanted, ec)) return wanted;
    const std::string why = not_regular(wanted);
    cfg.fail(key, why.empty() ? std::string("file not found") : "file not found: " + why);
  }
  std::vector<fs::path> tried;
  if (!scenario_dir.empty()) tried.push_back(scenario_dir);
  tried.insert(tried.end(), data_dirs.begin(), data_dirs.end());
  for (const auto& dir : tried) {
    const fs::path candidate = dir / wanted;
    if (fs::is_regular_file(candidate, ec)) return candidate;
  }
  std::string where, found;
  for (const auto& dir : tried) {
    where += (where.empty() ? "" : ", ") + dir.string();
    if (const std::string why = not_regular(dir / wanted); !why.empty()) found += "; " + why;
  }
  cfg.fail(key, "file not found; searched: " + (where.empty() ? std::string("(no directories)") : where) + found);
}

}  // namespace sailforce
