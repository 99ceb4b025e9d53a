// The `table` attitude law: file validation (every error names FILE:LINE),
// interpolation against hand values, and agreement with the fixed laws for
// constant tables. The reader is called directly; the laws are created through
// the shipped attitude_laws plugin, as a scenario creates them.
#include <sailforce/host/attitude.hpp>
#include <sailforce/host/registry.hpp>

#include "attitude_table.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::ConfigNode;
using sailforce::ConfigView;
using sailforce::attitude_laws::AttitudeTable;
using sailforce::attitude_laws::read_attitude_table;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("sailforce_table_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = dir() / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const fs::path& p) {
  try {
    read_attitude_table(p, 0.0);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AttitudeTable, EveryBadFileNamesItsLine) {
  struct Case {
    const char* name;
    const char* text;
    const char* line;  // ":N:" expected in the message
    const char* says;
  };
  const Case cases[] = {
      {"unsorted.csv", "t_s,cone_deg,clock_deg\n0,10,0\n100,20,0\n50,30,0\n", ":4:", "strictly increasing"},
      {"repeated.csv", "t_s,cone_deg,clock_deg\n0,10,0\n0,20,0\n", ":3:", "strictly increasing"},
      {"short.csv", "t_s,cone_deg,clock_deg\n0,10,0\n", ":2:", "at least two"},
      {"empty.csv", "", ":0:", "no header"},
      {"nan.csv", "t_s,cone_deg,clock_deg\n0,nan,0\n10,1,0\n", ":2:", "finite number"},
      {"inf.csv", "t_s,cone_deg,clock_deg\n0,1,0\ninf,1,0\n", ":3:", "finite number"},
      {"text.csv", "t_s,cone_deg,clock_deg\n0,1,abc\n10,1,0\n", ":2:", "clock_deg"},
      {"fields.csv", "t_s,cone_deg,clock_deg\n0,1\n10,1,0\n", ":2:", "fields"},
      {"header.csv", "time,cone_deg,clock_deg\n0,1,0\n10,1,0\n", ":1:", "t_s or epoch_utc"},
      {"columns.csv", "t_s,pitch_deg\n0,1\n10,1\n", ":1:", "cone_deg,clock_deg or nx,ny,nz"},
      {"cone.csv", "t_s,cone_deg,clock_deg\n0,95,0\n10,1,0\n", ":2:", "[0, 90]"},
      {"zero.csv", "# a comment\nt_s,nx,ny,nz\n0,0,0,0\n10,1,0,0\n", ":3:", "non-zero"},
      {"epoch.csv",
       "epoch_utc,cone_deg,clock_deg\n2023-13-45T00:00:00,1,0\n2023-01-02T00:"
       "00:00,1,0\n",
       ":2:", "epoch_utc"},
  };
  for (const auto& c : cases) {
    const std::string m = error_of(write(c.name, c.text));
    EXPECT_NE(m.find(c.name), std::string::npos) << c.name << ": " << m;
    EXPECT_NE(m.find(c.line), std::string::npos) << c.name << ": " << m;
    EXPECT_NE(m.find(c.says), std::string::npos) << c.name << ": " << m;
  }
}

TEST(AttitudeTable, RefusesWhatIsNotARegularFile) {
  ASSERT_EQ(::mkfifo((dir() / "fifo.csv").c_str(), 0600), 0);
  EXPECT_NE(error_of(dir() / "fifo.csv").find("FIFO"), std::string::npos);
  EXPECT_NE(error_of(dir() / "missing.csv").find("no such file"), std::string::npos);
}

TEST(AttitudeTable, InterpolatesConeClockAndNormals) {
  auto t = read_attitude_table(write("cc.csv", "t_s,cone_deg,clock_deg\n0,10,350\n100,30,10\n200,30,10\n"), 0.0);
  EXPECT_NEAR(t.at(50).x(), 20 * kDeg, 1e-15);
  // The clock goes 350° → 10° through 0°: at the middle it is 0 (mod 360), not
  // 180°.
  EXPECT_NEAR(std::remainder(t.at(50).y(), 2 * 3.14159265358979323846), 0.0, 1e-12);
  EXPECT_NEAR(t.at(25).x(), 15 * kDeg, 1e-15);
  t.interpolation = AttitudeTable::Interpolation::kPrevious;
  EXPECT_NEAR(t.at(99.9).x(), 10 * kDeg, 1e-15);
  EXPECT_NEAR(t.at(100).x(), 30 * kDeg, 1e-15);

  const auto n = read_attitude_table(write("n.csv", "t_s,nx,ny,nz\n0,1e200,0,0\n10,0,2,0\n"), 0.0);
  EXPECT_NEAR((n.at(0) - Eigen::Vector3d(1, 0, 0)).norm(), 0.0,
              1e-15);  // no overflow to zero
  EXPECT_NEAR((n.at(5) - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 0.0, 1e-15);
}

TEST(AttitudeTable, EpochUtcRowsAreSecondsFromTheScenarioEpoch) {
  // 2023-01-15T00:00:00 UTC is 727012869.184 s TT from J2000 (TT − UTC = 69.184
  // s in 2023).
  const auto t = read_attitude_table(write("utc.csv",
                                           "epoch_utc,cone_deg,clock_deg\n2023-01-15T00:00:00,10,"
                                           "0\n2023-01-15T01:00:00,20,0\n"),
                                     727012869.184);
  EXPECT_NEAR(t.t_s[0], 0.0, 1e-6);
  EXPECT_NEAR(t.t_s[1], 3600.0, 1e-6);
}

namespace {

sailforce::host::AttitudeInput input() {
  sailforce::host::AttitudeInput in;
  in.t_tt_s = 1000.0 + 30.0;
  in.r_gcrf_m = {7000e3, 100e3, -50e3};
  in.v_gcrf_mps = {100.0, 1000.0, 7400.0};
  in.s_hat_gcrf = Eigen::Vector3d(0.3, -0.9, 0.2).normalized();
  return in;
}

sailforce::host::LawPtr law(ConfigNode& cfg, double duration_s) {
  static sailforce::host::PluginRegistry reg;
  if (!reg.has_law("table")) reg.load_file(SAILFORCE_ATTITUDE_LAWS_PLUGIN);
  sailforce::LawContext ctx;
  ctx.t0_tt_s = 1000.0;
  ctx.duration_s = duration_s;
  const ConfigView view(&cfg, "attitude");
  return reg.create_law(view.text("law"), view, ctx);
}

}  // namespace

TEST(AttitudeTable, AConstantTableFliesLikeTheFixedLaws) {
  ConfigNode table = ConfigNode::table();
  table.set("law", ConfigNode::string("table"));
  table.set("file", ConfigNode::string(write("const.csv", "t_s,cone_deg,clock_deg\n0,35,20\n100,35,20\n").string()));
  ConfigNode pitch = ConfigNode::table();
  pitch.set("law", ConfigNode::string("fixed-pitch"));
  pitch.set("cone_deg", ConfigNode::number(35));
  pitch.set("clock_deg", ConfigNode::number(20));
  const auto in = input();
  EXPECT_LT((law(table, 100)->rot_gcrf_from_body(in) - law(pitch, 100)->rot_gcrf_from_body(in)).norm(), 1e-14);

  ConfigNode normal = ConfigNode::table();
  normal.set("law", ConfigNode::string("table"));
  normal.set("file", ConfigNode::string(write("normal.csv", "t_s,nx,ny,nz\n0,1,2,2\n100,1,2,2\n").string()));
  const Eigen::Vector3d n = law(normal, 100)->rot_gcrf_from_body(in).col(2);
  EXPECT_LT((n - Eigen::Vector3d(1, 2, 2) / 3.0).norm(), 1e-15);
}

TEST(AttitudeTable, ATableShorterThanTheRunIsRefused) {
  ConfigNode table = ConfigNode::table();
  table.set("law", ConfigNode::string("table"));
  table.set("file", ConfigNode::string(write("cover.csv", "t_s,cone_deg,clock_deg\n0,35,20\n100,35,20\n").string()));
  try {
    law(table, 86400);
    FAIL() << "a 100 s table for a one-day run must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("covers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("86400"), std::string::npos) << e.what();
  }
  ConfigNode bad = ConfigNode::table();
  bad.set("law", ConfigNode::string("table"));
  bad.set("file", ConfigNode::string(write("cover2.csv", "t_s,cone_deg,clock_deg\n0,35,20\n100,35,20\n").string()));
  bad.set("interpolation", ConfigNode::string("cubic"));
  EXPECT_THROW(law(bad, 10), ConfigError);
}
