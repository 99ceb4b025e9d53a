// TOML inputs as an attacker writes them (docs/hardening.md, "Hostile input
// files"): nesting far deeper than any scenario (which overflowed the stack
// with SIGSEGV), and scenario and sweep files that are FIFOs, devices,
// directories or too large (which blocked forever or filled memory). Each case
// runs in a forked child with an alarm, so a regression fails the test (killed
// by a signal, or hung) instead of killing or blocking the test binary.
#include <sailforce/config.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/host/sweep.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/plugin_context.hpp>

#include <child_process.hpp>

#include "flux_config.hpp"  // plugins/prp_spherical_common

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;
using sailforce::ConfigError;
using sailforce::host::kMaxTomlNesting;
using sailforce::host::read_toml_file;
using sailforce::host::read_toml_text;
using sailforce::test::run_in_child;

#define EXPECT_CONTAINS(haystack, needle)                          \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
      << "message: " << (haystack) << "\nwanted: " << (needle)

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}
// "a.a.a" with n parts.
std::string dotted(int n) { return "a" + repeat(".a", n - 1); }

// One way of nesting: the text whose deepest table, array or value lies `depth`
// levels below the root (root = 0, `a = 1` = 1), after two comment lines, so
// errors must say line 3.
struct Form {
  const char* name;
  std::string (*text)(int depth);
};
const std::string kPreamble = "# two lines before the deep one\n\n";
const std::vector<Form> kForms = {
    {"dotted key", [](int d) { return kPreamble + dotted(d) + " = 1\n"; }},
    {"table header", [](int d) { return kPreamble + "[" + dotted(d) + "]\n"; }},
    // [[a.a]]: the array at depth 2, its element table at 3.
    {"array-of-tables header", [](int d) { return kPreamble + "[[" + dotted(d - 1) + "]]\n"; }},
    // x = {a = {a = 1}}: x at 1, each inline table one deeper, 1 at d.
    {"inline table",
     [](int d) { return kPreamble + "x = " + repeat("{a = ", d - 1) + "1" + repeat("}", d - 1) + "\n"; }},
    // x = [[[]]]: the innermost array at d.
    {"nested arrays", [](int d) { return kPreamble + "x = " + repeat("[", d) + repeat("]", d) + "\n"; }},
    {"nested arrays with a value",
     [](int d) { return kPreamble + "x = " + repeat("[", d - 1) + "7" + repeat("]", d - 1) + "\n"; }},
    // Dotted keys inside inline tables: x.y = {b.c = {d.e = 1}}, two levels per
    // table.
    {"dotted keys in inline tables",
     [](int d) {
       // x.y (a table) at 2, each {k.k = two deeper; [] at d (d even), or [1]
       // with 1 at d (d odd).
       const int pairs = (d - 2) / 2;
       return kPreamble + "x.y = " + repeat("{k.k = ", pairs) + (d % 2 ? "[1]" : "[]") + repeat("}", pairs) + "\n";
     }},
    // A header, then a dotted key whose value is an inline table holding an
    // array.
    {"header then dotted key then inline table",
     [](int d) {
       const int header = d - 4;  // [..] at header, b.c at +2, {e = at +1 (the array), 1 at +1
       return kPreamble + "[" + dotted(header) + "]\nb.c = {e = [1]}\n";
     }},
};

// The error of read_toml_text in a child (so a stack overflow is a failed test,
// not a crash).
sailforce::test::ChildOutcome parse_in_child(const std::string& text) {
  return run_in_child([&] {
    (void)read_toml_text(text, "deep.toml");
    return std::string("parsed");
  });
}

TEST(TomlNesting, TwentyThousandLevelsAreAnErrorNamingFileAndLine) {
  for (const Form& f : kForms) {
    SCOPED_TRACE(f.name);
    const std::string text = f.text(20000);
    const auto r = parse_in_child(text);
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_EQ(r.exit_code, 1) << r.describe();
    // The form "header then dotted key" is deep from its header on, line 3.
    EXPECT_CONTAINS(r.message, "deep.toml:3: ");
    EXPECT_CONTAINS(r.message, "nested deeper than 64 levels");
    EXPECT_LT(r.message.size(), 600u) << "the 40 KB key must be clipped: " << r.message.substr(0, 600);
  }
}

TEST(TomlNesting, TwoHundredThousandLevelsDoNotReachTheParser) {
  // toml++ itself overflows the stack at this depth (its tree is built and
  // freed recursively).
  for (const Form& f : kForms) {
    SCOPED_TRACE(f.name);
    const auto r = parse_in_child(f.text(200000));
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_CONTAINS(r.message, "nested deeper than 64 levels");
  }
}

TEST(TomlNesting, TheLimitIsSixtyFourLevelsForEveryForm) {
  ASSERT_EQ(kMaxTomlNesting, 64);
  for (const Form& f : kForms) {
    SCOPED_TRACE(f.name);
    EXPECT_NO_THROW((void)read_toml_text(f.text(64), "ok.toml")) << f.text(64);
    EXPECT_NO_THROW((void)read_toml_text(f.text(63), "ok.toml"));
    try {
      (void)read_toml_text(f.text(65), "deep.toml");
      ADD_FAILURE() << "65 levels accepted:\n" << f.text(65);
    } catch (const ConfigError& e) {
      EXPECT_CONTAINS(e.what(), "deep.toml:");
      EXPECT_CONTAINS(e.what(), "nested deeper than 64 levels");
    }
  }
}

TEST(TomlNesting, ArraysOfTablesUnderArraysOfTablesCountEveryLevel) {
  // [[a]] [[a.a]] ...: each header adds an array and its element (2 levels)
  // while its text has one more part: the conversion counts the real depth.
  auto chain = [](int headers, bool with_key) {
    std::string t;
    for (int k = 1; k <= headers; ++k) t += "[[" + dotted(k) + "]]\n";
    return t + (with_key ? "x = 1\n" : "");
  };
  EXPECT_NO_THROW((void)read_toml_text(chain(32, false), "aot.toml"));  // element at 64
  try {
    (void)read_toml_text(chain(32, true), "aot.toml");  // x at 65, line 33
    ADD_FAILURE() << "65 levels accepted";
  } catch (const ConfigError& e) {
    EXPECT_CONTAINS(e.what(), "aot.toml:33: ");
    EXPECT_CONTAINS(e.what(), "a[0].a[0]");
    EXPECT_CONTAINS(e.what(), "nested deeper than 64 levels");
  }
}

TEST(TomlNesting, BracketsAndDotsInStringsAndCommentsDoNotCount) {
  const std::string deep = repeat("[", 500) + repeat(".", 500) + repeat("{", 500);
  const std::vector<std::string> texts = {
      "s = \"" + deep + "\"\n",
      "s = '" + deep + "'\n",
      "s = \"\"\"\n" + deep + "\n\"\"\"\n",
      "s = '''\n" + deep + "\n'''\n",
      "s = \"\\\"" + deep + "\"\n",  // an escaped quote does not end the string
      "# " + deep + "\nx = 1\n",
      "\"" + deep + "\" = 1\n",  // a quoted key: one part
      "x = [1.5, 2.5, " + repeat("3.25, ", 500) + "4.5]\n",
      "x = [\n" + repeat("  [1.5],  # [[[\n", 200) + "]\n",
      "t = 1979-05-27T07:32:00.999Z\nu = [" + repeat("{a.b = 1.5}, ", 200) + "]\n",
  };
  for (const std::string& t : texts) EXPECT_NO_THROW((void)read_toml_text(t, "strings.toml")) << t.substr(0, 80);
}

TEST(TomlNesting, ADeepFileNamesItsPathAndTheScenarioLoaderRefusesIt) {
  const fs::path d = fs::temp_directory_path() / ("sailforce-toml-deep-" + std::to_string(::getpid()));
  fs::create_directories(d);
  const fs::path p = d / "deep.toml";
  std::ofstream(p) << "name = \"x\"\n[" << dotted(20000) << "]\n";
  const auto r = run_in_child([&] {
    (void)sailforce::host::load_scenario(p);
    return std::string("loaded");
  });
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_CONTAINS(r.message, p.string() + ":2: [a.a.a");
  EXPECT_CONTAINS(r.message,
                  "a.a...: nested deeper");  // cut where the limit was passed
  EXPECT_LT(r.message.size(), 400u);
  fs::remove_all(d);
}

// ---- files that are not regular, or too big ----

class TomlFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sailforce-toml-files-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Reads `p` in a child with `reader`; must fail with a ConfigError naming p
  // and `reason`.
  void expect_refused(const std::function<void()>& reader, const fs::path& p, const std::string& reason) {
    const auto r = run_in_child(
        [&] {
          try {
            reader();
          } catch (const ConfigError& e) {
            return std::string("ConfigError: ") + e.what();
          }
          return std::string("read without error");
        },
        {.alarm_s = 10, .address_space_bytes = rlim_t{1} << 30});
    ASSERT_EQ(r.signal, 0) << p << ": " << r.describe();
    EXPECT_CONTAINS(r.message, "ConfigError: ");
    EXPECT_CONTAINS(r.message, p.string());
    EXPECT_CONTAINS(r.message, reason);
  }

  fs::path dir_;
};

TEST_F(TomlFiles, ScenarioThatIsNotARegularFileOrTooBigIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path link = dir_ / "link-to-fifo.toml";
  fs::create_symlink(fifo, link);
  const fs::path big = dir_ / "big.toml";  // sparse: 1 byte over the limit
  { std::ofstream(big) << "x = 1\n"; }
  fs::resize_file(big, sailforce::io::kMaxTextFileBytes + 1);
  const std::vector<std::pair<fs::path, std::string>> cases = {
      {fifo, "FIFO"},
      {link, "FIFO"},
      {"/dev/zero", "character device"},
      {"/dev/null", "character device"},
      {dir_, "directory"},
      {big, "too large"},
      {dir_ / "missing.toml", "cannot read: no such file"},
  };
  for (const auto& [p, reason] : cases) {
    SCOPED_TRACE(p.string());
    expect_refused([&] { (void)sailforce::host::load_scenario(p); }, p, reason);
    expect_refused([&] { (void)read_toml_file(p); }, p, reason);
  }
}

TEST_F(TomlFiles, SweepFileAndItsBaseScenarioThatAreFifosAreRefused) {
  const fs::path fifo = dir_ / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused([&] { (void)sailforce::host::load_sweep(fifo); }, fifo, "FIFO");
  // The base scenario named by a sweep key: the message names the sweep file,
  // line and key too.
  const fs::path sweep = dir_ / "sweep.toml";
  std::ofstream(sweep) << "name = \"s\"\nbase_scenario = \"fifo.toml\"\n";
  expect_refused([&] { (void)sailforce::host::load_sweep(sweep); }, fifo, "FIFO");
  expect_refused([&] { (void)sailforce::host::load_sweep(sweep); }, sweep, "sweep.toml:2: ");
  expect_refused([&] { (void)sailforce::host::load_sweep(sweep); }, sweep, "base_scenario");
  std::ofstream(sweep) << "name = \"s\"\nbase_scenario = \"/dev/zero\"\n";
  expect_refused([&] { (void)sailforce::host::load_sweep(sweep); }, "/dev/zero", "character device");
}

}  // namespace

namespace {

// A map file named by a scenario key: the error is a ConfigError naming the
// scenario file, the line and the key, with the map file's own reason.
TEST_F(TomlFiles, MapFilesNamedByScenarioKeysAreRefusedWithFileLineAndKey) {
  const fs::path fifo = dir_ / "olr.sfmap.gz";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path sparse = dir_ / "huge.sfmap.gz";
  { std::ofstream(sparse) << "x"; }
  fs::resize_file(sparse, std::uintmax_t{1} << 30);  // 1 GiB, sparse
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fifo.string(), "FIFO"},
      {"olr.sfmap.gz", "FIFO"},  // relative: found in the scenario's folder
      {"/dev/zero", "character device"},
      {sparse.string(), "file too large"},
  };
  for (const auto& [value, reason] : cases) {
    SCOPED_TRACE(value);
    const std::string text = "[env]\nflux = \"map-zonal\"\nolr_map = \"" + value + "\"\n";
    const auto r = run_in_child(
        [&] {
          const sailforce::ConfigNode root = read_toml_text(text, "scenario.toml");
          sailforce::PluginContext ctx;
          ctx.scenario_dir = dir_;
          try {
            (void)sailforce::prp_spherical::parse_flux_model(sailforce::ConfigView(root.find("env"), "env"), ctx);
          } catch (const ConfigError& e) {
            return std::string("ConfigError: ") + e.what();
          }
          return std::string("loaded");
        },
        {.alarm_s = 10, .address_space_bytes = rlim_t{1} << 30});
    ASSERT_EQ(r.signal, 0) << r.describe();
    EXPECT_CONTAINS(r.message, "ConfigError: scenario.toml:3: ");
    EXPECT_CONTAINS(r.message, "\"olr_map\"");
    EXPECT_CONTAINS(r.message, reason);
  }
}

}  // namespace
