// sailprop plot RESULTS_DIR: the plots of one run's results folder (host/run_plots.hpp).
#include "commands.hpp"

#include <sailforce/host/run_plots.hpp>
#include <sailforce/io/names.hpp>

#include <cstdio>
#include <filesystem>

namespace sailprop {
namespace fs = std::filesystem;

int cmd_plot(const GlobalOptions& /*g*/, const fs::path& results_dir) {
  if (!fs::is_directory(results_dir))
    throw sailforce::host::PlotError(sailforce::io::clip_for_message(results_dir.string()) +
                                     ": not a folder (give a run's results folder, e.g. results/<scenario-name>)");
  for (const fs::path& f : sailforce::host::write_run_plots(results_dir)) std::printf("wrote %s\n", f.string().c_str());
  return 0;
}

}  // namespace sailprop
