#include <sailforce/io/process.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string_view>

extern char** environ;

namespace sailforce::io {
namespace fs = std::filesystem;

namespace {
bool executable_file(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

std::optional<fs::path> find_program(const std::string& program) {
  if (program.empty()) return std::nullopt;
  if (program.find('/') != std::string::npos) {
    if (executable_file(program)) return fs::path(program);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const auto colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / program;
    if (executable_file(candidate)) return candidate;
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

namespace {
// Opens /dev/null for the streams the spec leaves unset, so that the child
// never inherits ours.
void add_stream(posix_spawn_file_actions_t& fa, int fd, int target, int null_flags) {
  if (fd < 0)
    posix_spawn_file_actions_addopen(&fa, target, "/dev/null", null_flags, 0);
  else
    posix_spawn_file_actions_adddup2(&fa, fd, target);
}
}  // namespace

std::optional<pid_t> spawn_program(const std::vector<std::string>& argv, const SpawnSpec& spec) {
  if (argv.empty()) return std::nullopt;
  const auto exe = find_program(argv[0]);
  if (!exe) return std::nullopt;
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<char*> env;
  if (spec.env) {
    env.reserve(spec.env->size() + 1);
    for (const auto& e : *spec.env) env.push_back(const_cast<char*>(e.c_str()));
    env.push_back(nullptr);
  }

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  add_stream(fa, spec.stdin_fd, 0, O_RDONLY);
  add_stream(fa, spec.stdout_fd, 1, O_WRONLY);
  add_stream(fa, spec.stderr_fd, 2, O_WRONLY);
  if (!spec.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, spec.cwd.c_str());

  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, exe->c_str(), &fa, nullptr, args.data(), spec.env ? env.data() : environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return std::nullopt;
  return pid;
}

int wait_program(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

int run_program(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& log_file) {
  // O_CLOEXEC: the child gets the log only as its stdout and stderr.
  const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (log < 0) return 127;
  const auto pid = spawn_program(argv, {.cwd = cwd, .stdout_fd = log, .stderr_fd = log});
  ::close(log);
  return pid ? wait_program(*pid) : 127;
}

}  // namespace sailforce::io
