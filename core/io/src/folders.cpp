#include <sailforce/io/files.hpp>
#include <sailforce/io/folders.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace sailforce::io {
namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const fs::path& dir, const std::string& why) {
  throw FileError("output folder " + dir.string() + ": " + why);
}
}  // namespace

void ensure_writable_dir(const fs::path& dir) {
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  struct stat st {};
  if (::stat(d.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) fail(d, "exists and is not a directory");
  } else if (errno == ENOENT) {
    std::error_code ec;
    fs::create_directories(d, ec);
    if (ec) fail(d, "cannot be created: " + ec.message());
  } else {
    fail(d, std::string("cannot be examined: ") + std::strerror(errno));
  }
  // Permissions alone do not tell (read-only mounts, ACLs, root): try it. The
  // probe is created exclusively (mkstemp), so no planted link is followed.
  std::string probe = (d / ".write-test.XXXXXX").string();
  const int fd = ::mkostemp(probe.data(), O_CLOEXEC);
  if (fd < 0) fail(d, std::string("is not writable: ") + std::strerror(errno));
  ::close(fd);
  if (::unlink(probe.c_str()) != 0) fail(d, "cannot remove the probe file " + probe + ": " + std::strerror(errno));
}

}  // namespace sailforce::io
