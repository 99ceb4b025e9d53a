// Where the host looks for plugins and data files (registry.hpp): the search path, the data
// directories and the running program's own location.
#include <sailforce/host/registry.hpp>

#include <sailforce/plugin_abi.h>
#include <sailforce/build_id.hpp>

#include <boost/dll/runtime_symbol_info.hpp>

#include <cstdlib>

#ifndef SAILFORCE_SOURCE_SHARE_DIR
#define SAILFORCE_SOURCE_SHARE_DIR ""
#endif

namespace sailforce::host {
namespace fs = std::filesystem;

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

}  // namespace sailforce::host
