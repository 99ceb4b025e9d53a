#pragma once
// sailprop-mpi: `sailprop sweep` across MPI ranks (docs/mpi.md).
//
// Rank 0 coordinates: it owns the results directory (fingerprint check, --resume, the durable
// cases.jsonl log, progress, reports) and hands out case indices one at a time on request, so a
// slow case (the gridded reference) never holds up a static share of the grid. Every other rank
// is a worker: it runs the cases it is given with the same engine as the threaded sweep
// (sailforce::host::CaseRunner) and sends back the JSON line that rank 0 appends to cases.jsonl.
//
// Protocol (MPI_COMM_WORLD, small messages; every rank parses the same sweep file, so a case is
// named by its index into expand_cases(spec)):
//   worker → 0, tag kTagToCoordinator, chars "<kind> <index> <body>":
//     H -1 {"threads":T,"fingerprint":...,"host":...}   hello: counts as T requests for work
//     C <i> <cases.jsonl line>                           case i finished; a request for more
//     E <i> <message>                                    case i could not run; a request for more
//     I <i>                                              case i interrupted by a signal
//   0 → worker, tag kTagWork, one int64: a case index, or -1: no more work for that request.
// A worker ends after one -1 per thread; rank 0 ends when every worker has said hello and every
// request has been answered with -1.
//
// This header holds what the three parts share: the tags, the options and the message helpers.
// main.cpp sets up every rank; coordinator.cpp is rank 0; worker.cpp the other ranks.
#include <sailforce/host/sweep.hpp>

#include <mpi.h>
#include <spdlog/logger.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sailforce::mpi {

constexpr int kTagToCoordinator = 1;
constexpr int kTagWork = 2;
constexpr std::int64_t kNoMoreWork = -1;
// Idle ranks poll instead of blocking in MPI_Recv: Open MPI's blocking receive spins a core,
// which on an oversubscribed node (the coordinator shares one with workers) steals it from the
// propagations. A case takes seconds, so a few milliseconds of reply latency cost nothing.
constexpr auto kPollInterval = std::chrono::milliseconds(2);

/// Set by SIGINT and SIGTERM: rank 0 hands out no more cases, workers stop their runs.
inline std::atomic<bool> g_stop{false};

struct Options {
  std::vector<std::filesystem::path> plugin_files, plugin_dirs;
  std::string log_level = "info";
  std::filesystem::path sweep, output;
  bool resume = false;
  int threads = 1;
};

inline void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

inline std::string recv_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

inline void send_index(std::int64_t i, int dest) { MPI_Send(&i, 1, MPI_INT64_T, dest, kTagWork, MPI_COMM_WORLD); }

inline std::string host_name() {
  char buf[256] = {};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

/// Rank 0: hands out the cases of `plan`, records what comes back, writes the reports; returns
/// the exit status of `sailprop sweep`.
int coordinate(const host::SweepSpec& spec, const host::SweepPlan& plan, const Options& opt, int ranks,
               const std::shared_ptr<spdlog::logger>& log, std::chrono::steady_clock::time_point wall0);

/// Any other rank: runs the cases rank 0 sends on opt.threads threads until told there are no more.
void work(const host::SweepSpec& spec, host::CaseRunner& runner, const Options& opt);

}  // namespace sailforce::mpi
