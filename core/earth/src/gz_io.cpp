#include "gz_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <climits>
#include <stdexcept>

namespace sailforce::earth::detail {
void fail_file(const std::string& origin, const std::string& what) { throw std::runtime_error(origin + ": " + what); }

// A function-try-block, so that io's FileError (no such file, a FIFO, ...) gets
// this library's "PATH: cannot open file: reason" form; the size check's error
// passes through unchanged.
GzInput::GzInput(const std::string& path, std::uint64_t max_file_bytes) try : path_(path), file_(path, "map") {
  if (file_.size_bytes() > max_file_bytes)
    fail_file(path, "file too large (" + std::to_string(file_.size_bytes()) + " bytes; the limit is " +
                        std::to_string(max_file_bytes) + " bytes)");
  // zlib owns (and closes) the descriptor it is given; file_ keeps its own.
  const int fd = ::dup(file_.fd());
  if (fd >= 0) gz_ = gzdopen(fd, "rb");
  if (!gz_) {
    if (fd >= 0) ::close(fd);
    fail_file(path, "cannot open file: zlib could not start reading it");
  }
} catch (const io::FileError& e) {
  fail_file(path, "cannot open file: " + e.reason());
}

GzInput::~GzInput() {
  if (gz_) gzclose(gz_);
}

void GzInput::fail_stream(const std::string& zlib_message) const {
  fail_file(path_, "corrupt or truncated gzip stream after " + std::to_string(produced_) +
                       " decompressed bytes: " + zlib_message);
}

std::size_t GzInput::read(char* buf, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const unsigned chunk = static_cast<unsigned>(std::min<std::size_t>(n - done, INT_MAX / 2));
    const int got = gzread(gz_, buf + done, chunk);
    int err = Z_OK;
    const char* msg = gzerror(gz_, &err);
    if (got < 0 || (err != Z_OK && err != Z_STREAM_END)) fail_stream(msg ? msg : "read error");
    if (got == 0) break;  // end of the data (a missing gzip trailer is an error above)
    done += static_cast<std::size_t>(got);
    produced_ += static_cast<std::uint64_t>(got);
  }
  return done;
}

bool GzInput::more_follows() {
  char c;
  return read(&c, 1) == 1;
}

std::string read_file_gz(const std::string& path, std::size_t max_bytes) {
  GzInput in(path, max_bytes);
  std::string out;
  std::array<char, 1 << 16> buf;
  for (;;) {
    const std::size_t n = in.read(buf.data(), buf.size());
    if (n == 0) break;
    if (out.size() + n > max_bytes)
      fail_file(path, "more than " + std::to_string(max_bytes) +
                          " bytes once decompressed (the limit for a source "
                          "file); refused without reading on");
    out.append(buf.data(), n);
  }
  return out;
}

std::string gzip_compress(std::string_view data) {
  z_stream s{};
  if (deflateInit2(&s, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)  // +16: gzip wrapper
    throw std::runtime_error("zlib: cannot start compressing");
  std::string out;
  std::array<char, 1 << 16> buf;
  std::size_t pos = 0;
  int flush = Z_NO_FLUSH;
  do {  // the zlib manual's loop: feed input in pieces an uInt can count, drain
        // the output
    const std::size_t piece = std::min<std::size_t>(data.size() - pos, 1u << 30);
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + pos));
    s.avail_in = static_cast<uInt>(piece);
    pos += piece;
    flush = pos == data.size() ? Z_FINISH : Z_NO_FLUSH;
    do {
      s.next_out = reinterpret_cast<Bytef*>(buf.data());
      s.avail_out = static_cast<uInt>(buf.size());
      (void)deflate(&s,
                    flush);  // cannot fail with valid arguments (zlib's zpipe.c)
      out.append(buf.data(), buf.size() - s.avail_out);
    } while (s.avail_out == 0);
  } while (flush != Z_FINISH);
  deflateEnd(&s);
  return out;
}

}  // namespace sailforce::earth::detail
