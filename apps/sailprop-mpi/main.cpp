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
#include <sailforce/host/registry.hpp>
#include <sailforce/host/sweep.hpp>

#include <fmt/format.h>
#include <mpi.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace sailforce::host;
using nlohmann::json;

namespace {

constexpr int kTagToCoordinator = 1;
constexpr int kTagWork = 2;
constexpr std::int64_t kNoMoreWork = -1;
// Idle ranks poll instead of blocking in MPI_Recv: Open MPI's blocking receive spins a core,
// which on an oversubscribed node (the coordinator shares one with workers) steals it from the
// propagations. A case takes seconds, so a few milliseconds of reply latency cost nothing.
constexpr auto kPollInterval = std::chrono::milliseconds(2);

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }

struct Options {
  std::vector<fs::path> plugin_files, plugin_dirs;
  std::string log_level = "info";
  fs::path sweep, output;
  bool resume = false;
  int threads = 1;
};

void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string recv_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

void send_index(std::int64_t i, int dest) { MPI_Send(&i, 1, MPI_INT64_T, dest, kTagWork, MPI_COMM_WORLD); }

std::string host_name() {
  char buf[256] = {};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

// ---------------------------------------------------------------------------------------------

int coordinate(const SweepSpec& spec, const SweepPlan& plan, const Options& opt, int ranks,
               const std::shared_ptr<spdlog::logger>& log, std::chrono::steady_clock::time_point wall0) {
  const std::string fingerprint = spec_fingerprint(spec);
  SweepRecorder recorder(opt.output, plan, true);
  std::size_t next = 0;  // into plan.todo
  int hellos = 0;
  std::size_t handed_out = 0;                         // cases given and not yet reported back
  std::map<int, std::vector<std::size_t>> in_flight;  // rank → case indices it holds
  bool stopping = false;
  std::string fatal;

  const auto answer = [&](int rank) {
    if (g_stop.load()) stopping = true;
    if (!stopping && fatal.empty() && next < plan.todo.size()) {
      const std::size_t i = plan.todo[next++];
      in_flight[rank].push_back(i);
      ++handed_out;
      send_index(static_cast<std::int64_t>(i), rank);
    } else {
      send_index(kNoMoreWork, rank);
    }
  };
  // Takes case i off rank's list; false when rank was not given it (a confused worker).
  const auto settle = [&](int rank, long long i) {
    auto& v = in_flight[rank];
    for (auto it = v.begin(); it != v.end(); ++it)
      if (static_cast<long long>(*it) == i) {
        v.erase(it);
        --handed_out;
        return true;
      }
    return false;
  };

  // Every message is answered at once, so the run is over when every worker has said hello and
  // every case handed out has come back.
  while (hellos < ranks - 1 || handed_out > 0) {
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagToCoordinator, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(kPollInterval);
      continue;
    }
    const int src = st.MPI_SOURCE;
    const std::string msg = recv_text(st);
    // "<kind> <index> <body>"
    const char kind = msg.empty() ? '?' : msg[0];
    const std::size_t sp1 = msg.find(' '), sp2 = msg.find(' ', sp1 == std::string::npos ? msg.size() : sp1 + 1);
    long long index = -1;
    try {
      index = std::stoll(msg.substr(sp1 + 1, sp2 - sp1 - 1));
    } catch (const std::exception&) {
    }
    const std::string body = sp2 == std::string::npos ? "" : msg.substr(sp2 + 1);
    int replies = 1;
    if (kind == 'H') {
      ++hellos;
      json h;
      try {
        h = json::parse(body);
      } catch (const std::exception&) {
      }
      replies = std::max(1, h.value("threads", 1));
      log->debug("rank {} on {}: {} thread(s)", src, h.value("host", "?"), replies);
      if (h.value("fingerprint", "") != fingerprint && fatal.empty())
        fatal = fmt::format(
            "rank {} on {} read a different sweep definition (the sweep file or its base scenario "
            "differ between nodes)",
            src, h.value("host", "?"));
    } else if (!settle(src, index)) {
      if (fatal.empty()) fatal = fmt::format("rank {} reported case {} it was not given: {}", src, index, msg);
    } else if (kind == 'C') {
      try {
        const CaseResult r = recorder.record(body);
        if (r.c.id != plan.cases[static_cast<std::size_t>(index)].id && fatal.empty())
          fatal = fmt::format("rank {} returned case '{}' for '{}'", src, r.c.id, plan.cases[index].id);
      } catch (const std::exception& e) {
        if (fatal.empty()) fatal = fmt::format("rank {}: unreadable result for case {}: {}", src, index, e.what());
      }
    } else if (kind == 'E') {
      recorder.failed(plan.cases[static_cast<std::size_t>(index)].id, body);
    } else if (kind == 'I') {
      stopping = true;  // the workers were signalled (mpirun forwards SIGTERM): wind down
    } else if (fatal.empty()) {
      fatal = fmt::format("rank {} sent an unknown message: {}", src, msg.substr(0, 80));
    }
    for (int k = 0; k < replies; ++k) answer(src);
  }

  if (!fatal.empty()) {
    log->error("{}", fatal);
    return 2;
  }
  SweepOutcome o;
  o.total = plan.cases.size();
  o.done_before = plan.done_before;
  o.done_now = recorder.done_now();
  o.failed = recorder.failures();
  o.errors = recorder.errors();
  o.interrupted = stopping && plan.done_before + recorder.done_now() < plan.cases.size();
  if (const std::string e = recorder.first_error(); !e.empty()) log->error("first failed case: {}", e);
  o.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return finish_sweep(spec, opt.output, o, stdout);
}

// ---------------------------------------------------------------------------------------------

/// Only the main thread talks MPI (MPI_THREAD_FUNNELED); the case threads hand their messages
/// over through an outbox.
void work(const SweepSpec& spec, CaseRunner& runner, const Options& opt) {
  const std::vector<SweepCase> cases = expand_cases(spec);
  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::int64_t> queue;
  std::vector<std::string> outbox;

  const auto case_thread = [&] {
    while (true) {
      std::int64_t i;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return !queue.empty(); });
        i = queue.front();
        queue.pop_front();
      }
      if (i == kNoMoreWork) return;
      std::string msg;
      if (i < 0 || static_cast<std::size_t>(i) >= cases.size()) {
        msg = fmt::format("E {} case index {} out of range", i, i);
      } else {
        const SweepCase& c = cases[static_cast<std::size_t>(i)];
        try {
          const std::optional<CaseResult> r = runner.run(c, &g_stop);
          msg = r ? fmt::format("C {} {}", i, case_json_line(*r)) : fmt::format("I {}", i);
        } catch (const std::exception& e) {
          msg = fmt::format("E {} {}: {}", i, c.id, e.what());
        }
      }
      std::lock_guard<std::mutex> lock(mu);
      outbox.push_back(std::move(msg));
    }
  };

  // The same bound as the threaded sweep (sweep_worker_count): at most the cases, 4 per core,
  // 256; a thread that cannot be started is not announced, so the coordinator never waits on it.
  std::vector<std::thread> pool;
  const unsigned wanted = sweep_worker_count(opt.threads, cases.size());
  std::string start_error;
  for (unsigned k = 0; k < wanted; ++k) {
    try {
      pool.emplace_back(case_thread);
    } catch (const std::system_error& e) {
      start_error = e.what();
      break;
    }
  }
  if (pool.empty()) throw std::runtime_error("cannot start a case thread: " + start_error);
  const int threads = static_cast<int>(pool.size());
  send_text(
      fmt::format("H -1 {}",
                  json{{"threads", threads}, {"fingerprint", spec_fingerprint(spec)}, {"host", host_name()}}.dump()),
      0, kTagToCoordinator);
  int ended = 0;
  while (ended < threads) {
    bool busy = false;
    std::vector<std::string> out;
    {
      std::lock_guard<std::mutex> lock(mu);
      out.swap(outbox);
    }
    for (const auto& m : out) send_text(m, 0, kTagToCoordinator);
    busy = !out.empty();
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(0, kTagWork, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      std::int64_t i = kNoMoreWork;
      MPI_Recv(&i, 1, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (i == kNoMoreWork) ++ended;
      {
        std::lock_guard<std::mutex> lock(mu);
        queue.push_back(i);
      }
      cv.notify_one();
      busy = true;
    }
    if (!busy) std::this_thread::sleep_for(kPollInterval);
  }
  for (auto& t : pool) t.join();
}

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
