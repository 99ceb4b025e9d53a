#pragma once
/// \file
/// Starting another program without a shell: an argument vector, a working
/// folder and a log file, so no name, label or path from the input can ever be
/// interpreted as a command.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sailforce::io {

/// The full path of `program` found on $PATH (or as given when it contains a
/// '/'), if it is an executable regular file.
std::optional<std::filesystem::path> find_program(const std::string& program);

/// Runs argv[0] (looked up on $PATH) with arguments argv[1..] via posix_spawn
/// in folder `cwd`, standard input from /dev/null, standard output and error
/// appended to `log_file`, and waits for it. Returns its exit status (0 =
/// success), 127 if it could not be started, 128 + N if killed by signal N.
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                const std::filesystem::path& log_file);

}  // namespace sailforce::io
