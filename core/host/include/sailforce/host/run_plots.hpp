#pragma once
/// \file
/// Plots of one run's results folder (`sailprop plot DIR`, `[output] plots = true`), drawn by
/// gnuplot started without a shell (io::run_program, cwd = DIR, a script that names only fixed
/// relative file names: the folder's own name never reaches gnuplot).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace sailforce::host {

/// The run plots cannot be drawn (no trajectory.csv, a malformed CSV, gnuplot missing or
/// failing); the message names the file (and line) or the program.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The files write_run_plots() may create in a results folder (removed before a run).
const std::vector<std::string>& run_plot_files();

/// Throws PlotError if gnuplot is not on $PATH.
void require_gnuplot();

/// Reads DIR/trajectory.csv (required), DIR/dependent.csv and DIR/events.csv (optional), each as
/// a bounded regular file, writes the numeric data gnuplot reads (plot_*.dat), the script
/// (plot.gp) and runs gnuplot: run_elements.{svg,png} (a, e, i, a − R over time) and, with
/// dependent.csv, run_accelerations.{svg,png} (each model's |a| and RTN components); shadow
/// intervals from events.csv are shaded. Returns the plot files written.
std::vector<std::filesystem::path> write_run_plots(const std::filesystem::path& dir);

}  // namespace sailforce::host
