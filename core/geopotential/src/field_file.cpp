// Reading a fully normalised gravity-field coefficient file (format: share/gravity/README.md).
#include <zlib.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sailforce/geopotential/field.hpp>
#include <sailforce/io/text.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sailforce::geopotential {
namespace {

// 16 472 rows of GGM03S are 1.35 MB: 64 MiB leaves room for degree ~ 1000 and refuses a wrong or
// hostile file (a gzip bomb) before it fills the memory.
constexpr std::uintmax_t kMaxFileBytes = 64ull << 20;

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(line > 0 ? path + ":" + std::to_string(line) + ": " + what : path + ": " + what);
}

// Whole file through zlib (plain files pass through gzread unchanged), bounded in size.
std::string read_bounded(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, 0, "cannot open gravity field file: not found");
  if (!fs::is_regular_file(st)) fail(path, 0, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(path, 0, "cannot read the file size: " + ec.message());
  if (size > kMaxFileBytes) fail(path, 0, "file of " + std::to_string(size) + " bytes is over the 64 MiB limit");
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) fail(path, 0, "cannot open gravity field file");
  std::string out;
  std::array<char, 1 << 16> buf;
  for (;;) {
    const int n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()));
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(f, &err);
      gzclose(f);
      fail(path, 0, "corrupt or truncated gzip stream: " + msg);
    }
    if (n == 0) break;
    out.append(buf.data(), static_cast<std::size_t>(n));
    if (out.size() > kMaxFileBytes) {
      gzclose(f);
      fail(path, 0, "decompresses to over the 64 MiB limit");
    }
  }
  int err = 0;
  const std::string msg = gzerror(f, &err);
  const int rc = gzclose(f);
  if ((err != Z_OK && err != Z_STREAM_END) || rc != Z_OK) fail(path, 0, "corrupt or truncated gzip stream: " + msg);
  return out;
}

// A number that fills the whole field and is finite; the message names the column.
double to_number(std::string_view tok, const char* what, const std::string& path, int line) {
  double v = 0.0;
  const char* end = tok.data() + tok.size();
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  const auto [p, ec] = std::from_chars(tok.data(), end, v);
  if (tok.empty() || ec != std::errc() || p != end || !std::isfinite(v))
    fail(path, line, std::string(what) + ": \"" + std::string(tok) + "\" is not a finite number");
  return v;
}

int to_int(std::string_view tok, const char* what, const std::string& path, int line) {
  const double v = to_number(tok, what, path, line);
  if (v != std::floor(v) || std::abs(v) > 1e6)
    fail(path, line, std::string(what) + ": \"" + std::string(tok) + "\" is not an integer");
  return static_cast<int>(v);
}

}  // namespace

FieldCoefficients read_field_coefficients(const std::string& path, int degree, int order) {
  if (degree < 0 || degree > kMaxFieldDegree || order < 0 || order > degree)
    throw std::invalid_argument("read_field_coefficients: need 0 ≤ order ≤ degree ≤ 180");
  const std::string text = read_bounded(path);
  FieldCoefficients c;
  c.origin = path;
  c.max_degree = degree;
  c.max_order = order;
  c.c.assign(tri_index(degree, degree) + 1, 0.0);
  c.s.assign(c.c.size(), 0.0);

  bool header = false;
  int next_n = 0, next_m = 0, line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size() && next_n <= degree) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line = io::trim_blanks(std::string_view(text).substr(pos, eol - pos));
    pos = eol + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const auto f = io::split_commas(line);
    if (!header) {
      // R [m], GM [m³/s²], ω [rad/s], max degree, max order, normalisation flag (1 = fully), …
      if (f.size() < 6)
        fail(path, line_no,
             "header: expected 'R_m, GM_m3_s2, omega_rad_s, max_degree, max_order, normalized', got " +
                 std::to_string(f.size()) + " fields");
      c.radius_m = to_number(f[0], "header reference radius", path, line_no);
      c.gm_m3ps2 = to_number(f[1], "header GM", path, line_no);
      const int file_degree = to_int(f[3], "header max degree", path, line_no);
      const int file_order = to_int(f[4], "header max order", path, line_no);
      const int normalized = to_int(f[5], "header normalisation flag", path, line_no);
      if (!(c.radius_m > 1e3 && c.radius_m < 1e9))
        fail(path, line_no, "header: reference radius must be in (1e3, 1e9) m");
      if (!(c.gm_m3ps2 > 0.0)) fail(path, line_no, "header: GM must be > 0");
      if (normalized != 1) fail(path, line_no, "header: only fully normalised coefficients are accepted (flag 1)");
      if (file_degree < degree || file_order < order)
        fail(path, line_no,
             "the file holds degree " + std::to_string(file_degree) + ", order " + std::to_string(file_order) +
                 "; degree " + std::to_string(degree) + ", order " + std::to_string(order) + " asked for");
      header = true;
      continue;
    }
    if (f.size() != 4 && f.size() != 6)
      fail(path, line_no,
           "expected 'n, m, Cbar, Sbar' (optionally ', sigmaC, sigmaS'), got " + std::to_string(f.size()) + " fields");
    const int n = to_int(f[0], "degree n", path, line_no);
    const int m = to_int(f[1], "order m", path, line_no);
    if (n != next_n || m != next_m)
      fail(path, line_no,
           "expected (n, m) = (" + std::to_string(next_n) + ", " + std::to_string(next_m) + "), found (" +
               std::to_string(n) + ", " + std::to_string(m) +
               "): rows must list every order m = 0..n of every degree n = 0, 1, … once, in order");
    const double cv = to_number(f[2], "Cbar", path, line_no), sv = to_number(f[3], "Sbar", path, line_no);
    if (std::abs(cv) > 1.0 || std::abs(sv) > 1.0)
      fail(path, line_no, "|Cbar|, |Sbar| must be ≤ 1 for fully normalised coefficients");
    if (m == 0 && sv != 0.0) fail(path, line_no, "Sbar of order 0 must be 0");
    if (n == 0 && cv != 1.0) fail(path, line_no, "Cbar_00 must be 1 (coefficients relative to the header's GM)");
    if (m <= order) {
      c.c[tri_index(n, m)] = cv;
      c.s[tri_index(n, m)] = sv;
    }
    if (++next_m > next_n) {
      ++next_n;
      next_m = 0;
    }
  }
  if (!header) fail(path, line_no, "empty file: no header line");
  if (next_n <= degree)
    fail(path, line_no,
         "file ends before (n, m) = (" + std::to_string(next_n) + ", " + std::to_string(next_m) + "); degree " +
             std::to_string(degree) + " asked for");
  return c;
}

}  // namespace sailforce::geopotential
