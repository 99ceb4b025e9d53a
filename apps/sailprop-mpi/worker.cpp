// sailprop-mpi, a worker rank (protocol.hpp): runs the cases rank 0 hands out with the threaded
// sweep's engine (CaseRunner) and sends back each case's cases.jsonl line.
#include "protocol.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace sailforce::mpi {
using namespace sailforce::host;
using nlohmann::json;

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
  std::string start_error;
  std::vector<std::thread> pool =
      start_sweep_threads(sweep_worker_count(opt.threads, cases.size()), case_thread, start_error);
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

}  // namespace sailforce::mpi
