#pragma once
// Runs a piece of a test in a forked child, so that a hang, a crash or running
// out of memory (the failures the hostile-input tests guard against) fails the
// test with a clear outcome instead of killing or blocking the whole test
// binary. The child may be given an alarm and resource limits (address space,
// file size) and reports a message back through a pipe.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>
#include <string>

#include "sanitizers.hpp"

namespace sailforce::test {

struct ChildLimits {
  unsigned alarm_s = 20;           ///< SIGALRM after this long (0: none)
  rlim_t address_space_bytes = 0;  ///< RLIMIT_AS (0: unchanged)
  rlim_t file_size_bytes = 0;      ///< RLIMIT_FSIZE (0: unchanged); SIGXFSZ is then ignored
};

struct ChildOutcome {
  int exit_code = -1;   ///< exit status, or -1 if killed by a signal
  int signal = 0;       ///< the signal that killed it (SIGALRM: it hung), or 0
  std::string message;  ///< what the child's body returned
  bool ok() const { return exit_code == 0; }
  std::string describe() const {
    return signal ? "child killed by signal " + std::to_string(signal) + (signal == SIGALRM ? " (hung)" : "")
                  : "child exit " + std::to_string(exit_code) + ": " + message;
  }
};

/// Runs body() in a child under `limits`; the child exits 0 with body's string
/// as message, or 1 with the what() of an exception that escaped it.
inline ChildOutcome run_in_child(const std::function<std::string()>& body, ChildLimits limits = {}) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    if (limits.alarm_s) ::alarm(limits.alarm_s);
    if (limits.address_space_bytes && !kAddressSanitizer) {
      const rlimit r{limits.address_space_bytes, limits.address_space_bytes};
      ::setrlimit(RLIMIT_AS, &r);
    }
    if (limits.file_size_bytes) {
      ::signal(SIGXFSZ,
               SIG_IGN);  // a write past the limit then fails with EFBIG
      const rlimit r{limits.file_size_bytes, limits.file_size_bytes};
      ::setrlimit(RLIMIT_FSIZE, &r);
    }
    int code = 0;
    std::string msg;
    try {
      msg = body();
    } catch (const std::exception& e) {
      msg = e.what();
      code = 1;
    } catch (...) {
      msg = "non-std exception";
      code = 1;
    }
    for (std::size_t done = 0; done < msg.size();) {
      const ssize_t n = ::write(fds[1], msg.data() + done, msg.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    ::_exit(code);  // no destructors or gtest teardown in the child
  }
  ::close(fds[1]);
  ChildOutcome out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.message.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) out.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) out.signal = WTERMSIG(status);
  return out;
}

}  // namespace sailforce::test
