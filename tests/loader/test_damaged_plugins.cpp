// Damaged plugin files: copies of a good plugin (tests/bad_plugins' test_counter) cut short or with
// header fields corrupted, and things that are not files, in a plugin folder next to a good one.
// Each must be refused before dlopen() sees it (stage "file check", a message naming the file and
// what is wrong with the values), and must not stop the good plugins from loading. Without the
// check, the truncated copies kill the process with SIGBUS inside dlopen().
#include <sailforce/plugin_abi.h>
#include <sailforce/host/elf_check.hpp>
#include <sailforce/host/registry.hpp>

#include <damaged_elf.hpp>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sailforce::host::LoadEntry;
using sailforce::host::LoadStage;
using sailforce::host::PluginRegistry;
using sailforce::host::SearchPath;
using namespace sailforce::test;

namespace {

const fs::path kGood = fs::path(SAILFORCE_BAD_PLUGIN_DIR) / "libsailforce_force_test_counter.so";
constexpr std::uint64_t kGiB = 1ull << 30;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack) << "\nwanted: " << (needle)

/// One damaged input: how to make it in `dir` (under `name`) and what its refusal must say.
struct Case {
  std::string label;
  std::function<void(const fs::path& file)> make;
  std::vector<std::string> expected;  // substrings of the message
};

/// The first segment whose file range ends past `size` bytes, as the rule "every segment lies
/// inside the file" finds it (-1 if none).
int first_segment_past(const ElfLayout& l, std::uint64_t size) {
  for (std::size_t i = 0; i < l.ph.size(); ++i)
    if (l.ph[i].p_filesz > 0 && l.ph[i].p_offset + l.ph[i].p_filesz > size) return static_cast<int>(i);
  return -1;
}

std::string with_bytes(std::string s, std::size_t n) { return s.substr(0, n); }

std::vector<Case> damaged_cases() {
  const std::string good = read_bytes(kGood);
  const ElfLayout l = parse_elf(good);
  const std::uint64_t len = good.size();
  std::vector<Case> cases;
  auto bytes_case = [&](std::string label, std::string bytes, std::vector<std::string> expected) {
    cases.push_back({std::move(label), [bytes](const fs::path& f) { write_bytes(f, bytes); }, std::move(expected)});
  };
  auto truncated = [&](std::uint64_t n) {
    std::vector<std::string> expected{"the file has " + std::to_string(n) + " bytes"};
    if (n >= sizeof(Elf64_Ehdr) && n >= l.eh.e_phoff + l.ph.size() * sizeof(Elf64_Phdr)) {
      const int seg = first_segment_past(l, n);
      if (seg >= 0)
        expected.push_back("segment " + std::to_string(seg) + " ");
      else
        expected.push_back("section");  // only the section headers or a section are cut
    }
    if (n < sizeof(Elf64_Ehdr))
      expected = {"truncated ELF: " + std::to_string(n) + " bytes, shorter than the 64-byte ELF header"};
    bytes_case("truncated to " + std::to_string(n) + " bytes", with_bytes(good, n), expected);
  };

  bytes_case("empty file", "", {"empty file (0 bytes)"});
  bytes_case("short text file", "this is not an ELF file\n", {"not an ELF file (first bytes 74 68 69 73"});
  bytes_case("long text file", std::string(4096, '#'), {"not an ELF file (first bytes 23 23 23 23"});
  bytes_case("3 bytes of the ELF magic",
             "\x7f"
             "EL",
             {"truncated ELF: 3 bytes, shorter than the 64-byte ELF header"});
  truncated(63);
  truncated(64);
  truncated(len / 2);
  for (std::size_t i = 0; i < l.ph.size(); ++i)
    if (l.ph[i].p_type == PT_LOAD && l.ph[i].p_filesz > 0) truncated(l.ph[i].p_offset + l.ph[i].p_filesz - 1);
  truncated(len - 1);

  auto corrupt = [&](std::string label, std::function<void(std::string&)> edit, std::vector<std::string> expected) {
    std::string b = good;
    edit(b);
    bytes_case(std::move(label), std::move(b), std::move(expected));
  };
  corrupt("ELFCLASS32", [](std::string& b) { b[EI_CLASS] = ELFCLASS32; }, {"ELF class 1 (32-bit)", "ELFCLASS64"});
  corrupt("big-endian", [](std::string& b) { b[EI_DATA] = ELFDATA2MSB; }, {"ELF data encoding 2"});
  const std::uint16_t other_machine = l.eh.e_machine == EM_X86_64 ? EM_AARCH64 : EM_X86_64;
  corrupt(
      "foreign machine",
      [&](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_machine), other_machine); },
      {"ELF machine " + std::to_string(other_machine) + ", this host is machine " + std::to_string(l.eh.e_machine)});
  corrupt("ET_EXEC", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_type), ET_EXEC); },
          {"ELF type 2", "ET_DYN"});
  corrupt("ET_REL", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_type), ET_REL); },
          {"ELF type 1"});
  corrupt(
      "e_phoff beyond the file",
      [&](std::string& b) { poke<std::uint64_t>(b, offsetof(Elf64_Ehdr, e_phoff), len + 8); },
      {"program header table (e_phoff = " + std::to_string(len + 8), "the file has " + std::to_string(len) + " bytes"});
  corrupt("e_phoff near 2^64",
          [&](std::string& b) { poke<std::uint64_t>(b, offsetof(Elf64_Ehdr, e_phoff), ~std::uint64_t{0} - 8); },
          {"program header table", "the file has " + std::to_string(len) + " bytes"});
  corrupt("e_phnum 0", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_phnum), 0); },
          {"e_phnum = 0"});
  corrupt("e_phentsize 32", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_phentsize), 32); },
          {"e_phentsize = 32, expected 56"});
  corrupt("e_shnum 65279", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_shnum), 65279); },
          {"section header table", "e_shnum = 65279", "the file has " + std::to_string(len) + " bytes"});
  corrupt("e_shoff beyond the file",
          [&](std::string& b) { poke<std::uint64_t>(b, offsetof(Elf64_Ehdr, e_shoff), len); },
          {"section header table (e_shoff = " + std::to_string(len)});
  corrupt("e_shentsize 40", [](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_shentsize), 40); },
          {"e_shentsize = 40, expected 64"});
  corrupt("e_shstrndx out of range",
          [&](std::string& b) { poke<std::uint16_t>(b, offsetof(Elf64_Ehdr, e_shstrndx), l.eh.e_shnum); },
          {"e_shstrndx = " + std::to_string(l.eh.e_shnum)});

  // Sections the symbol readers use, grown to 1 GiB or moved past the end.
  for (const std::string name : {".dynsym", ".symtab", ".dynstr", ".strtab"}) {
    const int i = l.section(name);
    if (i < 0) continue;  // .symtab/.strtab are absent from a stripped build
    const std::string label = "section " + std::to_string(i) + " (" + name + ")";
    corrupt(name + " sh_size 1 GiB",
            [&, i](std::string& b) { poke<std::uint64_t>(b, l.sh_field(i, offsetof(Elf64_Shdr, sh_size)), kGiB); },
            {"truncated ELF: " + label, "sh_size = " + std::to_string(kGiB)});
    corrupt(name + " sh_offset beyond the file",
            [&, i](std::string& b) { poke<std::uint64_t>(b, l.sh_field(i, offsetof(Elf64_Shdr, sh_offset)), len + 1); },
            {"truncated ELF: " + label, "sh_offset = " + std::to_string(len + 1)});
  }
  const int dynsym = l.section(".dynsym");
  corrupt(".dynsym sh_entsize 12",
          [&](std::string& b) { poke<std::uint64_t>(b, l.sh_field(dynsym, offsetof(Elf64_Shdr, sh_entsize)), 12); },
          {"section " + std::to_string(dynsym) + " (.dynsym): sh_entsize = 12", "expected entries of 24 bytes"});

  // Segments: a PT_LOAD claiming 1 GiB of file, PT_DYNAMIC moved past the end, a dynamic entry
  // pointing nowhere.
  int load = -1, dynamic = -1;
  for (std::size_t i = 0; i < l.ph.size(); ++i) {
    if (l.ph[i].p_type == PT_LOAD && load < 0) load = static_cast<int>(i);
    if (l.ph[i].p_type == PT_DYNAMIC) dynamic = static_cast<int>(i);
  }
  corrupt("PT_LOAD p_filesz 1 GiB",
          [&](std::string& b) {
            poke<std::uint64_t>(b, l.ph_field(load, offsetof(Elf64_Phdr, p_filesz)), kGiB);
            poke<std::uint64_t>(b, l.ph_field(load, offsetof(Elf64_Phdr, p_memsz)), kGiB);
          },
          {"truncated ELF: segment " + std::to_string(load) + " (PT_LOAD)",
           "ends at byte " + std::to_string(l.ph[load].p_offset + kGiB)});
  corrupt("PT_LOAD p_memsz 1 TiB",
          [&](std::string& b) { poke<std::uint64_t>(b, l.ph_field(load, offsetof(Elf64_Phdr, p_memsz)), kGiB << 10); },
          {"PT_LOAD segments span", "more than the limit of " + std::to_string(kGiB)});
  corrupt("PT_DYNAMIC beyond the file",
          [&](std::string& b) { poke<std::uint64_t>(b, l.ph_field(dynamic, offsetof(Elf64_Phdr, p_offset)), len); },
          {"truncated ELF: segment " + std::to_string(dynamic) + " (PT_DYNAMIC)"});
  corrupt("DT_STRTAB outside the segments",
          [&](std::string& b) {
            for (std::uint64_t off = l.ph[dynamic].p_offset;
                 off + sizeof(Elf64_Dyn) <= l.ph[dynamic].p_offset + l.ph[dynamic].p_filesz; off += sizeof(Elf64_Dyn))
              if (peek<std::int64_t>(b, off) == DT_STRTAB) poke<std::uint64_t>(b, off + 8, 1ull << 40);
          },
          {"dynamic entry DT_STRTAB (address " + std::to_string(1ull << 40)});

  cases.push_back({"directory named *.so",
                   [](const fs::path& f) { fs::create_directory(f); },
                   {"not a regular file (a directory)"}});
  cases.push_back({"FIFO named *.so",
                   [](const fs::path& f) { ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0); },
                   {"not a regular file (a FIFO)"}});
  cases.push_back({"symlink to /dev/zero",
                   [](const fs::path& f) { fs::create_symlink("/dev/zero", f); },
                   {"not a regular file (a character device)"}});
  cases.push_back({"sparse 300 MiB file",
                   [good](const fs::path& f) {  // by value: the case outlives this function
                     write_bytes(f, good);
                     fs::resize_file(f, 300ull << 20);
                   },
                   {"file too large: " + std::to_string(300ull << 20) + " bytes"}});
  return cases;
}

class DamagedPlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("sailforce-damaged-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

// Every case in a folder of its own, beside a symlink to the good plugin, with the shipped
// plugins searched after it: the damaged file is refused at "file check", everything else loads.
TEST_F(DamagedPlugin, EachDamagedFileIsRefusedBeforeDlopenAndTheOthersLoad) {
  const auto cases = damaged_cases();
  EXPECT_GE(cases.size(), 35u);
  RecordProperty("damaged_inputs", static_cast<int>(cases.size()));
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    SCOPED_TRACE(c.label);
    const fs::path folder = dir_ / std::to_string(k);
    fs::create_directory(folder);
    const fs::path file = folder / "libsailforce_force_a_damaged.so";
    c.make(file);
    fs::create_symlink(kGood, folder / "libsailforce_force_b_link.so");
    PluginRegistry reg;
    SearchPath sp;
    sp.dirs = {folder, SAILFORCE_PLUGIN_BUILD_DIR};
    reg.load(sp);
    ASSERT_FALSE(reg.report().empty());
    const LoadEntry& e = reg.report().front();  // files load in name order: the damaged one first
    EXPECT_EQ(e.stage, LoadStage::kFileCheck) << e.message;
    EXPECT_CONTAINS(e.message, file.string());  // as found in the folder, even for a link
    EXPECT_CONTAINS(e.message, ": file check: ");
    for (const auto& s : c.expected) EXPECT_CONTAINS(e.message, s);
    int refused = 0;
    for (const auto& r : reg.report()) refused += r.ok() ? 0 : 1;
    EXPECT_EQ(refused, 1) << "only the damaged file is refused";
    EXPECT_TRUE(reg.has_model("test.counter"));  // through the symlink, in the same folder
    EXPECT_TRUE(reg.has_model("gravity"));
  }
}

TEST_F(DamagedPlugin, SymlinkToAGoodPluginLoads) {
  fs::create_symlink(kGood, dir_ / "libsailforce_force_link.so");
  PluginRegistry reg;
  SearchPath sp;
  sp.dirs = {dir_};
  reg.load(sp);
  ASSERT_EQ(reg.report().size(), 1u);
  EXPECT_EQ(reg.report()[0].stage, LoadStage::kLoaded) << reg.report()[0].message;
  EXPECT_TRUE(reg.has_model("test.counter"));
}

TEST_F(DamagedPlugin, MissingFileIsReportedAtOpen) {
  PluginRegistry reg;
  const LoadEntry& e = reg.load_file(dir_ / "libsailforce_force_absent.so");
  EXPECT_EQ(e.stage, LoadStage::kOpen);
  EXPECT_CONTAINS(e.message, "no such file");
}

// The check refuses nothing that the build produces: every shipped plugin and every bad plugin
// built as a shared object (those are refused later, by their descriptors) passes.
TEST(ElfCheck, AcceptsEveryBuiltPlugin) {
  int checked = 0;
  for (const fs::path& dir : {fs::path(SAILFORCE_PLUGIN_BUILD_DIR), fs::path(SAILFORCE_BAD_PLUGIN_DIR)})
    for (const auto& f : fs::directory_iterator(dir)) {
      if (f.path().extension() != ".so" || f.path().filename() == "libsailforce_force_junk.so") continue;
      EXPECT_EQ(sailforce::host::check_plugin_file(f.path()), "") << f.path();
      ++checked;
    }
  EXPECT_GE(checked, 12);  // 5 shipped plugins (4 when prp_gridded is not built), 11 bad ones
}

TEST(ElfCheck, CheckElfWorksOnADescriptorOfAnyFile) {
  // The same rules on an open descriptor: a cut copy in an unlinked temporary file.
  const std::string good = read_bytes(kGood);
  char name[] = "/tmp/sailforce-elf-XXXXXX";
  const int fd = ::mkstemp(name);
  ASSERT_GE(fd, 0);
  ::unlink(name);
  ASSERT_EQ(::write(fd, good.data(), good.size()), static_cast<ssize_t>(good.size()));
  EXPECT_EQ(sailforce::host::check_elf(fd, good.size()), "");
  EXPECT_CONTAINS(sailforce::host::check_elf(fd, 100), "the file has 100 bytes");
  ::close(fd);
}

TEST(ElfCheck, ExportedSymbolsFindsThePluginAliases) {
  const auto current = sailforce::host::exported_symbols(kGood, "sailforce_force_plugin_v");
  ASSERT_EQ(current.size(), 1u);
  EXPECT_EQ(current[0], SAILFORCE_FORCE_PLUGIN_ALIAS_NAME);
  const auto old = sailforce::host::exported_symbols(
      fs::path(SAILFORCE_BAD_PLUGIN_DIR) / "libsailforce_force_test_old_alias.so", "sailforce_force_plugin_v");
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0], "sailforce_force_plugin_v0");
  // A damaged file gives no names (and reads nothing of its claimed sizes).
  EXPECT_TRUE(sailforce::host::exported_symbols(fs::path(SAILFORCE_BAD_PLUGIN_DIR) / "libsailforce_force_junk.so",
                                                "sailforce_force_plugin_v")
                  .empty());
}
