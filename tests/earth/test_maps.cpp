// Map file format, loader validation, interpolation, time helpers, source readers, insolation.
#include <sailforce/earth/insolation.hpp>
#include <sailforce/earth/map_import.hpp>
#include <sailforce/earth/maps.hpp>

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace {

using namespace sailforce::earth;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() /
                     ("sailforce_earth_maps_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                      "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

// ---- an encoder written from share/maps/README.md, independent of EarthMap::save ----
struct RawMap {
  std::uint32_t nlat = 0, nlon = 0, nmonths = 1, encoding = 1;  // 1 = float32, 2 = uint16
  double lat0 = 0, dlat = 0, lon0 = 0, dlon = 0, step = 0, offset = 0;
  std::string quantity, units, description;
  std::vector<float> f32;
  std::vector<std::uint16_t> u16;
};

template <class T>
void put(std::string& b, T v) {
  char c[sizeof(T)];
  std::memcpy(c, &v, sizeof(T));  // the test machine is little-endian, as the format
  b.append(c, sizeof(T));
}

std::string encode(const RawMap& m) {
  std::string b = "SAILFMAP";
  put<std::uint32_t>(b, 1);
  put<std::uint32_t>(b, 256);
  put(b, m.nlat);
  put(b, m.nlon);
  put(b, m.nmonths);
  put(b, m.encoding);
  for (double d : {m.lat0, m.dlat, m.lon0, m.dlon, m.step, m.offset}) put(b, d);
  auto text = [&](const std::string& s, std::size_t n) {
    std::string t = s;
    t.resize(n, '\0');
    b += t;
  };
  text(m.quantity, 32);
  text(m.units, 16);
  text(m.description, 128);
  for (float f : m.f32) put(b, f);
  for (std::uint16_t u : m.u16) put(b, u);
  return b;
}

std::string gzip(const std::string& data) {
  z_stream s{};
  deflateInit2(&s, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // +16: gzip wrapper
  std::string out(deflateBound(&s, data.size()) + 64, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  s.avail_in = static_cast<uInt>(data.size());
  s.next_out = reinterpret_cast<Bytef*>(out.data());
  s.avail_out = static_cast<uInt>(out.size());
  deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A 1-month OLR grid of 6 × 12 cells (30°), float32, values 200 + row + column/100.
RawMap small_olr() {
  RawMap m;
  m.nlat = 6;
  m.nlon = 12;
  m.lat0 = -75;
  m.dlat = 30;
  m.lon0 = -165;
  m.dlon = 30;
  m.quantity = "olr";
  m.units = "W/m^2";
  for (std::uint32_t i = 0; i < m.nlat; ++i)
    for (std::uint32_t j = 0; j < m.nlon; ++j) m.f32.push_back(200.0f + i + j / 100.0f);
  return m;
}

std::string load_error(const fs::path& p) {
  try {
    EarthMap::load(p.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

EarthMap random_map(std::string quantity, std::string units, int nlat, int nlon, int nmonths, double lo, double hi) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(static_cast<std::size_t>(nlat) * nlon * nmonths);
  for (double& x : v) x = u(rng);
  return EarthMap(global_grid_header(std::move(quantity), std::move(units), nlat, nlon, nmonths), std::move(v));
}

TEST(MapFormat, FileWrittenFromTheReadmeSpecIsLoadedPlainAndGzipped) {
  const fs::path d = temp_dir();
  const RawMap raw = small_olr();
  write_file(d / "plain.sfmap", encode(raw));
  write_file(d / "small.sfmap.gz", gzip(encode(raw)));
  for (const char* name : {"plain.sfmap", "small.sfmap.gz"}) {
    const EarthMap m = EarthMap::load((d / name).string());
    EXPECT_EQ(m.quantity(), MapQuantity::kOutgoingLongwave);
    EXPECT_EQ(m.nlat(), 6);
    EXPECT_EQ(m.nlon(), 12);
    EXPECT_EQ(m.nmonths(), 1);
    EXPECT_DOUBLE_EQ(m.latitude_deg(0), -75.0);
    EXPECT_DOUBLE_EQ(m.longitude_deg(11), 165.0);
    EXPECT_FLOAT_EQ(static_cast<float>(m.cell(0, 4, 7)), 204.07f);
  }
}

TEST(MapFormat, Uint16PayloadDecodesAsOffsetPlusStepTimesCode) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.f32.clear();
  raw.encoding = 2;
  raw.step = 0.5;
  raw.offset = 100.0;
  for (std::uint32_t k = 0; k < raw.nlat * raw.nlon; ++k) raw.u16.push_back(static_cast<std::uint16_t>(k));
  write_file(d / "u16.sfmap.gz", gzip(encode(raw)));
  const EarthMap m = EarthMap::load((d / "u16.sfmap.gz").string());
  EXPECT_DOUBLE_EQ(m.cell(0, 2, 5), 100.0 + 0.5 * (2 * 12 + 5));
}

TEST(MapFormat, SaveAndLoadRoundTripInBothEncodings) {
  const fs::path d = temp_dir();
  const EarthMap a = random_map("albedo", "1", 18, 36, 12, 0.0, 1.0);
  a.save((d / "a32.sfmap.gz").string(), MapEncoding::kFloat32);
  a.save((d / "a16.sfmap.gz").string(), MapEncoding::kUint16);
  const EarthMap b32 = EarthMap::load((d / "a32.sfmap.gz").string());
  const EarthMap b16 = EarthMap::load((d / "a16.sfmap.gz").string());
  EXPECT_EQ(b32.header().quantity, "albedo");
  EXPECT_EQ(b16.header().units, "1");
  ASSERT_EQ(b16.values().size(), a.values().size());
  double worst32 = 0, worst16 = 0;
  for (std::size_t k = 0; k < a.values().size(); ++k) {
    worst32 = std::max(worst32, std::abs(b32.values()[k] - a.values()[k]));
    worst16 = std::max(worst16, std::abs(b16.values()[k] - a.values()[k]));
  }
  EXPECT_LT(worst32, 6e-8);                  // float32 rounding of values ≤ 1
  EXPECT_LE(worst16, std::ldexp(1.0, -16));  // half the 2^-15 albedo step
  const EarthMap o = random_map("olr", "W/m^2", 18, 36, 1, 90.0, 340.0);
  o.save((d / "o16.sfmap.gz").string());
  const EarthMap p = EarthMap::load((d / "o16.sfmap.gz").string());
  for (std::size_t k = 0; k < o.values().size(); ++k)
    EXPECT_LE(std::abs(p.values()[k] - o.values()[k]), std::ldexp(1.0, -8));  // step 2^-7 W/m²
}

TEST(MapFormat, Uint16EncodingRefusesValuesItCannotHold) {
  const fs::path d = temp_dir();
  std::vector<double> v(18 * 36, 250.0);
  v[40] = 600.0;  // > 65534 · 2^-7 = 511.98 W/m²
  const EarthMap m(global_grid_header("olr", "W/m^2", 18, 36, 1), v);
  EXPECT_THROW(m.save((d / "x.sfmap.gz").string()), std::runtime_error);
  m.save((d / "x32.sfmap.gz").string(), MapEncoding::kFloat32);  // float32 holds it
  EXPECT_DOUBLE_EQ(EarthMap::load((d / "x32.sfmap.gz").string()).cell(0, 1, 4), 600.0);
}

TEST(MapLoader, MissingFileNamesTheFile) {
  const fs::path p = temp_dir() / "does_not_exist.sfmap.gz";
  const std::string e = load_error(p);
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(MapLoader, PayloadShorterThanTheHeaderSaysIsWrongDimensions) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.f32.resize(raw.f32.size() - 12);  // one row missing
  write_file(d / "short.sfmap.gz", gzip(encode(raw)));
  const std::string e = load_error(d / "short.sfmap.gz");
  EXPECT_NE(e.find("short.sfmap.gz"), std::string::npos) << e;
  EXPECT_NE(e.find("wrong dimensions"), std::string::npos) << e;
}

TEST(MapLoader, GridThatDoesNotCoverTheGlobeIsWrongDimensions) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.dlat = 20;  // 6 × 20° = 120°
  write_file(d / "partial.sfmap.gz", gzip(encode(raw)));
  EXPECT_NE(load_error(d / "partial.sfmap.gz").find("wrong dimensions"), std::string::npos);
  raw = small_olr();
  raw.nmonths = 2;
  raw.f32.insert(raw.f32.end(), raw.f32.begin(), raw.f32.end());
  write_file(d / "two.sfmap.gz", gzip(encode(raw)));
  EXPECT_NE(load_error(d / "two.sfmap.gz").find("nmonths = 2"), std::string::npos);
}

TEST(MapLoader, NaNCellIsReportedWithRowColumnLatLonAndValue) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.f32[2 * 12 + 3] = std::numeric_limits<float>::quiet_NaN();
  write_file(d / "nan.sfmap.gz", gzip(encode(raw)));
  const std::string e = load_error(d / "nan.sfmap.gz");
  EXPECT_NE(e.find("nan.sfmap.gz"), std::string::npos) << e;
  EXPECT_NE(e.find("row 2, column 3"), std::string::npos) << e;
  EXPECT_NE(e.find("lat -15 deg, lon -75 deg"), std::string::npos) << e;
  EXPECT_NE(e.find("nan"), std::string::npos) << e;
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST(MapLoader, NegativeOlrIsRefused) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.f32[5 * 12 + 11] = -3.5f;
  raw.f32[5 * 12 + 10] = -1.0f;  // the later one in storage order is not the one reported
  write_file(d / "neg.sfmap.gz", gzip(encode(raw)));
  const std::string e = load_error(d / "neg.sfmap.gz");
  EXPECT_NE(e.find("row 5, column 10"), std::string::npos) << e;
  EXPECT_NE(e.find("value -1"), std::string::npos) << e;
  EXPECT_NE(e.find("negative"), std::string::npos) << e;
}

TEST(MapLoader, AlbedoAboveOneAndNegativeAlbedoAreRefused) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.quantity = "albedo";
  raw.units = "1";
  for (float& f : raw.f32) f = 0.3f;
  raw.f32[7] = 1.25f;
  write_file(d / "hi.sfmap.gz", gzip(encode(raw)));
  const std::string e = load_error(d / "hi.sfmap.gz");
  EXPECT_NE(e.find("row 0, column 7"), std::string::npos) << e;
  EXPECT_NE(e.find("> 1"), std::string::npos) << e;
  raw.f32[7] = -0.01f;
  write_file(d / "lo.sfmap.gz", gzip(encode(raw)));
  EXPECT_NE(load_error(d / "lo.sfmap.gz").find("negative"), std::string::npos);
  // Wrong units for the quantity.
  raw.f32[7] = 0.3f;
  raw.units = "W/m^2";
  write_file(d / "units.sfmap.gz", gzip(encode(raw)));
  EXPECT_NE(load_error(d / "units.sfmap.gz").find("units"), std::string::npos);
}

TEST(MapLoader, MissingUint16CodeIsRefusedNotZero) {
  const fs::path d = temp_dir();
  RawMap raw = small_olr();
  raw.f32.clear();
  raw.encoding = 2;
  raw.step = 0.0078125;
  raw.u16.assign(raw.nlat * raw.nlon, 30000);
  raw.u16[13] = 0xFFFF;
  write_file(d / "missing.sfmap.gz", gzip(encode(raw)));
  const std::string e = load_error(d / "missing.sfmap.gz");
  EXPECT_NE(e.find("row 1, column 1"), std::string::npos) << e;
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST(MapLoader, TruncatedGzipIsAnErrorNotAShortMap) {
  const fs::path d = temp_dir();
  const std::string gz = gzip(encode(small_olr()));
  write_file(d / "cut.sfmap.gz", gz.substr(0, gz.size() / 2));
  const std::string e = load_error(d / "cut.sfmap.gz");
  EXPECT_NE(e.find("cut.sfmap.gz"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  // Only the 8-byte trailer (CRC, length) cut: still refused.
  write_file(d / "trailer.sfmap.gz", gz.substr(0, gz.size() - 4));
  EXPECT_NE(load_error(d / "trailer.sfmap.gz").find("truncated"), std::string::npos);
  // Corrupt byte in the middle of the deflate stream.
  std::string bad = gz;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x5A);
  write_file(d / "flip.sfmap.gz", bad);
  EXPECT_NE(load_error(d / "flip.sfmap.gz"), "(no error)");
}

TEST(MapLoader, NotAMapFileIsRefused) {
  const fs::path d = temp_dir();
  write_file(d / "junk.sfmap", std::string(300, 'x'));
  EXPECT_NE(load_error(d / "junk.sfmap").find("magic"), std::string::npos);
  write_file(d / "tiny.sfmap", "SAILFMAP");
  EXPECT_NE(load_error(d / "tiny.sfmap").find("too short"), std::string::npos);
}

TEST(MapLoader, InMemoryMapsAreValidatedToo) {
  std::vector<double> v(18 * 36, 0.2);
  v[100] = std::nan("");
  try {
    EarthMap(global_grid_header("albedo", "1", 18, 36, 1), v, "memory-map");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("memory-map: bad cell: month 1 of 1, row 2, column 28"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(EarthMap(global_grid_header("albedo", "1", 18, 36, 1), std::vector<double>(10, 0.2)),
               std::runtime_error);
}

TEST(MapLoader, FirstColumnFarOutsideOneTurnIsRefused) {
  // Found by the map fuzzer: lon0 = 1e87 passed the coverage checks and broke the look-up.
  MapHeader h = global_grid_header("olr", "W/m^2", 18, 36, 1);
  h.lon0_deg = 1e87;
  try {
    EarthMap(h, std::vector<double>(18 * 36, 240.0), "far-map");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("far-map"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lon0"), std::string::npos) << e.what();
  }
  h.lon0_deg = 355.0;  // a first column at 355 deg east is a valid way to say -5 deg
  const EarthMap ok(h, std::vector<double>(18 * 36, 240.0), "east-map");
  EXPECT_DOUBLE_EQ(ok.value(0.1, 2.0, 0), 240.0);
}

TEST(MapInterpolation, CellCentresReturnTheCellValue) {
  const EarthMap m = random_map("field", "", 18, 36, 12, -5.0, 5.0);
  for (int mo : {0, 7, 11})
    for (int i = 0; i < m.nlat(); ++i)
      for (int j = 0; j < m.nlon(); ++j) {
        const double lat = m.latitude_deg(i) * kDeg, lon = m.longitude_deg(j) * kDeg;
        EXPECT_NEAR(m.value(lat, lon, mo), m.cell(mo, i, j), 1e-12);
        EXPECT_EQ(m.value(lat, lon, mo, SpatialInterpolation::kNearest), m.cell(mo, i, j));
        // Off-centre but inside the cell: nearest still returns the cell.
        EXPECT_EQ(m.value(lat + 2.4 * kDeg, lon - 4.9 * kDeg, mo, SpatialInterpolation::kNearest), m.cell(mo, i, j));
      }
}

TEST(MapInterpolation, LongitudeWrapsAndLatitudeClampsAtThePoles) {
  const EarthMap m = random_map("field", "", 18, 36, 1, 0.0, 1.0);
  const int last = m.nlon() - 1;
  // Centres of column 35 (175°) and column 0 (−175°): 180° is halfway between them.
  const double lat = m.latitude_deg(4) * kDeg;
  EXPECT_NEAR(m.value(lat, kPi, 0), 0.5 * (m.cell(0, 4, last) + m.cell(0, 4, 0)), 1e-12);
  EXPECT_NEAR(m.value(lat, -kPi, 0), m.value(lat, kPi, 0), 1e-12);
  EXPECT_NEAR(m.value(lat, kPi + 4 * kPi, 0), m.value(lat, kPi, 0), 1e-12);
  EXPECT_NEAR(m.value(lat, m.longitude_deg(3) * kDeg + 2 * kPi, 0), m.cell(0, 4, 3), 1e-12);
  // Quarter of the way from column 35 (175°) to column 0 (185° ≡ −175°): 177.5°.
  EXPECT_NEAR(m.value(lat, 177.5 * kDeg, 0), 0.75 * m.cell(0, 4, last) + 0.25 * m.cell(0, 4, 0), 1e-12);
  EXPECT_EQ(m.value(lat, 179.9 * kDeg, 0, SpatialInterpolation::kNearest), m.cell(0, 4, last));
  EXPECT_EQ(m.value(lat, 180.1 * kDeg, 0, SpatialInterpolation::kNearest), m.cell(0, 4, 0));
  // Poleward of the outer centres (±85°) the outer row is used.
  const double lon = m.longitude_deg(7) * kDeg;
  EXPECT_NEAR(m.value(kPi / 2, lon, 0), m.cell(0, 17, 7), 1e-12);
  EXPECT_NEAR(m.value(-kPi / 2, lon, 0), m.cell(0, 0, 7), 1e-12);
  EXPECT_NEAR(m.value(88 * kDeg, lon, 0), m.cell(0, 17, 7), 1e-12);
  // Halfway between two rows.
  EXPECT_NEAR(m.value(-80 * kDeg, lon, 0), 0.5 * (m.cell(0, 0, 7) + m.cell(0, 1, 7)), 1e-12);
}

TEST(MapInterpolation, MonthsBlendBetweenMidMonthInstantsAndWrap) {
  std::vector<double> v(12 * 2 * 4);
  for (int mo = 0; mo < 12; ++mo)
    for (int k = 0; k < 8; ++k) v[mo * 8 + k] = 10.0 * mo;
  const EarthMap m(global_grid_header("field", "", 2, 4, 12), v);
  EXPECT_DOUBLE_EQ(m.value_at(0.1, 0.2, 4.5), 40.0);  // mid-May
  // 1 June 00:00 (f = 5): May centre + 15.5 d, centres 30.5 d apart (31 and 30 d months).
  EXPECT_NEAR(m.value_at(0.1, 0.2, 5.0), 40.0 + 10.0 * 15.5 / 30.5, 1e-12);
  EXPECT_DOUBLE_EQ(m.value_at(0.1, 0.2, 5.0, SpatialInterpolation::kBilinear, TimeInterpolation::kNearest), 50.0);
  // 1 January 00:00: halfway between December (110) and January (0).
  EXPECT_NEAR(m.value_at(0.1, 0.2, 0.0), 55.0, 1e-12);
  EXPECT_NEAR(m.value_at(0.1, 0.2, 12.0), 55.0, 1e-12);
  EXPECT_NEAR(m.value_at(0.1, 0.2, 11.75), 110.0 * (1 - 7.75 / 31) + 0.0, 1e-12);
  // 2023-01-16T12:00 UTC is mid-January: 8401 + 15.5 − 0.5 days after J2000.
  EXPECT_NEAR(m.value_at_utc(0.1, 0.2, (8401.0 + 15.0) * 86400.0), 0.0, 1e-12);
}

TEST(TimeHelpers, FractionalMonthFromUtcAndDayOfYear) {
  // J2000 itself is 2000-01-01 12:00: half a day into January.
  EXPECT_NEAR(fractional_month_from_utc_seconds(0.0), 0.5 / 31, 1e-14);
  // 2023-02-01T00:00 (8401 + 31 − 0.5 d) → 1; 2024-03-01T00:00 (leap year, + 365 + 29 d) → 2.
  EXPECT_NEAR(fractional_month_from_utc_seconds((8401.0 + 31 - 0.5) * 86400.0), 1.0, 1e-12);
  EXPECT_NEAR(fractional_month_from_utc_seconds((8401.0 + 365 + 31 + 29 - 0.5) * 86400.0), 2.0, 1e-12);
  // 2024-02-15T00:00: 14 days into a 29-day February.
  EXPECT_NEAR(fractional_month_from_utc_seconds((8401.0 + 365 + 31 + 14 - 0.5) * 86400.0), 1.0 + 14.0 / 29.0, 1e-12);
  // Before 2000: 1999-12-31T12:00 → December, 30.5 d in.
  EXPECT_NEAR(fractional_month_from_utc_seconds(-86400.0), 11.0 + 30.5 / 31, 1e-12);
  EXPECT_DOUBLE_EQ(fractional_month_from_day_of_year(2023, 1.0), 0.0);
  EXPECT_NEAR(fractional_month_from_day_of_year(2024, 60.0), 1.0 + 28.0 / 29.0, 1e-12);  // 29 Feb
  EXPECT_NEAR(fractional_month_from_day_of_year(2023, 60.0), 2.0, 1e-12);                // 1 Mar
  EXPECT_NEAR(fractional_month_from_day_of_year(2023, 365.5), 11.0 + 30.5 / 31, 1e-12);
  EXPECT_THROW(fractional_month_from_day_of_year(2023, 366.0), std::invalid_argument);
  EXPECT_THROW(fractional_month_from_day_of_year(2023, 0.5), std::invalid_argument);
  const MonthBlend b = month_blend(-0.25, 12, TimeInterpolation::kNearest);
  EXPECT_EQ(b.month0, 11);
}

TEST(SourceReaders, CeresGridIsTransposedAndShiftedToTheShippedLayout) {
  const fs::path d = temp_dir();
  // Line r = longitude r + 0.5 °E, field c = latitude −89.5 + c; value 1000 r + c.
  std::string text;
  char buf[32];
  for (int r = 0; r < 360; ++r) {
    for (int c = 0; c < 180; ++c) {
      std::snprintf(buf, sizeof buf, "%20.10f ", 1000.0 * r + c);
      text += buf;
    }
    text += "\n";
  }
  write_file(d / "grid.grid.gz", gzip(text));
  const std::vector<double> g = read_ceres_grid((d / "grid.grid.gz").string());
  ASSERT_EQ(g.size(), 180u * 360u);
  // Shipped row i = latitude −89.5 + i, column j = longitude −179.5 + j.
  // (lat 23.5, lon 10.5 E) → row 113, column 190; source line 10, field 113.
  EXPECT_EQ(g[113 * 360 + 190], 10000.0 + 113);
  // (lat −89.5, lon 179.5 W = 180.5 E) → row 0, column 0; source line 180, field 0.
  EXPECT_EQ(g[0], 180000.0);
  // A short line is wrong dimensions, naming the line.
  write_file(d / "short.grid", text.substr(0, text.size() - 22) + "\n");
  try {
    read_ceres_grid((d / "short.grid").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 360 has 179 values"), std::string::npos) << e.what();
  }
}

TEST(SourceReaders, BasiliskCsvRowZeroIsTheSouthPole) {
  const fs::path d = temp_dir();
  std::string text;
  for (int i = 0; i < 18; ++i) {
    for (int j = 0; j < 36; ++j) {
      if (j) text += ',';
      text += std::to_string(0.01 * i + 0.0001 * j);
    }
    text += "\n";
  }
  write_file(d / "alb.csv", text);
  const EarthMap m = read_basilisk_albedo_csv((d / "alb.csv").string());
  EXPECT_EQ(m.nlat(), 18);
  EXPECT_EQ(m.nlon(), 36);
  EXPECT_EQ(m.nmonths(), 1);
  EXPECT_DOUBLE_EQ(m.latitude_deg(0), -85.0);
  EXPECT_DOUBLE_EQ(m.longitude_deg(0), -175.0);
  EXPECT_NEAR(m.value(-85 * kDeg, -175 * kDeg, 0), 0.0, 1e-12);
  EXPECT_NEAR(m.value(85 * kDeg, 175 * kDeg, 0), 0.17 + 0.0035, 1e-12);
  write_file(d / "bad.csv", text + "0.1,0.2\n");
  EXPECT_THROW(read_basilisk_albedo_csv((d / "bad.csv").string()), std::runtime_error);
  std::string over = text;
  over.replace(0, over.find(','), "1.5");
  write_file(d / "over.csv", over);
  EXPECT_THROW(read_basilisk_albedo_csv((d / "over.csv").string()), std::runtime_error);
}

TEST(Insolation, DailyMeanHasTheTextbookLimitsAndGlobalMean) {
  const double s0 = 1361.0;
  const double dec = 23.44 * kDeg;
  // Polar day: the Sun circles at elevation δ, Q = S0 sin δ / d².
  EXPECT_NEAR(daily_mean_insolation_wpm2(kPi / 2, dec, 1.0167, s0), s0 * std::sin(dec) / (1.0167 * 1.0167), 1e-9);
  EXPECT_EQ(daily_mean_insolation_wpm2(-kPi / 2, dec, 1.0, s0), 0.0);  // polar night
  EXPECT_EQ(daily_mean_insolation_wpm2(-80 * kDeg, dec, 1.0, s0), 0.0);
  EXPECT_NEAR(daily_mean_insolation_wpm2(0.0, 0.0, 1.0, s0), s0 / kPi, 1e-9);  // equator, equinox
  // Any declination: the area mean over the sphere is S0/(4 d²) (midpoint rule in sin lat).
  for (double dd : {0.0, 10.0, -23.44}) {
    double sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i)
      sum += daily_mean_insolation_wpm2(std::asin(-1 + (i + 0.5) * 2.0 / n), dd * kDeg, 0.99, s0);
    EXPECT_NEAR(sum / n, s0 / (4 * 0.99 * 0.99), 1e-3) << dd;
  }
  // June solstice declination and perihelion distance from the low-precision Sun.
  const SunDeclination june = low_precision_sun(8572.0);  // 2023-06-21T12:00 (8401 + 171 d)
  EXPECT_NEAR(june.declination_rad / kDeg, 23.44, 0.02);
  EXPECT_NEAR(low_precision_sun(8401.5).distance_au, 0.9833, 2e-4);  // 2023-01-03 near perihelion
}

}  // namespace
