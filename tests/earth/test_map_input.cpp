// Map and source files as an attacker or an unlucky user makes them
// (docs/hardening.md, "Hostile input files"): gzip bombs, truncated payloads,
// FIFOs, devices, oversized files, and a write that fails (full disk) over an
// existing good map. Cases that could hang, crash or exhaust memory run in a
// forked child with an alarm and an address-space limit.
#include <sailforce/earth/map_import.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/io/files.hpp>

#include <child_process.hpp>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using namespace sailforce::earth;
using sailforce::test::ChildLimits;
using sailforce::test::run_in_child;

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "message: " << (haystack) << "\nwanted: " << (needle)

constexpr rlim_t kChildMemory = rlim_t{512} << 20;  // the bomb below inflates to 200 MB

class MapInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sailforce-map-input-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A valid 6 x 12 annual OLR map, float32: 256 + 288 bytes uncompressed.
  static EarthMap small_map() {
    std::vector<double> v(6 * 12);
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = 200.0 + static_cast<double>(k);
    return EarthMap(global_grid_header("olr", "W/m^2", 6, 12, 1), v);
  }
  // The uncompressed bytes of small_map() (header + payload), read back through
  // zlib.
  std::string small_map_bytes() const {
    const fs::path p = dir_ / "ref.sfmap.gz";
    small_map().save(p.string(), MapEncoding::kFloat32);
    gzFile f = gzopen(p.c_str(), "rb");
    std::string out(1 << 16, '\0');
    const int n = gzread(f, out.data(), static_cast<unsigned>(out.size()));
    gzclose(f);
    out.resize(static_cast<std::size_t>(n));
    fs::remove(p);
    return out;
  }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
  }
  // load() in a child with an alarm and 512 MB of address space; its message
  // (or "loaded").
  static sailforce::test::ChildOutcome load_in_child(const fs::path& p) {
    return run_in_child(
        [&] {
          rusage before{}, after{};
          ::getrusage(RUSAGE_SELF, &before);
          try {
            (void)EarthMap::load(p.string());
            return std::string("loaded");
          } catch (const std::runtime_error& e) {
            ::getrusage(RUSAGE_SELF, &after);
            // Peak memory while loading, in MB (ru_maxrss is in KiB).
            return std::string(e.what()) + " [peak growth " +
                   std::to_string((after.ru_maxrss - before.ru_maxrss) / 1024) + " MB]";
          }
        },
        ChildLimits{.alarm_s = 20, .address_space_bytes = kChildMemory});
  }
  fs::path dir_;
};

// One gzip member holding `head` followed by `zeros` zero bytes (the zeros are
// never in memory).
std::string gzip_with_zeros(const std::string& head, std::size_t zeros) {
  z_stream s{};
  deflateInit2(&s, 1, Z_DEFLATED, 15 + 16, 8,
               Z_RLE);  // run-length only: fast on zeros
  std::string out;
  std::array<char, 1 << 16> buf;
  static const std::string zero_block(1 << 20, '\0');
  auto feed = [&](const char* data, std::size_t len, int flush) {
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data));
    s.avail_in = static_cast<uInt>(len);
    do {
      s.next_out = reinterpret_cast<Bytef*>(buf.data());
      s.avail_out = static_cast<uInt>(buf.size());
      deflate(&s, flush);
      out.append(buf.data(), buf.size() - s.avail_out);
    } while (s.avail_out == 0);
  };
  feed(head.data(), head.size(), Z_NO_FLUSH);
  for (std::size_t left = zeros; left > 0;) {
    const std::size_t k = std::min(left, zero_block.size());
    feed(zero_block.data(), k, Z_NO_FLUSH);
    left -= k;
  }
  feed(nullptr, 0, Z_FINISH);
  deflateEnd(&s);
  return out;
}

// `map` (a valid map, or any head), then `mb` more gzip members of 1 MB of
// zeros each (zlib reads concatenated members as one stream): a 200 MB bomb in
// 200 KB, built in microseconds.
std::string gzip_bomb_members(const std::string& map, std::size_t mb) {
  std::string out = gzip_with_zeros(map, 0);
  const std::string one = gzip_with_zeros("", std::size_t{1} << 20);
  for (std::size_t i = 0; i < mb; ++i) out += one;
  return out;
}

TEST_F(MapInput, GzipBombStopsInflatingAtTheSizeTheHeaderImplies) {
  const std::string map = small_map_bytes();
  ASSERT_EQ(map.size(), 256u + 288u);
  // 200 MB of zeros in 200 KB of gzip members after the map; 16 MB in the map's
  // own member.
  for (bool members : {true, false}) {
    SCOPED_TRACE(members ? "200 MB in more gzip members" : "16 MB in the map's gzip member");
    const fs::path p =
        write("bomb.sfmap.gz", members ? gzip_bomb_members(map, 200) : gzip_with_zeros(map, std::size_t{16} << 20));
    EXPECT_LT(fs::file_size(p), std::uintmax_t{1} << 20);
    const auto r = load_in_child(p);
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_CONTAINS(r.message, p.string());
    EXPECT_CONTAINS(r.message, "payload has more than 288 bytes");
    // Nothing inflated beyond 289 bytes of payload: the child's peak memory
    // barely moves (the old reader held the 200 MB, or died for want of
    // memory).
    const std::size_t at = r.message.find("[peak growth ");
    ASSERT_NE(at, std::string::npos) << r.message;
    EXPECT_LT(std::stoi(r.message.substr(at + 13)), 16) << r.message;
  }
}

TEST_F(MapInput, PayloadLongerOrShorterThanTheHeaderIsRefused) {
  const std::string map = small_map_bytes();
  struct Case {
    const char* name;
    std::string bytes;
    const char* wanted;
  };
  const std::vector<Case> cases = {
      {"one byte more, plain", map + "x", "payload has more than 288 bytes"},
      {"one byte more, gzip", gzip_with_zeros(map, 1), "payload has more than 288 bytes"},
      {"one byte less, plain", map.substr(0, map.size() - 1), "payload has 287 bytes"},
      {"one byte less, gzip", gzip_with_zeros(map.substr(0, map.size() - 1), 0), "payload has 287 bytes"},
      {"header only", gzip_with_zeros(map.substr(0, 256), 0), "payload has 0 bytes"},
      {"half a header", gzip_with_zeros(map.substr(0, 128), 0), "file too short for the 256-byte header (128 bytes"},
      {"gzip cut in the payload", gzip_with_zeros(map, 0).substr(0, 200), "corrupt or truncated gzip stream"},
      {"gzip without its trailer",
       [&] {
         const std::string g = gzip_with_zeros(map, 0);
         return g.substr(0, g.size() - 8);
       }(),
       "corrupt or truncated gzip stream"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path p = write("case.sfmap", c.bytes);
    const auto r = load_in_child(p);
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_CONTAINS(r.message, p.string() + ": ");
    EXPECT_CONTAINS(r.message, c.wanted);
  }
  // The exact bytes load, plain and gzipped.
  EXPECT_EQ(EarthMap::load(write("ok.sfmap", map).string()).cell(0, 1, 2), 214.0);
  EXPECT_EQ(EarthMap::load(write("ok.sfmap.gz", gzip_with_zeros(map, 0)).string()).cell(0, 1, 2), 214.0);
}

TEST_F(MapInput, HugeGridsAndHugeFilesAreRefusedBeforeAnyAllocation) {
  std::string map = small_map_bytes();
  // Header claiming a 0.01 deg monthly grid (7.8e9 cells; 31 GB of float32).
  const MapHeader h = global_grid_header("olr", "W/m^2", 18000, 36000, 12);
  auto put_u32 = [&](std::size_t at, std::uint32_t x) { std::memcpy(map.data() + at, &x, 4); };
  auto put_f64 = [&](std::size_t at, double x) { std::memcpy(map.data() + at, &x, 8); };
  put_u32(16, 18000);
  put_u32(20, 36000);
  put_u32(24, 12);
  put_f64(32, h.lat0_deg);
  put_f64(40, h.dlat_deg);
  put_f64(48, h.lon0_deg);
  put_f64(56, h.dlon_deg);
  auto r = load_in_child(write("huge-grid.sfmap", map));
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_CONTAINS(r.message, "grid too large: nmonths x nlat x nlon = 12 x 18000 x 36000");
  EXPECT_CONTAINS(r.message, "the limit is " + std::to_string(kMaxMapCells) + " cells");
  // A sparse file larger than any map may be, and one within the limit with
  // junk after the map.
  const fs::path big = write("big.sfmap", small_map_bytes());
  fs::resize_file(big, kMaxMapFileBytes + 1);
  r = load_in_child(big);
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_CONTAINS(r.message, "file too large (" + std::to_string(kMaxMapFileBytes + 1) + " bytes");
  fs::resize_file(big, kMaxMapFileBytes);
  r = load_in_child(big);
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_CONTAINS(r.message, "payload has more than 288 bytes");
}

TEST_F(MapInput, NonRegularMapAndSourceFilesAreRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo.sfmap.gz";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path link = dir_ / "link.sfmap.gz";
  fs::create_symlink(fifo, link);
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {fifo, "FIFO"},
      {link, "FIFO"},
      {"/dev/zero", "character device"},
      {"/dev/null", "character device"},
      {dir_, "directory"},
      {dir_ / "missing.sfmap.gz", "no such file"},
  };
  using Reader = void (*)(const std::string&);
  const std::vector<std::pair<const char*, Reader>> readers = {
      {"EarthMap::load", [](const std::string& p) { (void)EarthMap::load(p); }},
      {"read_ceres_grid", [](const std::string& p) { (void)read_ceres_grid(p); }},
      {"read_basilisk_albedo_csv", [](const std::string& p) { (void)read_basilisk_albedo_csv(p); }},
  };
  for (const auto& [reader_name, reader] : readers)
    for (const auto& [p, reason] : cases) {
      SCOPED_TRACE(std::string(reader_name) + " " + p.string());
      const auto r = run_in_child(
          [&, reader = reader] {
            try {
              reader(p.string());
            } catch (const std::runtime_error& e) {
              return std::string(e.what());
            }
            return std::string("read without error");
          },
          ChildLimits{.alarm_s = 10, .address_space_bytes = kChildMemory});
      ASSERT_EQ(r.signal, 0) << r.describe();
      EXPECT_CONTAINS(r.message, p.string() + ": cannot open file: ");
      EXPECT_CONTAINS(r.message, reason);
    }
}

TEST_F(MapInput, SourceTextThatInflatesPastTheTextLimitIsRefused) {
  // 20 MB of zeros behind one valid CSV line: refused at the 16 MiB text limit.
  const fs::path p = write("bomb.csv.gz", gzip_bomb_members("0.5,0.5\n", 20));
  for (int which = 0; which < 2; ++which) {
    const auto r = run_in_child(
        [&] {
          try {
            if (which == 0)
              (void)read_basilisk_albedo_csv(p.string());
            else
              (void)read_ceres_grid(p.string());
          } catch (const std::runtime_error& e) {
            return std::string(e.what());
          }
          return std::string("read without error");
        },
        ChildLimits{.alarm_s = 20, .address_space_bytes = kChildMemory});
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_CONTAINS(r.message, p.string());
    EXPECT_CONTAINS(r.message,
                    "more than " + std::to_string(sailforce::io::kMaxTextFileBytes) + " bytes once decompressed");
  }
}

// ---- writing: a failed save leaves the previous map as it was ----

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Names in `dir` other than `keep`: a temporary left behind would show here.
std::vector<std::string> other_files(const fs::path& dir, const std::vector<std::string>& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (std::find(keep.begin(), keep.end(), n) == keep.end()) out.push_back(n);
  }
  return out;
}

TEST_F(MapInput, AFailedSaveLeavesTheExistingMapByteIdenticalAndNoTemporary) {
  const fs::path target = dir_ / "good.sfmap.gz";
  small_map().save(target.string());
  const std::string before = slurp(target);
  ASSERT_GT(before.size(), 100u);
  // A bigger map, written with the file size limited below its compressed size
  // (EFBIG: what a full disk does to write()).
  std::vector<double> v(90 * 180, 0.0);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = 100.0 + static_cast<double>((k * 7919) % 30000) / 100.0;
  const EarthMap big(global_grid_header("olr", "W/m^2", 90, 180, 1), v);
  const auto r = run_in_child(
      [&] {
        try {
          big.save(target.string(), MapEncoding::kFloat32);
        } catch (const std::runtime_error& e) {
          return std::string(e.what());
        }
        return std::string("saved");
      },
      ChildLimits{.alarm_s = 20, .file_size_bytes = 4096});
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_CONTAINS(r.message, target.string() + ": cannot write the map: ");
  EXPECT_CONTAINS(r.message, "File too large");
  EXPECT_EQ(slurp(target), before) << "the existing map was changed";
  EXPECT_EQ(other_files(dir_, {"good.sfmap.gz"}), std::vector<std::string>{});
  EXPECT_EQ(EarthMap::load(target.string()).cell(0, 1, 2), 214.0);
}

TEST_F(MapInput, SaveIntoAFolderThatCannotHoldItFailsCleanly) {
  const fs::path file = write("plain-file", "not a folder");
  try {
    small_map().save((file / "x.sfmap.gz").string());
    ADD_FAILURE() << "saved under a regular file";
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), (file / "x.sfmap.gz").string() + ": cannot write the map: cannot create a temporary");
  }
  EXPECT_EQ(slurp(file), "not a folder");
  // A symlink planted at the target is replaced, its target never written
  // through.
  const fs::path victim = write("victim", "precious");
  fs::create_symlink(victim, dir_ / "link.sfmap.gz");
  small_map().save((dir_ / "link.sfmap.gz").string());
  EXPECT_EQ(slurp(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(dir_ / "link.sfmap.gz"));
  EXPECT_EQ(EarthMap::load((dir_ / "link.sfmap.gz").string()).cell(0, 1, 2), 214.0);
}

}  // namespace
