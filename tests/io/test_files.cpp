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
