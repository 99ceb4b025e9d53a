// libFuzzer target: bytes → map decode (EarthMap::load, gzip or plain, share/maps/README.md),
// then look-ups. The documented failure of load() is std::runtime_error; anything else
// escaping, a crash, a sanitizer report or a non-finite look-up in a loaded map is a finding.
#include <sailforce/earth/maps.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace {
// load() reads a file: the input goes to a per-process temporary file (tmpfs when there is one).
const std::string& scratch_path() {
  static const std::string path = [] {
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm", ec)
                                          ? std::filesystem::path("/dev/shm")
                                          : std::filesystem::temp_directory_path();
    return (dir / ("sailforce-fuzz-map-" + std::to_string(::getpid()) + ".sfmap")).string();
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  try {
    const sailforce::earth::EarthMap m = sailforce::earth::EarthMap::load(path);
    double biggest = 0.0;
    for (double v : m.values()) biggest = std::max(biggest, std::abs(v));
    const double pts[][2] = {
        {0.0, 0.0}, {1.5707963267948966, 3.0}, {-1.5707963267948966, -3.0}, {0.3, 7.0}, {-0.7, -12.5}};
    for (const auto& p : pts)
      for (int month = 0; month < m.nmonths(); month += 5) {
        const double v = m.value(p[0], p[1], month);
        const double n = m.value(p[0], p[1], month, sailforce::earth::SpatialInterpolation::kNearest);
        if (biggest < 1e300 && !(std::isfinite(v) && std::isfinite(n))) __builtin_trap();
      }
    const double t = m.value_at(0.2, 1.0, 6.3);
    if (biggest < 1e300 && !std::isfinite(t)) __builtin_trap();
  } catch (const std::runtime_error&) {
    // the documented outcome for a bad file
  }
  return 0;
}
