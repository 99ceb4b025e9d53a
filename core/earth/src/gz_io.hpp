#pragma once
// Internal: whole-file reading through zlib for the earth library.

#include <zlib.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sailforce::earth::detail {

[[noreturn]] inline void fail_file(const std::string& origin, const std::string& what) {
  throw std::runtime_error(origin + ": " + what);
}

// Whole file through zlib (plain files pass through gzread unchanged). A truncated or corrupt
// stream must be an error, not a short read.
inline std::string read_file_gz(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) fail_file(path, std::string("cannot open file: ") + std::strerror(errno));
  std::string out;
  std::array<char, 1 << 16> buf;
  for (;;) {
    const int n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()));
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(f, &err);
      gzclose(f);
      fail_file(path, "corrupt or truncated gzip stream after " + std::to_string(out.size()) +
                     " decompressed bytes: " + msg);
    }
    if (n == 0) break;
    out.append(buf.data(), static_cast<std::size_t>(n));
  }
  int err = 0;
  const std::string msg = gzerror(f, &err);
  if (err != Z_OK && err != Z_STREAM_END) {
    gzclose(f);
    fail_file(path, "corrupt or truncated gzip stream after " + std::to_string(out.size()) +
                   " decompressed bytes: " + msg);
  }
  const int rc = gzclose(f);
  if (rc != Z_OK) fail_file(path, "corrupt or truncated gzip stream (gzclose " + std::to_string(rc) + ")");
  return out;
}


}  // namespace sailforce::earth::detail
