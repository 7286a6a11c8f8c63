// Tests for atomic output files (tsm/io/atomic_file.h): the content is
// replaced whole, no temporary file is left behind, and unwritable paths are
// refused with a message that names the path and the reason.
#include "tsm/io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.h"

namespace tsm {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = temp_.path(); }

  static std::string Read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  /// Names of the entries of the test folder.
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    return names;
  }
  /// The OutputError message of `f`, or "" (with a failure) when it does not throw.
  template <typename F>
  static std::string Error(F&& f) {
    try {
      f();
    } catch (const OutputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no OutputError";
    return "";
  }

  test::TempDir temp_;  ///< removed with the fixture
  fs::path dir_;
};

TEST_F(AtomicFile, WritesANewFile) {
  const fs::path path = dir_ / "out.csv";
  WriteFileAtomically(path.string(), "a,b\n1,2\n");
  EXPECT_EQ(Read(path), "a,b\n1,2\n");
  EXPECT_EQ(Entries(), std::vector<std::string>{"out.csv"});  // no *.tmp.* left
}

TEST_F(AtomicFile, ReplacesTheWholeContent) {
  const fs::path path = dir_ / "out.txt";
  std::ofstream(path) << std::string(10000, 'x');
  WriteFileAtomically(path.string(), "short");
  EXPECT_EQ(Read(path), "short");  // nothing of the old, longer content remains
  WriteFileAtomically(path.string(), "");
  EXPECT_EQ(Read(path), "");
  EXPECT_EQ(fs::file_size(path), 0u);
  EXPECT_EQ(Entries(), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFile, ReplacesByRenameSoReadersNeverSeeAPartialFile) {
  // An open reader of the old file keeps the old content: the new content
  // arrives as a new file renamed over the old one, not by truncation.
  const fs::path path = dir_ / "out.txt";
  std::ofstream(path) << "old content";
  std::ifstream reader(path);
  WriteFileAtomically(path.string(), "new content");
  std::string old;
  std::getline(reader, old);
  EXPECT_EQ(old, "old content");
  EXPECT_EQ(Read(path), "new content");
}

TEST_F(AtomicFile, BinaryContentIsKeptExactly) {
  std::string content = "line\r\nnul:";
  content.push_back('\0');
  content += "\xff end";
  const fs::path path = dir_ / "bin.dat";
  WriteFileAtomically(path.string(), content);
  EXPECT_EQ(Read(path), content);
}

TEST_F(AtomicFile, RelativePathInTheCurrentFolder) {
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  WriteFileAtomically("relative.txt", "here");
  fs::current_path(cwd);
  EXPECT_EQ(Read(dir_ / "relative.txt"), "here");
  EXPECT_EQ(Entries(), std::vector<std::string>{"relative.txt"});
}

TEST_F(AtomicFile, MissingFolderIsRefusedAndNothingIsCreated) {
  const fs::path path = dir_ / "no_such_folder" / "out.csv";
  const std::string m = Error([&] { WriteFileAtomically(path.string(), "x"); });
  EXPECT_NE(m.find(path.string()), std::string::npos) << m;
  EXPECT_NE(m.find("does not exist"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir_ / "no_such_folder"));
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFile, AFolderIsNotAFilePath) {
  const std::string m = Error([&] { WriteFileAtomically(dir_.string(), "x"); });
  EXPECT_NE(m.find(dir_.string()), std::string::npos) << m;
  EXPECT_NE(m.find("is a folder"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_directory(dir_));
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFile, UnwritableLocationLeavesNoFile) {
  // Tests may run as root, for whom permission bits do not stop writes, so
  // use a place no one can create files in.
  const std::string path = "/proc/tsm_io_test_unwritable.csv";
  const std::string m = Error([&] { WriteFileAtomically(path, "x"); });
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(path));
}

TEST(CheckWritable, AcceptsAWritablePathAndCreatesNothing) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path path = dir / ("tsm_check_writable_" + std::to_string(getpid()) + ".csv");
  EXPECT_NO_THROW(CheckWritable(path.string()));
  EXPECT_FALSE(fs::exists(path));
}

TEST(CheckWritable, AcceptsAnExistingFileAndLeavesIt) {
  const fs::path path =
      fs::temp_directory_path() / ("tsm_check_existing_" + std::to_string(getpid()) + ".txt");
  std::ofstream(path) << "keep";
  EXPECT_NO_THROW(CheckWritable(path.string()));
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "keep");
  fs::remove(path);
}

TEST(CheckWritable, Errors) {
  auto message = [](const std::string& path) -> std::string {
    try {
      CheckWritable(path);
    } catch (const OutputError& e) {
      return e.what();
    }
    return "(accepted)";
  };
  EXPECT_EQ(message(""), "output path is empty");
  const std::string missing = "/nonexistent_tsm_folder/sub/out.csv";
  EXPECT_EQ(message(missing), missing + ": folder /nonexistent_tsm_folder/sub does not exist");
  const std::string folder = fs::temp_directory_path().string();
  EXPECT_EQ(message(folder), folder + ": is a folder, expected a file path");
  // A regular file used as a folder.
  const fs::path file = fs::temp_directory_path() / ("tsm_check_file_" + std::to_string(getpid()));
  std::ofstream(file) << "x";
  const std::string under_file = (file / "out.csv").string();
  const std::string m = message(under_file);
  EXPECT_NE(m.find(under_file + ": folder " + file.string()), std::string::npos) << m;
  EXPECT_NE(m.find("is not a folder"), std::string::npos) << m;
  fs::remove(file);
  // /proc/self is not writable, even by root.
  const std::string proc = message("/proc/self/out.csv");
  EXPECT_NE(proc.find("/proc/self/out.csv: folder /proc/self is not writable"), std::string::npos)
      << proc;
}

}  // namespace
}  // namespace tsm
