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

// An AtomicFile's temporary is ".<name>" and this (mkstemp fills the X): distinctive, so that
// the removal of a killed run's temporaries never takes a user's ".<name>.backup".
constexpr const char* kTemporarySuffix = ".sailforce-XXXXXX";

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
  // Absolute from here on: a change of the working folder during a long write (another thread
  // of the process) must not move where the file is renamed to or removed from.
  std::error_code ec;
  target_ = fs::absolute(file_, ec);
  if (ec) fail(file_, "output", "cannot make the path absolute: " + ec.message());
  temporary_ = (target_.parent_path() / (std::string(".") + file_.filename().string() + kTemporarySuffix)).string();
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

void AtomicFile::write_at(std::uint64_t offset, std::string_view bytes) {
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

void AtomicFile::append(std::string_view bytes) {
  check_usable("append");
  write_at(size_, bytes);
  size_ += bytes.size();
}

void AtomicFile::overwrite(std::uint64_t offset, std::string_view bytes) {
  check_usable("overwrite");
  if (offset > size_ || bytes.size() > size_ - offset)
    throw std::out_of_range("AtomicFile::overwrite past the text written: " + file_.string());
  write_at(offset, bytes);
}

void AtomicFile::commit() {
  check_usable("commit");
  if (::fchmod(fd_, 0644) != 0) abandon("cannot set permissions: " + errno_text(errno));
  if (::fsync(fd_) != 0) abandon("write failed: " + errno_text(errno));
  const int fd = fd_;
  fd_ = -1;  // closed below whatever happens: a failure from here on only removes the temporary
  const auto give_up = [&](const std::string& why) {
    ::unlink(temporary_.c_str());
    failure_ = why;
    fail(file_, "output", why);
  };
  if (::close(fd) != 0) give_up("write failed: " + errno_text(errno));
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    give_up("cannot rename the temporary into place: " + errno_text(errno));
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

void remove_stale_temporaries(const fs::path& folder, const std::vector<std::string>& names) {
  const fs::path dir = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  // ".<name>.sailforce-" and mkstemp's six letters or digits
  const std::string_view mark(kTemporarySuffix, std::strlen(kTemporarySuffix) - 6);
  fs::directory_iterator it(dir, ec);
  for (const fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    const std::string entry = it->path().filename().string();
    for (const std::string& name : names) {
      const std::size_t stem = 1 + name.size() + mark.size();
      if (entry.size() != stem + 6 || entry[0] != '.' || entry.compare(1, name.size(), name) != 0 ||
          entry.compare(1 + name.size(), mark.size(), mark) != 0)
        continue;
      const bool random_suffix = std::all_of(entry.begin() + static_cast<std::ptrdiff_t>(stem), entry.end(),
                                             [](unsigned char c) { return std::isalnum(c) != 0; });
      const fs::file_status st = it->symlink_status(ec);
      if (random_suffix && !ec && (fs::is_regular_file(st) || fs::is_symlink(st))) remove_if_exists(it->path());
      ec.clear();
    }
  }
  if (ec) fail(dir, "output folder", "cannot list it: " + ec.message());
}

DirLock::DirLock(const fs::path& dir, bool remove_when_released)
    : lock_((dir.empty() ? fs::path(".") : dir) / ".lock"), remove_(remove_when_released) {
  // A holder that removes the file unlinks it before it unlocks: a process that opened the old
  // file and locked it after that holds a lock on a file no longer in the folder, so it checks
  // that the name still refers to what it locked, and tries again if not.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0) fail(lock_, "lock file", "cannot open: " + errno_text(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd_);
      fd_ = -1;
      if (e == EWOULDBLOCK)
        throw FileError("output folder " + lock_.parent_path().string() +
                        " is in use by another run or sweep (it holds " + lock_.string() + ")");
      fail(lock_, "lock file", "cannot lock: " + errno_text(e));
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd_, &held) == 0 && ::lstat(lock_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return;
    ::close(fd_);
    fd_ = -1;
  }
  fail(lock_, "lock file", "removed and created again by other processes 100 times in a row");
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  if (remove_) ::unlink(lock_.c_str());  // before the unlock (see the constructor)
  ::close(fd_);                          // closing releases the flock
}

}  // namespace sailforce::io
