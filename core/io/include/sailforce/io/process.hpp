#pragma once
/// \file
/// Starting another program without a shell: an argument vector, a working
/// folder and file descriptors for its standard streams, so no name, label or
/// path from the input can ever be interpreted as a command.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sailforce::io {

/// The full path of `program` found on $PATH (or as given when it contains a
/// '/'), if it is an executable regular file.
std::optional<std::filesystem::path> find_program(const std::string& program);

/// Where a started program runs and what its standard streams are. A stream
/// given as -1 is /dev/null; the descriptors stay the caller's to close.
struct SpawnSpec {
  std::filesystem::path cwd;  ///< empty: this process's working folder
  int stdin_fd = -1;
  int stdout_fd = -1;
  int stderr_fd = -1;
  /// "NAME=value" entries; nullopt: this process's environment.
  std::optional<std::vector<std::string>> env{};
};

/// Starts argv[0] (looked up on $PATH of this process) with arguments argv[1..]
/// via posix_spawn as `spec` says, without waiting. Returns its process id, or
/// nullopt if it could not be started.
std::optional<pid_t> spawn_program(const std::vector<std::string>& argv, const SpawnSpec& spec);

/// Waits for a process started by spawn_program (retrying on EINTR). Returns
/// its exit status, 128 + N if killed by signal N, 127 if it cannot be waited for.
int wait_program(pid_t pid);

/// Runs argv as spawn_program does in folder `cwd`, standard input from
/// /dev/null, standard output and error appended to `log_file` (relative to
/// this process's working folder), and waits for it. Returns what wait_program
/// does, or 127 if it could not be started.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                const std::filesystem::path& log_file);

}  // namespace sailforce::io
