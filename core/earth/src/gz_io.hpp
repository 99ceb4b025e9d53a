#pragma once
// Internal to the earth library: reading map and source files through zlib
// (gzip or plain: zlib passes plain bytes through), bounded, and gzip
// compression for writing maps.

#include <sailforce/io/files.hpp>

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace sailforce::earth::detail {

[[noreturn]] void fail_file(const std::string& origin, const std::string& what);

/// A file opened as io::InputFile (a regular file: a FIFO, a device or a
/// directory is refused without blocking) of at most max_file_bytes on disk,
/// read through zlib. Nothing is inflated beyond what read() is asked for, so a
/// caller that knows the size it expects (a map's header gives it) can stop a
/// gzip bomb after that many bytes.
class GzInput {
 public:
  /// Throws std::runtime_error "PATH: cannot open file: <reason>".
  GzInput(const std::string& path, std::uint64_t max_file_bytes);
  ~GzInput();
  GzInput(const GzInput&) = delete;
  GzInput& operator=(const GzInput&) = delete;

  /// Reads up to n decompressed bytes into buf; fewer only at the end of the
  /// data. A corrupt or truncated gzip stream throws (it must never look like a
  /// short file).
  std::size_t read(char* buf, std::size_t n);
  /// Whether another decompressed byte follows (inflates at most that one
  /// byte).
  bool more_follows();
  /// Decompressed bytes read so far.
  std::uint64_t produced() const { return produced_; }

 private:
  [[noreturn]] void fail_stream(const std::string& zlib_message) const;

  std::string path_;
  io::InputFile file_;
  gzFile gz_ = nullptr;
  std::uint64_t produced_ = 0;
};

/// The whole decompressed content of a (text) source file; refuses a file
/// larger than max_bytes on disk or once decompressed (inflating stops at
/// max_bytes + 1).
std::string read_file_gz(const std::string& path, std::size_t max_bytes);

/// `data` compressed as one gzip member (level 9), in memory.
std::string gzip_compress(std::string_view data);

}  // namespace sailforce::earth::detail
