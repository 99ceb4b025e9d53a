// core/io files: inputs are bounded regular files, outputs are exclusive
// temporaries renamed.
#include <sailforce/io/files.hpp>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <sys/wait.h>
#include <filesystem>
#include <fstream>
#include <functional>

namespace fs = std::filesystem;
using sailforce::io::FileError;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoFiles, ReadsARegularFileWhole) {
  const fs::path d = fresh_dir("read");
  std::ofstream(d / "a.txt") << "hello\nworld\n";
  EXPECT_EQ(sailforce::io::read_regular_file(d / "a.txt", 100, "scenario"), "hello\nworld\n");
}

TEST(IoFiles, RefusesAFileOverTheLimitNamingTheLimit) {
  const fs::path d = fresh_dir("big");
  std::ofstream(d / "a.txt") << std::string(1000, 'x');
  const std::string m = message_of([&] { sailforce::io::read_regular_file(d / "a.txt", 999, "scenario"); });
  EXPECT_NE(m.find("too large"), std::string::npos) << m;
  EXPECT_NE(m.find("999"), std::string::npos) << m;
  EXPECT_NE(m.find("a.txt"), std::string::npos) << m;
  EXPECT_EQ(sailforce::io::read_regular_file(d / "a.txt", 1000, "scenario").size(), 1000u);
}

TEST(IoFiles, RefusesAFifoWithoutBlocking) {
  const fs::path d = fresh_dir("fifo");
  ASSERT_EQ(::mkfifo((d / "p").c_str(), 0600), 0);
  // A reader that opened the FIFO in blocking mode would hang here with no
  // writer.
  const std::string m = message_of([&] { sailforce::io::read_regular_file(d / "p", 100, "scenario"); });
  EXPECT_NE(m.find("FIFO"), std::string::npos) << m;
}

TEST(IoFiles, RefusesDevicesAndDirectories) {
  EXPECT_NE(message_of([] { sailforce::io::read_regular_file("/dev/zero", 100, "map"); }).find("character device"),
            std::string::npos);
  const fs::path d = fresh_dir("dir");
  EXPECT_NE(message_of([&] { sailforce::io::read_regular_file(d, 100, "map"); }).find("directory"), std::string::npos);
  EXPECT_NE(message_of([&] { sailforce::io::read_regular_file(d / "missing", 100, "map"); }).find("no such file"),
            std::string::npos);
}

TEST(IoFiles, FollowsASymlinkToARegularFileForReading) {
  const fs::path d = fresh_dir("link");
  std::ofstream(d / "a.txt") << "abc";
  fs::create_symlink(d / "a.txt", d / "l.txt");
  EXPECT_EQ(sailforce::io::read_regular_file(d / "l.txt", 100, "scenario"), "abc");
}

TEST(IoFiles, AtomicWriteReplacesAndLeavesNoTemporary) {
  const fs::path d = fresh_dir("write");
  sailforce::io::write_file_atomic(d / "out.json", "one");
  sailforce::io::write_file_atomic(d / "out.json", "two");
  EXPECT_EQ(slurp(d / "out.json"), "two");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(IoFiles, AtomicWriteNeverFollowsAPlantedLink) {
  const fs::path d = fresh_dir("planted");
  std::ofstream(d / "victim") << "precious";
  // The old scheme wrote through NAME.tmp: a link planted there had its target
  // overwritten.
  fs::create_symlink(d / "victim", d / "out.json.tmp");
  fs::create_symlink(d / "victim", d / ".out.json.tmp");
  sailforce::io::write_file_atomic(d / "out.json", "new");
  EXPECT_EQ(slurp(d / "victim"), "precious");
  EXPECT_EQ(slurp(d / "out.json"), "new");
}

TEST(IoFiles, AFailedWriteKeepsThePreviousFile) {
  const fs::path d = fresh_dir("full");
  sailforce::io::write_file_atomic(d / "map.bin", "good map");
  // /dev/full as the folder cannot hold a temporary; a missing folder neither:
  // the old file stays.
  const std::string m = message_of([&] { sailforce::io::write_file_atomic(d / "nodir" / "map.bin", "x"); });
  EXPECT_NE(m.find("cannot create a temporary"), std::string::npos) << m;
  EXPECT_EQ(slurp(d / "map.bin"), "good map");
}

// AtomicFile: the text in pieces, a fix of bytes already written, nothing visible under the
// name before commit(), and an uncommitted object leaves the folder as it found it.
TEST(IoFiles, AtomicFileWritesInPiecesAndCommitsAtOnce) {
  const fs::path d = fresh_dir("pieces");
  std::ofstream(d / "out.csv") << "previous";
  {
    sailforce::io::AtomicFile f(d / "out.csv");
    f.append("header ????\n");
    f.append(std::string(200000, 'r'));  // past any buffer
    f.append("tail\n");
    f.overwrite(7, "done");
    EXPECT_EQ(f.size_bytes(), 12u + 200000u + 5u);
    EXPECT_EQ(slurp(d / "out.csv"), "previous");  // not yet in place
    EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2);
    f.commit();
  }
  EXPECT_EQ(slurp(d / "out.csv"), "header done\n" + std::string(200000, 'r') + "tail\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  struct stat st {};
  ASSERT_EQ(::stat((d / "out.csv").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(IoFiles, AnUncommittedAtomicFileLeavesNoTraceAndRefusesAFixPastItsText) {
  const fs::path d = fresh_dir("abandon");
  std::ofstream(d / "out.csv") << "previous";
  {
    sailforce::io::AtomicFile f(d / "out.csv");
    f.append("abc");
    EXPECT_THROW(f.overwrite(2, "xy"), std::out_of_range);  // [2, 4) reaches past the 3 bytes
    EXPECT_THROW(f.overwrite(4, ""), std::out_of_range);
    f.overwrite(3, "");  // empty, at the end: nothing to do
  }
  EXPECT_EQ(slurp(d / "out.csv"), "previous");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  {
    sailforce::io::AtomicFile f(d / "new.csv");  // a name not there before stays absent
    f.append("x");
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(d / "new.csv")));
}

// The temporaries of a process killed before commit(): only `.<name>.sailforce-` and six
// letters or digits, for the names asked, files or links (never followed), never a folder.
TEST(IoFiles, RemovesStaleTemporariesOfTheNamesAskedOnly) {
  const fs::path d = fresh_dir("stale");
  std::ofstream(d / "victim") << "precious";
  for (const char* f : {".trajectory.csv.sailforce-aB3xYz", ".summary.json.sailforce-000000", "trajectory.csv",
                        ".trajectory.csv.sailforce-aB3xY", ".trajectory.csv.sailforce-aB3xYz1",
                        ".trajectory.csv.sailforce-aB-xYz", ".trajectory.csv.aB3xYz", ".trajectory.csv.backup",
                        ".other.csv.sailforce-aB3xYz", "x.trajectory.csv.sailforce-aB3xYz"})
    std::ofstream(d / f) << "t";
  fs::create_symlink(d / "victim", d / ".events.csv.sailforce-LINK00");
  fs::create_directory(d / ".trajectory.oem.sailforce-DIR000");
  sailforce::io::remove_stale_temporaries(d, {"trajectory.csv", "summary.json", "events.csv", "trajectory.oem"});
  for (const char* gone :
       {".trajectory.csv.sailforce-aB3xYz", ".summary.json.sailforce-000000", ".events.csv.sailforce-LINK00"})
    EXPECT_FALSE(fs::exists(fs::symlink_status(d / gone))) << gone;
  for (const char* kept :
       {"trajectory.csv", ".trajectory.csv.sailforce-aB3xY", ".trajectory.csv.sailforce-aB3xYz1",
        ".trajectory.csv.sailforce-aB-xYz", ".trajectory.csv.aB3xYz", ".trajectory.csv.backup",
        ".other.csv.sailforce-aB3xYz", "x.trajectory.csv.sailforce-aB3xYz", ".trajectory.oem.sailforce-DIR000"})
    EXPECT_TRUE(fs::exists(fs::symlink_status(d / kept))) << kept;
  EXPECT_EQ(slurp(d / "victim"), "precious");
  const std::string m = message_of([&] { sailforce::io::remove_stale_temporaries(d / "missing", {"summary.json"}); });
  EXPECT_NE(m.find("cannot list"), std::string::npos) << m;
}

// An AtomicFile's temporary is of the pattern the next run removes (a killed writer's leftovers).
TEST(IoFiles, AnAtomicFilesTemporaryIsWhatTheStaleRemovalTakes) {
  const fs::path d = fresh_dir("pattern");
  sailforce::io::AtomicFile f(d / "trajectory.csv");  // alive, as a killed writer's would stay
  f.append("rows");
  ASSERT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
  sailforce::io::remove_stale_temporaries(d, {"trajectory.csv"});
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 0);
}

// After a failure every later call reports it again (the reason, the file), not an order error.
TEST(IoFiles, AFailedAtomicFileReportsItsFirstFailureAgain) {
  const fs::path d = fresh_dir("sticky");
  sailforce::io::AtomicFile f(d / "out.csv");
  f.append("abc");
  // A rename into a folder that is gone fails at commit: the temporary is removed, the reason kept.
  fs::create_directories(d / "sub");
  sailforce::io::AtomicFile g(d / "sub" / "out.csv");
  g.append("x");
  fs::rename(d / "sub", d / "sub2");  // the temporary moves along; the target's folder is gone
  const std::string first = message_of([&] { g.commit(); });
  EXPECT_NE(first.find("cannot rename"), std::string::npos) << first;
  EXPECT_EQ(message_of([&] { g.append("more"); }), first);
  EXPECT_EQ(message_of([&] { g.commit(); }), first);
  f.commit();
  EXPECT_EQ(slurp(d / "out.csv"), "abc");
}

// A lock that removes its file: gone after release, and another holder can take it then.
TEST(IoFiles, ARemovingDirLockLeavesNoFileAndExcludesASecondHolder) {
  const fs::path d = fresh_dir("runlock");
  {
    const sailforce::io::DirLock run(d, true);
    EXPECT_TRUE(fs::exists(d / ".lock"));
    const std::string m = message_of([&] { sailforce::io::DirLock second(d, true); });
    EXPECT_NE(m.find("in use by another run or sweep"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(d / ".lock")));
  { const sailforce::io::DirLock again(d, true); }
  EXPECT_FALSE(fs::exists(fs::symlink_status(d / ".lock")));
}

TEST(IoFiles, RemoveIfExistsRemovesALinkNotItsTarget) {
  const fs::path d = fresh_dir("remove");
  std::ofstream(d / "victim") << "precious";
  fs::create_symlink(d / "victim", d / "summary.json");
  sailforce::io::remove_if_exists(d / "summary.json");
  EXPECT_FALSE(fs::exists(fs::symlink_status(d / "summary.json")));
  EXPECT_EQ(slurp(d / "victim"), "precious");
  sailforce::io::remove_if_exists(d / "summary.json");  // absent: fine
}

TEST(IoFiles, DirLockIsExclusiveAcrossProcesses) {
  const fs::path d = fresh_dir("lock");
  {
    sailforce::io::DirLock held(d);
    // flock locks belong to the open file description: a second open in another
    // process is refused. Fork so the second attempt is a different process, as
    // with two sweeps.
    const pid_t pid = ::fork();
    if (pid == 0) {
      try {
        sailforce::io::DirLock again(d);
        _exit(0);
      } catch (const FileError& e) {
        _exit(std::string(e.what()).find("in use") != std::string::npos ? 7 : 1);
      }
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 7);
  }
  sailforce::io::DirLock after(d);  // released with the first
}
