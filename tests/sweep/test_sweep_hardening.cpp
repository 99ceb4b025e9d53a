// Sweeps against hostile and unlucky input (docs/hardening.md, "Sweeps"): command injection
// through names and labels, path escapes, exact case ids and duplicate grid values, the output
// folder lock, failed and missing cases, foreign log lines, validation before anything is
// written, a base scenario with its own PRP model, --jobs bounds, start dates, the median.
// Every sweep here is tiny (1-4 cases of a few minutes of orbit), so the file runs in seconds.
#include <sailforce/host/sweep.hpp>
#include <sailforce/io/files.hpp>

#include "sweep_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <thread>

using namespace sailforce::test;
namespace host = sailforce::host;
using nlohmann::json;

namespace {

const std::string kBase = std::string(SAILFORCE_SOURCE_DIR) + "/share/scenarios/acs3-paper-base.toml";

/// A sweep file: `grid` and `models` as TOML text; a 0.02-day run (about 25 orbit minutes).
struct SweepText {
  std::string name_line = "name = \"t\"\n";
  std::string base = kBase;
  std::string ltans = "[6.0]";
  std::string starts = "[\"2023-01-15T00:00:00\"]";
  std::string laws = "[\"orbit-raising\"]";
  std::string models = "[models.none]\n";
  std::string reference;
  std::string propagation = "duration_days = 0.02\nrel_tol = 1e-9\n";
  std::string text() const {
    std::string s = name_line + "base_scenario = \"" + base + "\"\n";
    if (!reference.empty()) s += "reference = \"" + reference + "\"\n";
    s += "[grid]\nltan_h = " + ltans + "\nstart_utc = " + starts + "\nlaws = " + laws + "\n" + models;
    if (!propagation.empty()) s += "[propagation]\n" + propagation;
    return s;
  }
};

fs::path write(const fs::path& f, const std::string& text) {
  std::ofstream(f, std::ios::binary) << text;
  return f;
}

/// load_sweep's ConfigError message, or "" when the sweep loads.
std::string load_error(const fs::path& f) {
  try {
    (void)host::load_sweep(f);
  } catch (const sailforce::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> sweep_args(const fs::path& file, const std::vector<std::string>& more) {
  std::vector<std::string> a = {SAILPROP_EXE, "--log-level", "warn", "sweep", file.string()};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

json read_json(const fs::path& f) { return json::parse(read_text(f)); }

std::set<std::string> listing(const fs::path& d) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(d)) out.insert(e.path().filename().string());
  return out;
}

bool exists_below(const fs::path& d, const std::string& name) {
  for (const auto& e : fs::recursive_directory_iterator(d))
    if (e.path().filename() == name) return true;
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. Command injection

TEST(SweepInjection, QuotesInTheFileNameAndSweepNameRunNothing) {
  const fs::path dir = fresh_dir("inject_name");
  // The sweep name defaults to the file stem; a second one has it in `name` (also the plot title).
  SweepText a;
  a.name_line = "";
  const fs::path f1 = write(dir / "x'; touch PWNED; echo '.toml", a.text());
  SweepText b;
  b.name_line = "name = \"n'; system('touch PWNED'); print '\"\n";
  const fs::path f2 = write(dir / "b.toml", b.text());
  for (const fs::path& f : {f1, f2}) {
    ASSERT_EQ(run(sweep_args(f, {}), dir / "log.txt", dir), 0) << read_text(dir / "log.txt");
    EXPECT_FALSE(exists_below(dir, "PWNED")) << f;
  }
  const fs::path out2 = dir / "results" / "n'; system('touch PWNED'); print '";
  ASSERT_TRUE(fs::exists(out2 / "fig3.gp"));
  const std::string gp = read_text(out2 / "fig3.gp");
  // The name, quoted as a gnuplot literal (quotes doubled), titles the plots.
  EXPECT_NE(gp.find("title 'n''; system(''touch PWNED''); print ''' noenhanced"), std::string::npos) << gp;
  EXPECT_TRUE(fs::exists(dir / "results" / "x'; touch PWNED; echo '" / "cases.csv"));
  fs::remove_all(dir);
}

TEST(SweepInjection, LabelsOutsideTheSafeSetAreRefusedWithFileLineAndLabel) {
  const fs::path dir = fresh_dir("inject_label");
  const std::vector<std::string> labels = {
      "x' . system('touch PWNED') . '", "a,b", "../up", "a b", "a/b", "semi;colon", "tab\\there", "", "ünï"};
  for (const auto& label : labels) {
    SweepText s;
    s.models = "[models.none]\n[models.\"" + label + "\"]\nmodel = \"prp.spherical.ideal\"\n";
    const fs::path f = write(dir / "labels.toml", s.text());
    const std::string e = load_error(f);
    EXPECT_NE(e.find(f.string() + ":"), std::string::npos) << label << ": " << e;
    EXPECT_NE(e.find("[A-Za-z0-9._-]+"), std::string::npos) << label << ": " << e;
    if (label.find('\\') == std::string::npos) {
      EXPECT_NE(e.find("\"" + label + "\""), std::string::npos) << e;
    }
  }
  // Through sailprop: refused (exit 2), nothing executed, no folder.
  SweepText s;
  s.models = "[models.none]\n[models.\"x' . system('touch PWNED') . '\"]\nmodel = \"prp.spherical.ideal\"\n";
  const fs::path f = write(dir / "evil.toml", s.text());
  EXPECT_EQ(run(sweep_args(f, {}), dir / "log.txt", dir), 2);
  EXPECT_NE(read_text(dir / "log.txt").find("label"), std::string::npos) << read_text(dir / "log.txt");
  EXPECT_FALSE(exists_below(dir, "PWNED"));
  EXPECT_FALSE(fs::exists(dir / "results"));
  // Law names name files too.
  SweepText l;
  l.laws = "[\"orbit-raising\", \"../x\"]";
  EXPECT_NE(load_error(write(dir / "law.toml", l.text())).find("[A-Za-z0-9._-]+"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SweepInjection, NoShellIsStartedAnywhereInTheProduct) {
  // No std::system or popen in the product's sources (processes start through io::run_program).
  std::vector<std::string> hits;
  for (const char* top : {"core", "apps", "plugins"})
    for (const auto& e : fs::recursive_directory_iterator(fs::path(SAILFORCE_SOURCE_DIR) / top)) {
      const auto ext = e.path().extension();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cc") continue;
      const std::string t = read_text(e.path());
      for (const char* bad : {"std::system(", "popen(", " system(\""})
        if (t.find(bad) != std::string::npos) hits.push_back(e.path().string() + ": " + bad);
    }
  EXPECT_TRUE(hits.empty()) << hits.front();
}

// ---------------------------------------------------------------------------------------------
// 2. Path escapes, planted links, CSV fields

TEST(SweepNames, NamesThatAreNoFolderNameAreRefused) {
  const fs::path dir = fresh_dir("names");
  for (const std::string name : {"../x", "..", ".", "a/b", "x\\ny", "", "/abs", "back\\\\slash"}) {
    SweepText s;
    s.name_line = "name = \"" + name + "\"\n";
    const fs::path f = write(dir / "n.toml", s.text());
    const std::string e = load_error(f);
    EXPECT_NE(e.find(f.string() + ":1: \"name\""), std::string::npos) << name << ": " << e;
  }
  // Through sailprop, in a scratch working directory: no folder appears outside results/.
  SweepText s;
  s.name_line = "name = \"../escaped\"\n";
  const fs::path work = dir / "work";
  fs::create_directories(work);
  EXPECT_EQ(run(sweep_args(write(dir / "e.toml", s.text()), {}), dir / "log.txt", work), 2);
  EXPECT_FALSE(fs::exists(work / "escaped"));
  EXPECT_FALSE(fs::exists(work / "results"));
  fs::remove_all(dir);
}

TEST(SweepNames, PlantedLinksAreReplacedNotFollowed) {
  const fs::path dir = fresh_dir("links");
  const fs::path out = dir / "out", victim = dir / "victim.txt";
  write(victim, "precious");
  fs::create_directories(out);
  for (const char* f : {"cases.csv", "summary.json.tmp", "summary.json", "errors.csv", "fig3.gp", "gnuplot.log",
                        "band_orbit-raising_ideal.csv", ".lock"})
    fs::create_symlink(victim, out / f);
  SweepText s;
  s.models = "[models.none]\n[models.ideal]\nmodel = \"prp.spherical.ideal\"\n";
  const fs::path f = write(dir / "s.toml", s.text());
  // A planted .lock link is refused (never followed); without it the sweep writes over the others.
  EXPECT_NE(run(sweep_args(f, {"-o", out.string()}), dir / "log.txt"), 0);
  fs::remove(out / ".lock");
  ASSERT_EQ(run(sweep_args(f, {"-o", out.string()}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  EXPECT_EQ(read_text(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(out / "cases.csv"));
  EXPECT_EQ(read_csv(out / "cases.csv").size(), 2u);
  fs::remove_all(dir);
}

TEST(SweepNames, MessagesWithCommasAndQuotesStayOneCsvField) {
  // Every case stops at max_steps: its message (with commas) is quoted in cases.csv.
  const fs::path dir = fresh_dir("csv");
  SweepText s;
  s.propagation += "max_steps = 3\n";
  s.ltans = "[6.0, 18.0]";
  const fs::path out = dir / "out";
  EXPECT_EQ(run(sweep_args(write(dir / "s.toml", s.text()), {"-o", out.string()}), dir / "log.txt"), 3);
  const auto rows = read_csv(out / "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  std::map<std::string, std::string> logged;
  std::ifstream in(out / "cases.jsonl");
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) logged[json::parse(line)["id"]] = json::parse(line)["message"];
  for (const auto& r : rows) {
    EXPECT_EQ(r.count("__fields"), 0u) << r.at("case_id");
    EXPECT_EQ(r.at("status"), "max_steps");
    EXPECT_FALSE(r.at("message").empty());
    EXPECT_EQ(r.at("message"), logged.at(r.at("case_id")));
  }
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 3. Case ids and duplicate grid values

TEST(SweepCaseIds, LtansInTheSameMinuteAreDistinctCasesAndAllRun) {
  const fs::path dir = fresh_dir("ids");
  SweepText s;
  s.ltans = "[6.0, 6.004]";
  const fs::path f = write(dir / "s.toml", s.text());
  const auto cases = host::expand_cases(host::load_sweep(f));
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_NE(cases[0].id, cases[1].id);
  EXPECT_NE(cases[1].id.find("ltan=06.004|"), std::string::npos) << cases[1].id;
  EXPECT_NE(cases[0].id.find("ltan=06|"), std::string::npos) << cases[0].id;
  const fs::path out = dir / "out";
  ASSERT_EQ(run(sweep_args(f, {"-o", out.string(), "-j", "2"}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  EXPECT_EQ(count_lines(out / "cases.jsonl"), 2u);
  const auto rows = read_csv(out / "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("ltan_h"), "6");
  EXPECT_EQ(rows[1].at("ltan_h"), "6.004");
  EXPECT_EQ(read_json(out / "summary.json")["cases_completed"], 2);
  fs::remove_all(dir);
}

TEST(SweepCaseIds, IdsAreExactForCloseAndGeneratedLtans) {
  for (double v : {0.0, 6.0, 6.004, 0.1, 0.30000000000000004, 23.999999999999996, 1e-7, 12.5})
    EXPECT_EQ(std::stod(host::exact_decimal(v)), v) << host::exact_decimal(v);
  const fs::path dir = fresh_dir("ids_gen");
  SweepText s;
  s.ltans = "[0.3, 0.30000000000000004, 6.0000000001, 6.0]";
  const auto cases = host::expand_cases(host::load_sweep(write(dir / "s.toml", s.text())));
  std::set<std::string> ids;
  for (const auto& c : cases) ids.insert(c.id);
  EXPECT_EQ(ids.size(), 4u);
  s.ltans = "{ start = 0.0, step = 0.1, count = 240 }";
  std::set<std::string> ids2;
  for (const auto& c : host::expand_cases(host::load_sweep(write(dir / "s.toml", s.text())))) ids2.insert(c.id);
  EXPECT_EQ(ids2.size(), 240u);
  fs::remove_all(dir);
}

TEST(SweepCaseIds, DuplicateGridValuesAreRefusedNamingFileKeyAndValue) {
  const fs::path dir = fresh_dir("dups");
  struct Case {
    std::string ltans, starts, laws, key, value;
  };
  const std::string d1 = "\"2023-01-15T00:00:00\"";
  const std::vector<Case> cases = {
      {"[6.0, 6.0]", "[" + d1 + "]", "[\"orbit-raising\"]", "ltan_h", "6"},
      {"[6, 12.0, 6.0]", "[" + d1 + "]", "[\"orbit-raising\"]", "ltan_h", "6"},
      {"[6.0]", "[" + d1 + ", " + d1 + "]", "[\"orbit-raising\"]", "start_utc", d1},
      {"[6.0]", "[" + d1 + ", \"2023-01-15\"]", "[\"orbit-raising\"]", "start_utc", "\"2023-01-15\""},
      {"[6.0]", "[" + d1 + ", \"2023-01-15T00:00:00.000Z\"]", "[\"orbit-raising\"]", "start_utc", "00.000Z"},
      {"[6.0]", "[" + d1 + "]", "[\"orbit-raising\", \"inclination-change\", \"orbit-raising\"]", "laws",
       "\"orbit-raising\""},
  };
  for (const auto& c : cases) {
    SweepText s;
    s.ltans = c.ltans;
    s.starts = c.starts;
    s.laws = c.laws;
    const fs::path f = write(dir / "dup.toml", s.text());
    const std::string e = load_error(f);
    EXPECT_NE(e.find(f.string() + ":"), std::string::npos) << e;
    EXPECT_NE(e.find("\"" + c.key + "\""), std::string::npos) << e;
    EXPECT_NE(e.find(c.value), std::string::npos) << e;
    EXPECT_NE(e.find("may appear once"), std::string::npos) << e;
  }
  // The same model label twice: the TOML itself is refused (a table defined twice).
  SweepText s;
  s.models = "[models.none]\n[models.none]\n";
  EXPECT_NE(load_error(write(dir / "dup.toml", s.text())).find("dup.toml:"), std::string::npos);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 4. The output folder lock

TEST(SweepLock, ASecondSweepIntoARunningSweepsFolderFailsAtOnce) {
  const fs::path dir = fresh_dir("lock");
  SweepText s;
  s.ltans = "[0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0, 21.0]";
  s.propagation = "duration_days = 1.0\nrel_tol = 1e-11\n";  // about a second per case, one job
  const fs::path f = write(dir / "s.toml", s.text()), out = dir / "out";
  // First process: the sweep, one job.
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string log = (dir / "first.log").string();
    ::freopen(log.c_str(), "w", stdout);
    ::freopen(log.c_str(), "a", stderr);
    ::execl(SAILPROP_EXE, SAILPROP_EXE, "--log-level", "warn", "sweep", f.c_str(), "-j", "1", "-o", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // sweep.json is written under the lock: from then on the first sweep holds the folder.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "sweep.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto t0 = std::chrono::steady_clock::now();
  const int second = run(sweep_args(f, {"--resume", "-o", out.string()}), dir / "second.log");
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_text(dir / "first.log");
  EXPECT_EQ(second, 2) << read_text(dir / "second.log");
  EXPECT_NE(read_text(dir / "second.log").find(out.string()), std::string::npos) << read_text(dir / "second.log");
  EXPECT_NE(read_text(dir / "second.log").find("in use"), std::string::npos) << read_text(dir / "second.log");
  EXPECT_LT(took, 30.0);
  // The first sweep's log is whole: every case once.
  EXPECT_EQ(count_lines(out / "cases.jsonl"), 8u);
  EXPECT_EQ(read_json(out / "summary.json")["cases_completed"], 8);
  fs::remove_all(dir);
}

TEST(SweepLock, AFolderLockedByAnotherProcessIsRefusedAndLeftAlone) {
  const fs::path dir = fresh_dir("lock2");
  const fs::path f = write(dir / "s.toml", SweepText{}.text()), out = dir / "out";
  fs::create_directories(out);
  write(out / "cases.jsonl", "");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // a stand-in for a running sweep (or sailprop-mpi coordinator): holds the lock
    sailforce::io::DirLock lock(out);
    (void)!::write(ready[1], "x", 1);
    ::pause();
    ::_exit(0);
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(run(sweep_args(f, {"--resume", "-o", out.string()}), dir / "log.txt"), 2);
  EXPECT_NE(read_text(dir / "log.txt").find(out.string()), std::string::npos) << read_text(dir / "log.txt");
  EXPECT_EQ(read_text(out / "cases.jsonl"), "");
  EXPECT_FALSE(fs::exists(out / "sweep.json"));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 5. Failed and missing cases

TEST(SweepFailures, FailedCasesAreListedCountedAndExitNonZero) {
  // Model "bad" returns NaN after 50 evaluations (tests/bad_plugins): model_error; "none" completes.
  const fs::path dir = fresh_dir("fail");
  SweepText s;
  s.ltans = "[6.0, 18.0]";
  s.models = "[models.none]\n[models.bad]\nmodel = \"fault.nan\"\nafter_calls = 50\n";
  s.reference = "none";
  const fs::path f = write(dir / "s.toml", s.text()), out = dir / "out";
  std::vector<std::string> args = {SAILPROP_EXE, "--log-level", "warn", "--plugin-dir", SAILFORCE_BAD_PLUGIN_DIR,
                                   "sweep",      f.string(),    "-o",   out.string()};
  EXPECT_EQ(run(args, dir / "log.txt"), 3) << read_text(dir / "log.txt");
  const json sum = read_json(out / "summary.json");
  EXPECT_EQ(sum["cases_total"], 4);
  EXPECT_EQ(sum["cases_completed"], 2);
  EXPECT_EQ(sum["cases_failed"], 2);
  EXPECT_EQ(sum["cases_missing"], 0);
  EXPECT_EQ(sum["failed_cases"].size(), 2u);
  EXPECT_EQ(sum["errors"]["orbit-raising"]["bad"]["n"], 0);  // failed cases stay out of the statistics
  EXPECT_EQ(sum["errors"]["orbit-raising"]["none"]["n"], 2);
  const auto rows = read_csv(out / "cases.csv");
  ASSERT_EQ(rows.size(), 4u);
  std::size_t bad = 0;
  for (const auto& r : rows) {
    EXPECT_EQ(r.count("__fields"), 0u);
    if (r.at("model") == "bad") {
      ++bad;
      EXPECT_EQ(r.at("status"), "model_error");
      EXPECT_NE(r.at("message").find("fault.nan"), std::string::npos) << r.at("message");
    } else {
      EXPECT_EQ(r.at("status"), "completed");
    }
  }
  EXPECT_EQ(bad, 2u);
  for (const auto& e : read_csv(out / "errors.csv")) EXPECT_NE(e.at("model"), "bad");
  EXPECT_NE(read_text(dir / "log.txt").find("2 failed and 0 missing"), std::string::npos) << read_text(dir / "log.txt");
  fs::remove_all(dir);
}

TEST(SweepFailures, ReportsCountMissingAndErroredCasesAndKeepThemOutOfTheStatistics) {
  // write_sweep_reports on a hand-made log: 4 cases, one completed pair, one error now, one missing.
  const fs::path dir = fresh_dir("missing");
  SweepText s;
  s.ltans = "[6.0, 18.0]";
  s.models = "[models.ref]\n[models.m]\nmodel = \"prp.spherical.ideal\"\n";
  s.reference = "ref";
  const auto spec = host::load_sweep(write(dir / "s.toml", s.text()));
  const auto cases = host::expand_cases(spec);  // model outermost: m 6, m 18, ref 6, ref 18
  ASSERT_EQ(cases.size(), 4u);
  host::CaseLog log;
  log.results.resize(4);
  for (std::size_t i : {0, 2}) {
    host::CaseResult r;
    r.c = cases[i];
    r.status = "completed";
    r.initial_altitude_km = 700;
    r.final_altitude_km = r.c.model == "ref" ? 710 : 709;
    log.results[i] = r;
  }
  log.done = 2;
  const std::map<std::string, std::string> errors = {{cases[1].id, "scenario error, with \"quotes\""}};
  host::SweepCounts n;
  const std::string table = host::write_sweep_reports(spec, dir, log, errors, 1.0, &n);
  EXPECT_EQ(n.total, 4u);
  EXPECT_EQ(n.completed, 2u);
  EXPECT_EQ(n.failed, 1u);
  EXPECT_EQ(n.missing, 1u);
  EXPECT_NE(table.find("1 failed and 1 missing"), std::string::npos) << table;
  const auto rows = read_csv(dir / "cases.csv");
  ASSERT_EQ(rows.size(), 4u);
  std::map<std::string, std::map<std::string, std::string>> by_id;
  for (const auto& r : rows) by_id[r.at("case_id")] = r;
  EXPECT_EQ(by_id.at(cases[1].id).at("status"), "error");
  EXPECT_EQ(by_id.at(cases[1].id).at("message"), "scenario error, with \"quotes\"");
  EXPECT_EQ(by_id.at(cases[3].id).at("status"), "missing");
  const json sum = read_json(dir / "summary.json");
  EXPECT_EQ(sum["cases_missing"], 1);
  EXPECT_EQ(sum["errors"]["orbit-raising"]["m"]["n"], 1);
  EXPECT_NEAR(sum["errors"]["orbit-raising"]["m"]["max_percent"].get<double>(), 10.0, 1e-9);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 6. Foreign and duplicate log lines

TEST(SweepLog, ForeignLinesAreIgnoredWithAWarningAndTheLastDuplicateWins) {
  const fs::path dir = fresh_dir("foreign");
  SweepText s;
  s.ltans = "[6.0, 18.0]";
  const fs::path f = write(dir / "s.toml", s.text()), out = dir / "out";
  ASSERT_EQ(run(sweep_args(f, {"-o", out.string()}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  std::vector<std::string> lines;
  {
    std::ifstream in(out / "cases.jsonl");
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ASSERT_EQ(lines.size(), 2u);
  json foreign = json::parse(lines[0]);
  foreign["id"] = "ltan=07|start=2023-01-15T00:00:00|law=orbit-raising|model=none";
  json again = json::parse(lines[1]);
  again["final_altitude_km"] = 12345.0;
  std::ofstream(out / "cases.jsonl", std::ios::app) << foreign.dump() << "\n" << again.dump() << "\n";
  ASSERT_EQ(run(sweep_args(f, {"--resume", "-o", out.string()}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  const std::string log = read_text(dir / "log.txt");
  EXPECT_NE(log.find("1 line(s)"), std::string::npos) << log;
  EXPECT_NE(log.find("2 of 2 cases done (2 before, 0 now, 0 failed)"), std::string::npos) << log;
  const auto rows = read_csv(out / "cases.csv");
  ASSERT_EQ(rows.size(), 2u);
  bool last_won = false;
  for (const auto& r : rows) last_won = last_won || r.at("final_altitude_km") == "12345.000000000";
  EXPECT_TRUE(last_won);
  EXPECT_EQ(read_json(out / "summary.json")["cases_done"], 2);
  EXPECT_EQ(read_json(out / "summary.json")["log_lines_ignored"], 1);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 7. Validation before anything is written

TEST(SweepValidation, AFailingSweepWritesNothingAndAFixedOneRunsPlainly) {
  const fs::path dir = fresh_dir("validate");
  std::string base_text = read_text(kBase);
  base_text.replace(base_text.find("inclination_deg = 98.2490"), 25, "inclination_deg = 981.0");
  const fs::path bad_base = write(dir / "bad-base.toml", base_text);
  std::vector<std::pair<std::string, SweepText>> bad;
  SweepText s;
  s.base = bad_base.string();
  bad.push_back({"base scenario", s});
  s = SweepText{};
  s.laws = "[\"orbit-raising\", \"no-such-law\"]";
  bad.push_back({"law", s});
  s = SweepText{};
  s.starts = "[\"2023-01-15T00:00:00\", \"2023-13-45\"]";
  bad.push_back({"date", s});
  s = SweepText{};
  s.models = "[models.none]\n[models.x]\nmodel = \"prp.no-such-model\"\n";
  bad.push_back({"model", s});
  s = SweepText{};
  s.models = "[models.none]\n[models.x]\nmodel = \"prp.spherical.ideal\"\nno_such_key = 3\n";
  bad.push_back({"model key", s});
  s = SweepText{};
  s.propagation = "duration_days = -1\n";
  bad.push_back({"propagation", s});
  s = SweepText{};
  s.starts = "[\"2100-12-20T00:00:00\"]";
  s.propagation = "duration_days = 30.0\n";
  bad.push_back({"run past 2100", s});
  const fs::path fresh = dir / "fresh", existing = dir / "existing";
  fs::create_directories(existing);
  write(existing / "notes.txt", "mine");
  for (const auto& [what, text] : bad) {
    const fs::path f = write(dir / "s.toml", text.text());
    for (const fs::path& out : {fresh, existing}) {
      EXPECT_EQ(run(sweep_args(f, {"-o", out.string()}), dir / "log.txt"), 2) << what << read_text(dir / "log.txt");
      EXPECT_NE(read_text(dir / "log.txt").find("error"), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(fresh)) << what;
    EXPECT_EQ(listing(existing), std::set<std::string>{"notes.txt"}) << what;
  }
  const fs::path f = write(dir / "s.toml", SweepText{}.text());
  EXPECT_EQ(run(sweep_args(f, {"-o", fresh.string()}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  EXPECT_EQ(run(sweep_args(f, {"-o", existing.string()}), dir / "log.txt"), 0) << read_text(dir / "log.txt");
  EXPECT_EQ(read_text(existing / "notes.txt"), "mine");
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 8. A base scenario with a PRP model of its own

TEST(SweepDoublePrp, ABaseScenarioWithItsOwnPrpModelIsRefused) {
  const fs::path dir = fresh_dir("double_prp");
  for (const std::string model : {"prp.spherical.optical", "prp.gridded"}) {
    const fs::path base =
        write(dir / "base-with-prp.toml", read_text(kBase) + "\n[[forces]]\nmodel = \"" + model + "\"\n");
    SweepText s;
    s.base = base.string();
    s.models = "[models.none]\n[models.ideal]\nmodel = \"prp.spherical.ideal\"\n";
    const fs::path f = write(dir / "s.toml", s.text());
    const std::string e = load_error(f);
    EXPECT_NE(e.find(base.string() + ":"), std::string::npos) << e;
    EXPECT_NE(e.find(model), std::string::npos) << e;
    EXPECT_NE(e.find(f.string()), std::string::npos) << e;
    EXPECT_NE(e.find("twice"), std::string::npos) << e;
  }
  // The same model as one of the sweep's (not PRP by name) would be summed twice as well.
  const fs::path base = write(dir / "base-srp.toml", read_text(kBase));
  SweepText s;
  s.base = base.string();
  s.models = "[models.none]\n[models.more]\nmodel = \"srp.optical\"\n";
  EXPECT_NE(load_error(write(dir / "s.toml", s.text())).find("srp.optical"), std::string::npos);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 9. --jobs

TEST(SweepJobs, WorkersAreBoundedByCasesAndMachineAndJobsBelowOneRefused) {
  EXPECT_EQ(host::sweep_worker_count(40000, 2), 2u);
  EXPECT_LE(host::sweep_worker_count(40000, 100000), host::kMaxSweepJobs);
  EXPECT_LE(host::sweep_worker_count(40000, 100000),
            host::kSweepJobsPerCore * std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(host::sweep_worker_count(1, 100), 1u);
  EXPECT_EQ(host::sweep_worker_count(3, 0), 1u);
  EXPECT_THROW(host::sweep_worker_count(0, 10), std::invalid_argument);
  EXPECT_THROW(host::sweep_worker_count(-5, 10), std::invalid_argument);

  const fs::path dir = fresh_dir("jobs");
  SweepText s;
  s.ltans = "[6.0, 18.0]";
  const fs::path f = write(dir / "s.toml", s.text());
  ASSERT_EQ(run(sweep_args(f, {"-j", "40000", "-o", (dir / "many").string()}), dir / "log.txt"), 0)
      << read_text(dir / "log.txt");
  EXPECT_EQ(read_json(dir / "many" / "summary.json")["cases_completed"], 2);
  for (const char* j : {"0", "-3"}) {
    EXPECT_NE(run(sweep_args(f, {"-j", j, "-o", (dir / "none").string()}), dir / "log.txt"), 0) << j;
    EXPECT_NE(read_text(dir / "log.txt").find("jobs"), std::string::npos) << read_text(dir / "log.txt");
    EXPECT_FALSE(fs::exists(dir / "none"));
  }
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 10. Start dates

// The order the cases run in: grid point by grid point, each point's labels together with the
// reference first (wherever it is listed), so that a sweep's rate and ETA are the whole grid's
// from the start; the results do not depend on it.
TEST(SweepOrder, CasesRunGridPointByGridPointReferenceFirst) {
  const fs::path dir = fresh_dir("order");
  SweepText s;
  s.ltans = "[6.0, 12.0, 18.0]";
  s.models =
      "[models.none]\n[models.z]\nmodel = \"prp.spherical.ideal\"\n[models.b]\nmodel = \"prp.spherical.ideal\"\n";
  s.reference = "z";
  const host::SweepSpec spec = host::load_sweep(write(dir / "s.toml", s.text()));
  const host::SweepPlan plan = host::prepare_sweep_dir(spec, dir / "out", false);
  ASSERT_EQ(plan.todo.size(), 9u);
  std::vector<std::string> labels = {"z"};  // the reference, then the others in the sweep's order
  for (const auto& m : spec.models)
    if (m.label != "z") labels.push_back(m.label);
  ASSERT_EQ(labels.size(), 3u);
  ASSERT_NE(spec.models.front().label, "z");  // the reference is not first of its own accord
  for (std::size_t p = 0; p < plan.todo.size(); ++p) {
    const host::SweepCase& c = plan.cases[plan.todo[p]];
    EXPECT_EQ(c.model, labels[p % 3]) << "position " << p << ": " << c.id;
    EXPECT_EQ(c.ltan_h, 6.0 * (1 + p / 3)) << "position " << p << ": " << c.id;
  }
  fs::remove_all(dir);
}

TEST(SweepDates, BadStartDatesNameFileLineKeyAndValue) {
  const fs::path dir = fresh_dir("dates");
  const std::vector<std::string> bad = {
      "\"2023-02-30T00:00:00\"", "\"not a date\"",          "\"2023-01-15T25:00:00\"",       "\"2101-01-01T00:00:00\"",
      "\"1959-12-31\"",          "\"2023-01-15 00:00:00\"", "\"2023-01-15T00:00:00+01:00\"", "12"};
  for (const auto& v : bad) {
    SweepText s;
    s.starts = "[\n  \"2023-01-15T00:00:00\",\n  " + v + ",\n]";
    const fs::path f = write(dir / "d.toml", s.text());
    const std::string e = load_error(f);
    EXPECT_NE(e.find(f.string() + ":7: grid: \"start_utc\"[1] = " + v), std::string::npos) << v << ": " << e;
  }
  // A huge value is clipped in the message.
  SweepText s;
  s.starts = "[\"" + std::string(100000, '9') + "\"]";
  const std::string e = load_error(write(dir / "d.toml", s.text()));
  EXPECT_NE(e.find("\"start_utc\"[0]"), std::string::npos);
  EXPECT_LT(e.size(), 2000u) << e.size();
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// 11. The median

TEST(SweepMedian, EvenCountsTakeTheMeanOfTheMiddleTwo) {
  EXPECT_DOUBLE_EQ(host::median({1, 2, 3, 10}), 2.5);
  EXPECT_DOUBLE_EQ(host::median({10, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(host::median({1, 2, 3}), 2.0);
  EXPECT_DOUBLE_EQ(host::median({5}), 5.0);
  EXPECT_DOUBLE_EQ(host::median({4, 2}), 3.0);
  EXPECT_TRUE(std::isnan(host::median({})));
}

TEST(SweepMedian, TheReportsMedianIsTheHandComputedOne) {
  // Reference 700 → 710 km at each of 4 LTANs; the model ends 0.1, 0.2, 0.3 and 1.0 km short:
  // ε_rel = 1, 2, 3 and 10 %, so the median is (2 + 3) / 2 = 2.5 %.
  const fs::path dir = fresh_dir("median");
  SweepText s;
  s.ltans = "[0.0, 6.0, 12.0, 18.0]";
  s.models = "[models.ref]\n[models.m]\nmodel = \"prp.spherical.ideal\"\n";
  s.reference = "ref";
  const auto spec = host::load_sweep(write(dir / "s.toml", s.text()));
  const auto cases = host::expand_cases(spec);
  host::CaseLog log;
  const double short_km[] = {0.1, 0.2, 0.3, 1.0};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    host::CaseResult r;
    r.c = cases[i];
    r.status = "completed";
    r.initial_altitude_km = 700;
    r.final_altitude_km = r.c.model == "ref" ? 710 : 710 - short_km[i % 4];
    log.results.push_back(r);
  }
  log.done = cases.size();
  (void)host::write_sweep_reports(spec, dir, log, {}, 0.0);
  const json m = read_json(dir / "summary.json")["errors"]["orbit-raising"]["m"];
  EXPECT_EQ(m["n"], 4);
  EXPECT_NEAR(m["median_percent"].get<double>(), 2.5, 1e-9);
  EXPECT_NEAR(m["min_percent"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(m["max_percent"].get<double>(), 10.0, 1e-9);
  fs::remove_all(dir);
}
