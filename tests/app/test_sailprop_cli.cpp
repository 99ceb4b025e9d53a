// The sailprop command line against an unlucky user's setup, end to end through the built binary:
// - a plugin folder holding damaged plugin files (a copy cut short, a junk header claiming a 1 GiB
//   symbol table, a FIFO, a directory): every command still runs, `plugins` lists each bad file
//   with its reason, and memory stays bounded (the child runs under RLIMIT_AS);
// - an unknown subcommand is named, with the valid ones;
// - results written to a full disk (/dev/full) are an error, not exit 0.
// The child is started with fork/exec and an argument vector (no shell).
#include <damaged_elf.hpp>
#include <sanitizers.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#ifndef SAILPROP_EXECUTABLE
#error "SAILPROP_EXECUTABLE must name the built sailprop binary"
#endif
#ifndef SAILFORCE_BAD_PLUGIN_DIR
#error "SAILFORCE_BAD_PLUGIN_DIR must name the directory of tests/bad_plugins"
#endif

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
using namespace sailforce::test;

const fs::path kGood = fs::path(SAILFORCE_BAD_PLUGIN_DIR) / "libsailforce_force_test_counter.so";
const fs::path kScenario = fs::path(SAILFORCE_SOURCE_DIR) / "share" / "scenarios" / "two-body-leo.toml";
// Address space of the child: sailprop with every plugin loaded needs well under this; a reader
// that believes a 1 GiB section size does not fit.
constexpr rlim_t kAddressSpaceLimit = 300ull << 20;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack) << "\nwanted: " << (needle)

struct Outcome {
  int exit_code = -1;
  int signal = 0;
  std::string out, err;
  std::string all() const { return "stdout:\n" + out + "\nstderr:\n" + err; }
};

class SailpropCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() / ("sailprop-cli-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override { fs::remove_all(tmp_); }

  /// Runs sailprop with `args`, stdout to `stdout_to` (default: a file read back), stderr to a
  /// file, under the address-space limit.
  Outcome run(const std::vector<std::string>& args, const fs::path& stdout_to = {}) {
    const fs::path out = stdout_to.empty() ? tmp_ / "stdout.txt" : stdout_to, err = tmp_ / "stderr.txt";
    std::vector<std::string> argv_s{SAILPROP_EXECUTABLE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      const int i = ::open("/dev/null", O_RDONLY);
      if (o < 0 || e < 0 || i < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 || ::dup2(i, 0) < 0) ::_exit(126);
      const rlimit lim{kAddressSpaceLimit, kAddressSpaceLimit};
      if (!sailforce::test::kAddressSanitizer && ::setrlimit(RLIMIT_AS, &lim) != 0) ::_exit(126);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    Outcome r;
    int status = 0;
    if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return r;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    if (stdout_to.empty()) r.out = read_bytes(out);
    r.err = read_bytes(err);
    return r;
  }

  /// A plugin folder with damaged files; returns each file's name and a phrase of its reason.
  std::vector<std::pair<std::string, std::string>> make_damaged_folder(const fs::path& dir) {
    fs::create_directories(dir);
    const std::string good = read_bytes(kGood);
    const ElfLayout l = parse_elf(good);
    write_bytes(dir / "libsailforce_force_cut_half.so", good.substr(0, good.size() / 2));
    std::uint64_t last_load_end = 0;
    for (const auto& p : l.ph)
      if (p.p_type == PT_LOAD) last_load_end = std::max<std::uint64_t>(last_load_end, p.p_offset + p.p_filesz);
    write_bytes(dir / "libsailforce_force_cut_load.so", good.substr(0, last_load_end - 1));
    std::string huge = good;
    const int dynsym = l.section(".dynsym");
    poke<std::uint64_t>(huge, l.sh_field(dynsym, offsetof(Elf64_Shdr, sh_size)), 1ull << 30);
    write_bytes(dir / "libsailforce_force_huge_dynsym.so", huge);
    std::vector<std::pair<std::string, std::string>> files = {
        {"libsailforce_force_cut_half.so", "but the file has " + std::to_string(good.size() / 2) + " bytes"},
        {"libsailforce_force_cut_load.so", "but the file has " + std::to_string(last_load_end - 1) + " bytes"},
        {"libsailforce_force_huge_dynsym.so", "(.dynsym) (sh_offset = "},
        {"libsailforce_force_fifo.so", "not a regular file (a FIFO)"},
        {"libsailforce_force_dir.so", "not a regular file (a directory)"}};
    if (const int symtab = l.section(".symtab"); symtab >= 0) {
      std::string s = good;
      poke<std::uint64_t>(s, l.sh_field(symtab, offsetof(Elf64_Shdr, sh_size)), 1ull << 30);
      write_bytes(dir / "libsailforce_force_huge_symtab.so", s);
      files.push_back({"libsailforce_force_huge_symtab.so", "(.symtab) (sh_offset = "});
    }
    // A plugin without the entry point is where the symbol table used to be read: a copy of one
    // whose .symtab claims 1 GiB.
    const std::string no_entry = read_bytes(fs::path(SAILFORCE_BAD_PLUGIN_DIR) / "libsailforce_force_test_no_entry.so");
    const ElfLayout ln = parse_elf(no_entry);
    if (const int symtab = ln.section(".symtab"); symtab >= 0) {
      std::string s = no_entry;
      poke<std::uint64_t>(s, ln.sh_field(symtab, offsetof(Elf64_Shdr, sh_size)), 1ull << 30);
      write_bytes(dir / "libsailforce_force_huge_symtab_no_entry.so", s);
      files.push_back({"libsailforce_force_huge_symtab_no_entry.so", "(.symtab) (sh_offset = "});
    }
    EXPECT_EQ(::mkfifo((dir / "libsailforce_force_fifo.so").c_str(), 0600), 0);
    fs::create_directory(dir / "libsailforce_force_dir.so");
    return files;
  }

  fs::path tmp_;
};

TEST_F(SailpropCli, PluginsListsEachDamagedFileWithItsReasonAndTheGoodOnes) {
  const fs::path dir = tmp_ / "plugins";
  const auto files = make_damaged_folder(dir);
  const Outcome r = run({"--plugin-dir", dir.string(), "plugins"});
  ASSERT_EQ(r.signal, 0) << r.all();
  EXPECT_EQ(r.exit_code, 0) << r.all();
  for (const auto& [name, reason] : files) {
    EXPECT_CONTAINS(r.out, "refused  " + (dir / name).string() + ": file check: ");
    const std::size_t line = r.out.find((dir / name).string() + ": file check: ");
    if (line != std::string::npos) {
      EXPECT_CONTAINS(r.out.substr(line, r.out.find('\n', line) - line), reason);
    }
  }
  EXPECT_CONTAINS(r.out, "loaded   gravity");
}

TEST_F(SailpropCli, PluginsJsonListsEachDamagedFileWithItsReason) {
  const fs::path dir = tmp_ / "plugins";
  const auto files = make_damaged_folder(dir);
  const Outcome r = run({"--plugin-dir", dir.string(), "plugins", "--json"});
  ASSERT_EQ(r.signal, 0) << r.all();
  EXPECT_EQ(r.exit_code, 0) << r.all();
  const json j = json::parse(r.out);
  for (const auto& [name, reason] : files) {
    SCOPED_TRACE(name);
    bool found = false;
    for (const auto& f : j.at("files")) {
      if (f.at("file") != (dir / name).string()) continue;
      found = true;
      EXPECT_EQ(f.at("status"), "refused");
      EXPECT_EQ(f.at("stage"), "file check");
      EXPECT_CONTAINS(f.at("message").get<std::string>(), reason);
    }
    EXPECT_TRUE(found) << r.out;
  }
  bool gravity = false;
  for (const auto& f : j.at("files")) gravity |= f.at("status") == "loaded" && f.at("plugin") == "gravity";
  EXPECT_TRUE(gravity) << r.out;
}

TEST_F(SailpropCli, EvalRunsBesideDamagedPlugins) {
  const fs::path dir = tmp_ / "plugins";
  make_damaged_folder(dir);
  const Outcome r = run({"--plugin-dir", dir.string(), "eval", kScenario.string(), "--json"});
  ASSERT_EQ(r.signal, 0) << r.all();
  EXPECT_EQ(r.exit_code, 0) << r.all();
  EXPECT_EQ(json::parse(r.out).at("models").at(0).at("model"), "gravity");
  EXPECT_CONTAINS(r.err, "libsailforce_force_cut_half.so: file check: truncated ELF");  // the warning
}

TEST_F(SailpropCli, UnknownSubcommandIsNamedWithTheValidOnes) {
  const Outcome r = run({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err,
                  "sailprop: error: unknown subcommand \"frobnicate\"; valid: run, eval, plugins, sweep, plot\n");
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
}

TEST_F(SailpropCli, MisspelledSubcommandGetsTheNearestSpelling) {
  const Outcome r = run({"--plugin-dir", tmp_.string(), "plugns", "--json"});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err,
                  "unknown subcommand \"plugns\"; valid: run, eval, plugins, sweep, plot (did you mean \"plugins\"?)");
}

TEST_F(SailpropCli, PluginOptionsTakeOneValueEach) {
  const Outcome r = run({"--plugin-dir", tmp_.string(), "--plugin-dir", tmp_.string(), "plugins", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.all();
  const json dirs = json::parse(r.out).at("search_dirs");
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_EQ(dirs[0], tmp_.string());
  EXPECT_EQ(dirs[1], tmp_.string());
}

TEST_F(SailpropCli, MissingSubcommandListsTheValidOnes) {
  const Outcome r = run({});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "sailprop: error: a subcommand is required; valid: run, eval, plugins, sweep, plot");
}

TEST_F(SailpropCli, UnknownSubcommandAfterAnUnknownOptionIsNamed) {
  const Outcome r = run({"--frobnicate", "frobnicate"});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "unknown subcommand \"frobnicate\"");
}

TEST_F(SailpropCli, UnknownTopLevelOptionIsNamed) {
  const Outcome r = run({"--frobnicate", "plugins"});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "sailprop: error: unknown option \"--frobnicate\"");
}

TEST_F(SailpropCli, HugeUnknownSubcommandIsCutInTheMessage) {
  // 100 000 characters: Linux caps one argument at 128 KiB (MAX_ARG_STRLEN).
  const Outcome r = run({std::string(100000, 'x')});
  EXPECT_EQ(r.exit_code, 2) << r.all();
  EXPECT_CONTAINS(r.err, "unknown subcommand \"" + std::string(64, 'x') + "...\" (100000 characters)");
  EXPECT_LT(r.err.size(), 1000u) << "the argument is echoed whole";
}

// Output lost to a full disk: each command that prints results must fail, naming the cause.
TEST_F(SailpropCli, ResultsToAFullDiskAreAnError) {
  ASSERT_TRUE(fs::exists("/dev/full"));
  const std::vector<std::vector<std::string>> commands = {
      {"eval", kScenario.string(), "--json"},
      {"eval", kScenario.string()},
      {"plugins", "--json"},
      {"plugins"},
      {"run", kScenario.string(), "--output", (tmp_ / "run").string()},
      {"--help"},
  };
  for (const auto& args : commands) {
    SCOPED_TRACE(args.front() + (args.size() > 1 ? " " + args.back() : ""));
    const Outcome full = run(args, "/dev/full");
    EXPECT_EQ(full.signal, 0) << full.all();
    EXPECT_NE(full.exit_code, 0) << full.all();
    EXPECT_CONTAINS(full.err, "sailprop: error: cannot write the results to standard output: No space left on device");
    // The same command to a file succeeds: the failure is the disk's.
    const Outcome ok = run(args);
    EXPECT_EQ(ok.exit_code, 0) << ok.all();
    EXPECT_FALSE(ok.out.empty());
  }
}

}  // namespace
