// sailprop-mpi: `sailprop sweep` across MPI ranks (docs/mpi.md; the protocol: protocol.hpp).
// Every rank parses the command line, reads the sweep and loads the plugins, with a collective
// vote after each step; then rank 0 coordinates (coordinator.cpp) and the others work
// (worker.cpp).
#include "protocol.hpp"

#include <sailforce/host/registry.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>

namespace fs = std::filesystem;
using namespace sailforce::host;
using namespace sailforce::mpi;

namespace {
void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);

  CLI::App app{
      "sailprop-mpi: `sailprop sweep` across MPI ranks; rank 0 coordinates, the others run cases "
      "(launch with mpirun -np N, N >= 2; docs/mpi.md)"};
  Options opt;
  app.add_option("--plugin-dir", opt.plugin_dirs, "Directory to search for force plugins (repeatable; searched first)");
  app.add_option("--plugin", opt.plugin_files, "Load this plugin file (repeatable; before any directory)");
  app.add_option("--log-level", opt.log_level, "Log level: trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("sweep", opt.sweep, "Sweep file (TOML), readable on every node")->required();
  app.add_option("--output,-o", opt.output, "Output directory, on rank 0's node (default results/<sweep-name>/)");
  app.add_flag("--resume", opt.resume, "Complete an interrupted sweep in the same output directory");
  app.add_option("--threads,-t", opt.threads, "Case threads per worker rank (default 1: one rank per core)")
      ->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Every rank parses the same arguments, so every rank leaves here; only rank 0 speaks.
    int code = e.get_exit_code();
    if (rank == 0) code = app.exit(e);
    MPI_Finalize();
    return code;
  }

  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto log = std::make_shared<spdlog::logger>(
      rank == 0 ? std::string("sailprop-mpi") : fmt::format("sailprop-mpi[{}]", rank), sink);
  log->set_level(spdlog::level::from_str(opt.log_level));
  log->set_pattern("[%l] %n: %v");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto wall0 = std::chrono::steady_clock::now();

  // Set-up on every rank, then one collective vote: a rank that cannot read the sweep or whose
  // rank 0 refuses the directory must not leave the others waiting for messages forever.
  SweepSpec spec;
  SweepPlan plan;
  PluginRegistry reg;
  std::unique_ptr<CaseRunner> runner;
  // A collective vote after each set-up step: a rank that fails must not leave the others
  // waiting for messages forever. The lowest failing rank reports (every worker would print the
  // same model error).
  const auto all_ok = [&](const std::function<void()>& step) {
    std::string error;
    try {
      step();
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "unknown error";
    }
    int failing = error.empty() ? ranks : rank, first_failing = ranks;
    MPI_Allreduce(&failing, &first_failing, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (rank == first_failing)
      std::cerr << "sailprop-mpi: error" << (rank ? fmt::format(" (rank {})", rank) : "") << ": " << error << "\n";
    return first_failing == ranks;
  };
  const bool ready =
      all_ok([&] {
        if (ranks < 2)
          throw std::runtime_error("needs at least 2 ranks (a coordinator and a worker): mpirun -np N, N >= 2");
        spec = load_sweep(opt.sweep);
        if (opt.output.empty()) opt.output = fs::path("results") / spec.name;
        reg.load(default_search_path(opt.plugin_files, opt.plugin_dirs));
        for (const auto& e : reg.report())
          if (!e.ok() && rank == 0) log->warn("{}", e.message);
        if (rank != 0) {
          // Every model now, as the threaded sweep does before its first case: an unknown model
          // or a bad model table ends the run here, with one message, not case by case.
          runner = std::make_unique<CaseRunner>(spec, reg, log, default_data_dirs());
          runner->compose_for(expand_cases(spec));
        }
      }) &&
      // Only then the results directory, so a sweep that cannot run leaves none behind.
      all_ok([&] {
        // Locks the folder (held by `plan` until the reports are written): a second sweep into
        // it, threaded or MPI, fails here naming the folder.
        if (rank == 0) {
          plan = prepare_sweep_dir(spec, opt.output, opt.resume);
          if (plan.foreign_lines)
            log->warn("{}: {} line(s) of cases.jsonl name cases not in this sweep's grid: ignored", opt.output.string(),
                      plan.foreign_lines);
        }
      });
  int code = 2;
  if (ready) {
    try {
      if (rank == 0) {
        log->info(
            "{}: {} cases ({} LTANs x {} dates x {} laws x {} models), {} to run on {} worker rank(s) x {} "
            "thread(s), output {}",
            spec.name, plan.cases.size(), spec.ltan_h.size(), spec.start_utc.size(), spec.laws.size(),
            spec.models.size(), plan.todo.size(), ranks - 1, opt.threads, opt.output.string());
        code = coordinate(spec, plan, opt, ranks, log, wall0);
      } else {
        work(spec, *runner, opt);
        code = 0;
      }
    } catch (const std::exception& e) {
      // Mid-run there is no clean way out for the others: end the job (finished cases are in
      // cases.jsonl; rerun with --resume).
      std::cerr << "sailprop-mpi: error (rank " << rank << "): " << e.what() << "\n";
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
  }
  std::fflush(stdout);
  MPI_Finalize();
  return code;
}
