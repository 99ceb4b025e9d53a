#include <sailforce/io/files.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace sailforce::io {
namespace fs = std::filesystem;

namespace {

std::string errno_text(int e) { return std::strerror(e); }

[[noreturn]] void fail(const fs::path& p, std::string_view what, const std::string& why) {
  throw FileError(p, what, why);
}

}  // namespace

const char* file_kind(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

FileError::FileError(const fs::path& path, std::string_view what, const std::string& reason)
    : std::runtime_error(std::string(what) + " " + path.string() + ": " + reason), path_(path), reason_(reason) {}

InputFile::InputFile(const fs::path& path, std::string_view what) : path_(path), what_(what) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer
  // forever.
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) {
    const int e = errno;
    fail(path_, what_, e == ENOENT ? "no such file" : "cannot open: " + errno_text(e));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    const mode_t m = st.st_mode;
    ::close(fd_);
    fd_ = -1;
    fail(path_, what_, std::string("not a regular file (it is ") + file_kind(m) + ")");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
  // Back to blocking reads: a regular file never blocks, but some filesystems
  // dislike O_NONBLOCK.
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) (void)::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::read_some(void* buf, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd_, buf, n);
    if (got >= 0) return static_cast<std::size_t>(got);
    if (errno == EINTR) continue;
    fail(path_, what_, "read failed: " + errno_text(errno));
  }
}

std::string InputFile::read_all(std::size_t max_bytes) {
  auto too_big = [&](std::uint64_t n) {
    fail(path_, what_,
         "file too large (" + std::to_string(n) + " bytes; the limit is " + std::to_string(max_bytes) + " bytes)");
  };
  if (size_ > max_bytes) too_big(size_);
  std::string out;
  out.resize(static_cast<std::size_t>(size_));
  std::size_t have = 0;
  for (;;) {
    if (have == out.size()) {
      if (out.size() >= max_bytes + 1) too_big(out.size());
      out.resize(std::min<std::size_t>(max_bytes + 1, std::max<std::size_t>(4096, out.size() * 2)));
    }
    const std::size_t got = read_some(out.data() + have, out.size() - have);
    if (got == 0) break;
    have += got;
    if (have > max_bytes) too_big(have);
  }
  out.resize(have);
  return out;
}

std::string read_regular_file(const fs::path& path, std::size_t max_bytes, std::string_view what) {
  InputFile f(path, what);
  return f.read_all(max_bytes);
}

AtomicFile::AtomicFile(fs::path file) : file_(std::move(file)) {
  const fs::path dir = file_.has_parent_path() ? file_.parent_path() : fs::path(".");
  std::string hidden = ".";  // appended: GCC 12 warns falsely (-Wrestrict) on "." + string&&
  hidden += file_.filename().string();
  hidden += ".XXXXXX";
  temporary_ = (dir / hidden).string();
  // mkstemp creates the file with O_CREAT|O_EXCL: a link planted under any name
  // cannot be followed, and two writers never share a temporary.
  fd_ = ::mkostemp(temporary_.data(), O_CLOEXEC);
  if (fd_ < 0) fail(file_, "output", "cannot create a temporary in " + dir.string() + ": " + errno_text(errno));
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temporary_.c_str());
  fd_ = -1;
}

void AtomicFile::abandon(const std::string& why) {
  discard();
  failure_ = why;
  fail(file_, "output", why);
}

void AtomicFile::check_usable(const char* call) const {
  // A failed file reports its first failure again: the caller that went on (a run's end after
  // an output failed mid-run) gets the reason, not a complaint about the order of calls.
  if (!failure_.empty()) fail(file_, "output", failure_);
  if (fd_ < 0) throw std::logic_error(std::string("AtomicFile::") + call + " after commit: " + file_.string());
}

void AtomicFile::append(std::string_view bytes) {
  check_usable("append");
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write failed: " + errno_text(errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  size_ += bytes.size();
}

void AtomicFile::overwrite(std::uint64_t offset, std::string_view bytes) {
  check_usable("overwrite");
  if (offset > size_ || bytes.size() > size_ - offset)
    throw std::out_of_range("AtomicFile::overwrite past the text written: " + file_.string());
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  auto at = static_cast<off_t>(offset);
  while (left > 0) {
    const ssize_t n = ::pwrite(fd_, p, left, at);
    if (n < 0) {
      if (errno == EINTR) continue;
      abandon("write failed: " + errno_text(errno));
    }
    p += n;
    at += n;
    left -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  check_usable("commit");
  if (::fchmod(fd_, 0644) != 0) abandon("cannot set permissions: " + errno_text(errno));
  if (::fsync(fd_) != 0) abandon("write failed: " + errno_text(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(temporary_.c_str());
    failure_ = "write failed: " + errno_text(e);
    fail(file_, "output", failure_);
  }
  if (::rename(temporary_.c_str(), file_.c_str()) != 0) {
    const int e = errno;
    ::unlink(temporary_.c_str());
    failure_ = "cannot rename the temporary into place: " + errno_text(e);
    fail(file_, "output", failure_);
  }
}

void write_file_atomic(const fs::path& file, std::string_view bytes) {
  AtomicFile f(file);
  f.append(bytes);
  f.commit();
}

void remove_if_exists(const fs::path& file) {
  if (::unlink(file.c_str()) == 0 || errno == ENOENT) return;
  fail(file, "output", "cannot remove the previous file: " + errno_text(errno));
}

void remove_stale_temporaries(const fs::path& dir, const std::vector<std::string>& names) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    for (const std::string& name : names) {
      const std::size_t stem = 1 + name.size() + 1;  // ".<name>."
      if (entry.size() != stem + 6 || entry[0] != '.' || entry.compare(1, name.size(), name) != 0 ||
          entry[stem - 1] != '.')
        continue;
      const bool random_suffix = std::all_of(entry.begin() + static_cast<std::ptrdiff_t>(stem), entry.end(),
                                             [](unsigned char c) { return std::isalnum(c) != 0; });
      const fs::file_status st = it->symlink_status(ec);
      if (random_suffix && !ec && (fs::is_regular_file(st) || fs::is_symlink(st))) remove_if_exists(it->path());
    }
  }
}

DirLock::DirLock(const fs::path& dir) {
  const fs::path lock = dir / ".lock";
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(lock, "lock file", "cannot open: " + errno_text(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    if (e == EWOULDBLOCK)
      throw FileError("output folder " + dir.string() + " is in use by another process (a sweep running there holds " +
                      lock.string() + ")");
    fail(lock, "lock file", "cannot lock: " + errno_text(e));
  }
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace sailforce::io
