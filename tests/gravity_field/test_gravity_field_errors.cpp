// Bad gravity-field files and bad `gravity` field settings: every error names the file and line
// (of the coefficient file, or of the scenario and its key).
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sailforce/geopotential/field.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <sailforce/plugin_context.hpp>
#include <string>

namespace {
namespace fs = std::filesystem;
using sailforce::geopotential::read_field_coefficients;

const std::string kHeader = "0.6378136300E+07, 0.3986004415E+15, 7.2921150E-5, 2, 2, 1, 0.0, 0.0\n";
const std::string kRows =
    "0, 0, 1.0, 0.0\n1, 0, 0.0, 0.0\n1, 1, 0.0, 0.0\n2, 0, -4.8e-4, 0.0\n2, 1, 1e-10, 2e-9\n2, 2, 2.4e-6, -1.4e-6\n";

class FieldFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sailforce-field-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text, const std::string& name = "field.txt") {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  // The message of the error read_field_coefficients throws (empty if none).
  static std::string error_of(const std::string& path, int degree = 2, int order = 2) {
    try {
      read_field_coefficients(path, degree, order);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(FieldFile, ValidSmallFileReads) {
  const auto c = read_field_coefficients(write("# comment\n" + kHeader + kRows), 2, 2);
  EXPECT_EQ(c.c[5], 2.4e-6);
  EXPECT_EQ(c.s[4], 2e-9);
  const auto c1 = read_field_coefficients(write(kHeader + kRows), 2, 1);
  EXPECT_EQ(c1.c[5], 0.0);  // order 2 dropped
}

TEST_F(FieldFile, GzipFileReads) {
  const std::string p = (dir_ / "field.txt.gz").string();
  gzFile f = gzopen(p.c_str(), "wb");
  const std::string text = kHeader + kRows;
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  EXPECT_EQ(read_field_coefficients(p, 2, 2).c[3], -4.8e-4);
}

TEST_F(FieldFile, EachBadInputNamesFileAndLine) {
  struct Case {
    std::string text, line, what;
  };
  const std::string h = kHeader;
  const Case cases[] = {
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, nan\n", ":3:", "not a finite number"},
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, 1e400\n", ":3:", "not a finite number"},
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, 0.0x\n", ":3:", "not a finite number"},
      {h + "0, 0, 1.0, 0.0\n1, 1, 0.0, 0.0\n", ":3:", "expected (n, m) = (1, 0)"},  // missing row
      {h + "0, 0, 1.0, 0.0\n0, 0, 1.0, 0.0\n", ":3:", "expected (n, m) = (1, 0)"},  // repeated row
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0\n", ":3:", "got 3 fields"},
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, 0.0\n1, 1, 2.0, 0.0\n", ":4:", "must be ≤ 1"},
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, 0.1\n", ":3:", "Sbar of order 0 must be 0"},
      {h + "0, 0, 0.5, 0.0\n", ":2:", "Cbar_00 must be 1"},
      {h + "0, 0, 1.0, 0.0\n1, 0, 0.0, 0.0\n", ":3:", "file ends before (n, m) = (1, 1)"},
      {"0.6378136300E+07, 0.3986004415E+15, 7.2921150E-5, 2, 2, 0, 0.0, 0.0\n" + kRows, ":1:", "fully normalised"},
      {"0.6378136300E+07, -1, 7.2921150E-5, 2, 2, 1, 0.0, 0.0\n" + kRows, ":1:", "GM must be > 0"},
      {"0.6378136300E+07, 0.3986004415E+15, 7.2921150E-5, 1, 1, 1, 0.0, 0.0\n" + kRows, ":1:", "holds degree 1"},
      {"6378136.3, 3.986e14, 7.29e-5\n" + kRows, ":1:", "header"},
      {"# only a comment\n", ":1:", "no header"},
  };
  for (const Case& c : cases) {
    const std::string path = write(c.text);
    const std::string msg = error_of(path);
    EXPECT_NE(msg.find(path + c.line), std::string::npos) << "message: " << msg << "\nfile:\n" << c.text;
    EXPECT_NE(msg.find(c.what), std::string::npos) << "message: " << msg << "\nfile:\n" << c.text;
  }
}

TEST_F(FieldFile, DirectoryMissingFileAndCorruptGzipAreRefused) {
  EXPECT_NE(error_of(dir_.string()).find("not a regular file"), std::string::npos);
  EXPECT_NE(error_of((dir_ / "absent.txt").string()).find("not found"), std::string::npos);
  // A gzip header followed by garbage.
  const std::string bad =
      write(std::string("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10) + "garbage-not-deflate", "bad.txt.gz");
  EXPECT_NE(error_of(bad).find("gzip"), std::string::npos) << error_of(bad);
}

// ---------------------------------------------------------------------------------------------
// The plugin's keys, read from TOML text so that positions are real.

class GravityFieldConfig : public FieldFile {
 protected:
  static void SetUpTestSuite() {
    registry_ = new sailforce::host::PluginRegistry();
    registry_->load(sailforce::host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { delete registry_; }
  // Creates the gravity model from `[[forces]]` lines; returns the ConfigError's message ("" if none).
  std::string create(const std::string& keys) {
    const std::string text = "[[forces]]\nmodel = \"gravity\"\n" + keys;
    const sailforce::ConfigNode root = sailforce::host::read_toml_text(text, "case.toml");
    const sailforce::ConfigNode& table = root.find("forces")->items().at(0);
    sailforce::PluginContext ctx;
    ctx.data_dirs = {fs::path(SAILFORCE_SOURCE_DIR) / "share"};
    ctx.scenario_dir = dir_;
    try {
      registry_->create("gravity", sailforce::ConfigView(&table, "forces[0] (gravity)"), ctx);
    } catch (const sailforce::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static sailforce::host::PluginRegistry* registry_;
};
sailforce::host::PluginRegistry* GravityFieldConfig::registry_ = nullptr;

TEST_F(GravityFieldConfig, ValidFieldSettingsCreate) {
  ASSERT_TRUE(registry_->has_model("gravity"));
  EXPECT_EQ(create("field = \"ggm03s\"\ndegree = 20\norder = 20\n"), "");
  EXPECT_EQ(create("field = \"ggm03s\"\ndegree = 180\n"), "");
  EXPECT_EQ(create("field = \"ggm03s\"\ndegree = 4\norder = 0\n"), "");
}

TEST_F(GravityFieldConfig, BadSettingsNameFileLineAndKey) {
  struct Case {
    std::string keys, where, what;
  };
  const Case cases[] = {
      {"field = \"ggm03s\"\ndegree = 181\n", "case.toml:4: forces[0] (gravity): \"degree\" = 181", "[0, 180]"},
      {"field = \"ggm03s\"\ndegree = -1\n", "case.toml:4: forces[0] (gravity): \"degree\" = -1", "[0, 180]"},
      {"field = \"ggm03s\"\ndegree = 10\norder = 11\n", "case.toml:5: forces[0] (gravity): \"order\" = 11",
       "[0, degree]"},
      {"field = \"ggm03s\"\n", "\"degree\"", "required with field"},
      {"field = \"egm2008\"\ndegree = 4\n", "case.toml:3: forces[0] (gravity): \"field\" = \"egm2008\"", "ggm03s"},
      {"field = \"ggm03s\"\ndegree = 4\nfield_file = \"no-such-field.txt.gz\"\n",
       "case.toml:5: forces[0] (gravity): \"field_file\" = \"no-such-field.txt.gz\"", "file not found"},
      {"field = \"ggm03s\"\ndegree = 4\nj2 = true\n", "case.toml:5: forces[0] (gravity): \"j2\"",
       "not used with field"},
      {"field = \"ggm03s\"\ndegree = 4\nradius_km = 6378.0\n", "case.toml:5: forces[0] (gravity): \"radius_km\"",
       "not used with field"},
      {"degree = 4\n", "case.toml:3: forces[0] (gravity): \"degree\" = 4", "only used with field"},
  };
  for (const Case& c : cases) {
    const std::string msg = create(c.keys);
    EXPECT_NE(msg.find(c.where), std::string::npos) << "keys:\n" << c.keys << "message: " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << "keys:\n" << c.keys << "message: " << msg;
  }
}

TEST_F(GravityFieldConfig, BadFieldFileErrorNamesTheKeyAndTheFileLine) {
  const std::string path = write(kHeader + "0, 0, 1.0, 0.0\n1, 0, 0.0, oops\n");
  const std::string msg = create("field = \"ggm03s\"\ndegree = 2\nfield_file = \"" + path + "\"\n");
  EXPECT_NE(msg.find("case.toml:5: forces[0] (gravity): \"field_file\""), std::string::npos) << msg;
  EXPECT_NE(msg.find(path + ":3: "), std::string::npos) << msg;
}

}  // namespace
