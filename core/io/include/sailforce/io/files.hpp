#pragma once
/// \file
/// Reading and writing files a user names, treating each one as hostile: inputs
/// must be regular files of bounded size (a FIFO, a device or a directory is
/// refused without blocking), outputs are written to an exclusively created
/// temporary in the target folder and renamed, so a planted symlink is never
/// followed and a failed write never destroys the previous file.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::io {

/// A file that cannot be read or written; what() names the file and the reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  /// what() is "<what> <path>: <reason>"; path() and reason() give the parts,
  /// so that a caller can put them into its own message format (e.g.
  /// "FILE:LINE: key: reason").
  FileError(const std::filesystem::path& path, std::string_view what, const std::string& reason);
  /// The file concerned (empty when built from a message only).
  const std::filesystem::path& path() const { return path_; }
  /// Why it failed, without the file name ("no such file", "not a regular
  /// file (it is a FIFO)", ...); what() when built from a message.
  std::string reason() const { return reason_.empty() ? what() : reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

/// What a file of stat mode `mode` is, for "not a regular file (...)" messages:
/// "a directory", "a FIFO", "a character device", ...
const char* file_kind(mode_t mode);

/// Size limits for text inputs (scenario, sweep, table files). Generous for any
/// real file and small enough that /dev/zero or a mistaken multi-gigabyte file
/// cannot exhaust memory.
inline constexpr std::size_t kMaxTextFileBytes = 16u << 20;  // 16 MiB

/// An input file opened without blocking (O_NONBLOCK, so a FIFO cannot hang the
/// open) and checked to be a regular file. Closes on destruction.
class InputFile {
 public:
  /// Opens `path` (symlinks to regular files are followed). Throws FileError
  /// naming `what` (e.g. "scenario") and the path if it does not exist, is not
  /// a regular file, or cannot be opened.
  InputFile(const std::filesystem::path& path, std::string_view what);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  int fd() const { return fd_; }
  std::uint64_t size_bytes() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

  /// Reads up to n bytes at the current position; returns the count (0 at end).
  /// Throws on error.
  std::size_t read_some(void* buf, std::size_t n);
  /// Reads the whole file, refusing files larger than max_bytes (checked before
  /// and while reading, so a file that grows is refused too).
  std::string read_all(std::size_t max_bytes);

 private:
  std::filesystem::path path_;
  std::string what_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

/// Reads a whole regular file of at most max_bytes (see InputFile).
std::string read_regular_file(const std::filesystem::path& path, std::size_t max_bytes, std::string_view what);

/// Writes `bytes` to `file` atomically: a temporary created exclusively
/// (mkstemp: O_EXCL, never following a link) in the same folder, written,
/// flushed to disk, then renamed over `file`. On any failure (full disk, ...)
/// the temporary is removed, `file` is left as it was, and a FileError names
/// the file and the reason.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes);

/// A file written in pieces and put in place at once, as write_file_atomic does for one
/// string: the text goes to an exclusive temporary beside `file` as it is made (a long run's
/// output never whole in memory), commit() flushes it to disk and renames it over `file`. An
/// object destroyed uncommitted (an error, a stop) removes its temporary and leaves `file` as
/// it was. Every failure throws a FileError naming `file` and the reason, and so does any call
/// after one (the same reason).
class AtomicFile {
 public:
  /// Creates the temporary `.<name>.sailforce-XXXXXX` in file's folder.
  explicit AtomicFile(std::filesystem::path file);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  void append(std::string_view bytes);
  /// Replaces bytes already appended, [offset, offset + bytes.size()), which must lie within
  /// what was appended (std::out_of_range otherwise).
  void overwrite(std::uint64_t offset, std::string_view bytes);
  std::uint64_t size_bytes() const { return size_; }
  /// Sets mode 0644, flushes to disk and renames into place; after it the object is inert.
  void commit();

 private:
  [[noreturn]] void abandon(const std::string& why);
  void check_usable(const char* call) const;
  void write_at(std::uint64_t offset, std::string_view bytes);
  void discard() noexcept;
  std::filesystem::path file_;    ///< as given, for messages
  std::filesystem::path target_;  ///< absolute
  std::string temporary_;         ///< absolute
  std::string failure_;           ///< the first failure, reported again by any later call
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

/// Removes `file` if it exists (a file or a symlink; never follows a link,
/// never a folder). Throws FileError if it exists and cannot be removed.
void remove_if_exists(const std::filesystem::path& file);

/// Removes the temporaries an AtomicFile for `dir/<name>` leaves when its process is killed
/// before it commits (`.<name>.sailforce-XXXXXX`, six letters or digits), for each of `names`:
/// files or links only, never followed. `dir` empty: the current folder. Throws FileError if
/// the folder cannot be listed or a temporary cannot be removed.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::vector<std::string>& names);

/// An exclusive advisory lock (flock) on `dir/.lock`, held for the object's
/// lifetime, so two processes (or two runs of one process) cannot write into one
/// output folder at once. The lock file is created exclusively or opened without
/// following a link. With `remove_when_released` the file goes when the lock does
/// (a run's folder keeps only its outputs): the lock is taken on the file the name
/// still refers to, so a holder that removes it never leaves two holders.
class DirLock {
 public:
  /// Throws FileError if another holder has the lock (naming the folder) or
  /// the lock file cannot be created.
  explicit DirLock(const std::filesystem::path& dir, bool remove_when_released = false);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  std::filesystem::path lock_;
  bool remove_ = false;
  int fd_ = -1;
};

}  // namespace sailforce::io
