#pragma once
// Runs a program for a test the way a user would, but without a shell: an argument vector (so
// hostile names reach it unchanged), its standard output and error captured apart, and optionally
// a working folder, environment changes, standard input, a time limit and a signal sent once the
// program has said something on stderr (to interrupt it at a known point). The process is started
// by sailforce::io::spawn_program, the product's own way of starting programs.
#include <sailforce/io/process.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace sailforce::test {

struct RunOptions {
  std::filesystem::path cwd;  ///< empty: the test's working folder
  /// Changes to the test's environment: {name, value} sets, {name, nullopt} removes.
  std::vector<std::pair<std::string, std::optional<std::string>>> env{};
  std::optional<std::string> stdin_text{};  ///< nullopt: standard input from /dev/null
  double timeout_s = 300.0;                 ///< then SIGKILL, and timed_out is set
  /// Sends `signal` `delay_s` after stderr first contains `when_stderr_has`.
  struct Interrupt {
    std::string when_stderr_has;
    int signal = SIGTERM;
    double delay_s = 0.0;
  };
  std::optional<Interrupt> interrupt{};
};

struct ProgramResult {
  int exit_code = -1;      ///< exit status, or -1 if it did not exit (killed, not started: see err)
  int signal = 0;          ///< the signal that killed it, or 0
  bool timed_out = false;  ///< killed for running past RunOptions::timeout_s
  std::string out, err;    ///< what it wrote to standard output and standard error
  bool signalled() const { return signal != 0; }
  std::string all() const { return out + err; }
};

namespace detail {
inline std::vector<std::string> child_environment(const RunOptions& options) {
  std::vector<std::string> env;
  for (char** p = environ; *p; ++p) {
    const std::string entry = *p;
    bool changed = false;
    for (const auto& [name, value] : options.env) changed |= entry.rfind(name + "=", 0) == 0;
    if (!changed) env.push_back(entry);
  }
  for (const auto& [name, value] : options.env)
    if (value) env.push_back(name + "=" + *value);
  return env;
}
}  // namespace detail

/// Runs argv (argv[0] a path, or a name on this process's $PATH) and waits for it.
inline ProgramResult run_program(const std::vector<std::string>& argv, const RunOptions& options = {}) {
  using Clock = std::chrono::steady_clock;
  ProgramResult result;
  int out[2], err[2], in[2] = {-1, -1};
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0 ||
      (options.stdin_text && ::pipe2(in, O_CLOEXEC) != 0)) {
    result.err = std::string("run_program: pipe: ") + std::strerror(errno);
    return result;
  }
  io::SpawnSpec spec{.cwd = options.cwd, .stdin_fd = in[0], .stdout_fd = out[1], .stderr_fd = err[1]};
  if (!options.env.empty()) spec.env = detail::child_environment(options);
  const auto pid = io::spawn_program(argv, spec);
  for (const int fd : {out[1], err[1], in[0]})
    if (fd >= 0) ::close(fd);
  if (!pid) {
    for (const int fd : {out[0], err[0], in[1]})
      if (fd >= 0) ::close(fd);
    result.err = "run_program: cannot start " + (argv.empty() ? std::string("(nothing)") : argv[0]);
    return result;
  }

  // Read both pipes (and feed stdin) until the program closes its ends, so that neither can fill
  // up and block it; watch the clock for the time limit and the interrupt.
  const auto start = Clock::now();
  std::optional<Clock::time_point> interrupt_at;
  bool interrupted = false;
  std::size_t fed = 0;
  int out_fd = out[0], err_fd = err[0], in_fd = in[1];
  if (in_fd >= 0) ::fcntl(in_fd, F_SETFL, O_NONBLOCK);
  while (out_fd >= 0 || err_fd >= 0) {
    pollfd fds[3];
    nfds_t n = 0;
    if (out_fd >= 0) fds[n++] = {out_fd, POLLIN, 0};
    if (err_fd >= 0) fds[n++] = {err_fd, POLLIN, 0};
    if (in_fd >= 0) fds[n++] = {in_fd, POLLOUT, 0};
    if (::poll(fds, n, 50) < 0 && errno != EINTR) break;
    for (nfds_t k = 0; k < n; ++k) {
      if (!fds[k].revents) continue;
      int& fd = fds[k].fd == out_fd ? out_fd : fds[k].fd == err_fd ? err_fd : in_fd;
      if (fd == in_fd) {
        const std::string& text = *options.stdin_text;
        const ssize_t w = fed < text.size() ? ::write(fd, text.data() + fed, text.size() - fed) : 0;
        if (w > 0) fed += static_cast<std::size_t>(w);
        if (w <= 0 || fed == text.size()) {
          ::close(fd);
          fd = -1;
        }
        continue;
      }
      char buf[65536];
      const ssize_t r = ::read(fd, buf, sizeof buf);
      if (r > 0) {
        (fd == out_fd ? result.out : result.err).append(buf, static_cast<std::size_t>(r));
      } else if (r == 0 || errno != EINTR) {
        ::close(fd);
        fd = -1;
      }
    }
    const auto now = Clock::now();
    if (options.interrupt && !interrupt_at && result.err.find(options.interrupt->when_stderr_has) != std::string::npos)
      interrupt_at =
          now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.interrupt->delay_s));
    if (interrupt_at && !interrupted && now >= *interrupt_at) {
      ::kill(*pid, options.interrupt->signal);
      interrupted = true;
    }
    if (!result.timed_out && now - start > std::chrono::duration<double>(options.timeout_s)) {
      ::kill(*pid, SIGKILL);
      result.timed_out = true;
    }
  }
  for (const int fd : {out_fd, err_fd, in_fd})
    if (fd >= 0) ::close(fd);
  // Its streams are closed; the time limit still holds for the exit itself.
  int status = 0;
  for (pid_t done = 0; done == 0;) {
    done = ::waitpid(*pid, &status, WNOHANG);
    if (done < 0 && errno == EINTR) done = 0;
    if (done < 0) return result;
    if (done == 0) {
      if (!result.timed_out && Clock::now() - start > std::chrono::duration<double>(options.timeout_s)) {
        ::kill(*pid, SIGKILL);
        result.timed_out = true;
      }
      ::usleep(10000);
    }
  }
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace sailforce::test
