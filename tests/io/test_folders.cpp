// core/io folders: an output folder is created or refused before any work.
#include <sailforce/io/files.hpp>
#include <sailforce/io/folders.hpp>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using sailforce::io::ensure_writable_dir;
using sailforce::io::FileError;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sailforce_io_folders_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string message_of(const fs::path& dir) {
  try {
    ensure_writable_dir(dir);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(EnsureWritableDir, CreatesMissingFoldersAndLeavesNoProbe) {
  const fs::path d = fresh("create");
  const fs::path out = d / "a" / "b";
  ensure_writable_dir(out);
  EXPECT_TRUE(fs::is_directory(out));
  EXPECT_TRUE(fs::is_empty(out));  // the probe file is gone
  ensure_writable_dir(out);        // an existing folder is fine
  fs::remove_all(d);
}

TEST(EnsureWritableDir, RefusesAFileAndAFolderUnderAFile) {
  const fs::path d = fresh("file");
  std::ofstream(d / "plain") << "x";
  const std::string m1 = message_of(d / "plain");
  EXPECT_NE(m1.find((d / "plain").string()), std::string::npos) << m1;
  EXPECT_NE(m1.find("is not a directory"), std::string::npos) << m1;
  const std::string m2 = message_of(d / "plain" / "sub");
  EXPECT_NE(m2.find((d / "plain" / "sub").string()), std::string::npos) << m2;
  EXPECT_NE(m2.find("cannot be"), std::string::npos) << m2;
  EXPECT_EQ(std::ifstream(d / "plain").get(), 'x');  // untouched
  fs::remove_all(d);
}

TEST(EnsureWritableDir, RefusesAReadOnlyFolder) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const fs::path d = fresh("readonly");
  fs::create_directories(d / "ro");
  ::chmod((d / "ro").c_str(), 0555);
  const std::string m = message_of(d / "ro");
  EXPECT_NE(m.find("is not writable"), std::string::npos) << m;
  ::chmod((d / "ro").c_str(), 0755);
  fs::remove_all(d);
}

}  // namespace
