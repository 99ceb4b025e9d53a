// sailprop-mpi, rank 0 (protocol.hpp): hands out case indices one at a time on request, appends
// what comes back to the durable cases.jsonl, and writes the reports as `sailprop sweep` does.
#include "protocol.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <thread>

namespace sailforce::mpi {
using namespace sailforce::host;
using nlohmann::json;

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

}  // namespace sailforce::mpi
