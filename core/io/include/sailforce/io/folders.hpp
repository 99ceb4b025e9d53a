#pragma once
/// \file
/// Output folders checked before any work is done, so a long computation is
/// never lost because its results cannot be written.

#include <filesystem>

namespace sailforce::io {

/// Makes sure `dir` can receive output files: creates it (and its parents) if
/// it does not exist, checks that it is a directory (a symlink to one is
/// followed), and that files can be created in it (an exclusive temporary is
/// created and removed again). Throws FileError naming the folder and the
/// reason.
void ensure_writable_dir(const std::filesystem::path& dir);

}  // namespace sailforce::io
