// common/atomic_file.h: a file is replaced whole or not at all, with the
// private mode whatever the umask, and a failure names the path and the
// system's reason.
#include "common/atomic_file.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/error.h"

namespace roadtest::common {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("atomic-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

mode_t ModeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

TEST(AtomicFile, WritesTheWholeContentPrivatelyWhateverTheUmask) {
  const fs::path d = TempDir("write");
  const mode_t old = ::umask(0);  // would leave 0666 to a plain open()
  WriteFileAtomically((d / "a.json").string(), "{\"x\": 1}\n");
  ::umask(old);
  EXPECT_EQ(Slurp(d / "a.json"), "{\"x\": 1}\n");
  EXPECT_EQ(ModeOf(d / "a.json"), 0600u);
  WriteFileAtomically((d / "a.json").string(), "replaced");  // over an existing file
  EXPECT_EQ(Slurp(d / "a.json"), "replaced");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);  // no .tmp
}

TEST(AtomicFile, FailureNamesThePathAndReasonAndLeavesTheOldFile) {
  const fs::path d = TempDir("fail");
  const std::string missing = (d / "no-such-dir" / "x.json").string();
  try {
    WriteFileAtomically(missing, "x");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "[roadtest.output.301] " + missing +
                                         ": cannot write the file (No such file or directory)");
  }
  // The target is a non-empty folder: the rename fails, the folder and its
  // content stay, and no temporary file is left beside it.
  fs::create_directories(d / "busy");
  std::ofstream(d / "busy" / "keep") << "kept";
  EXPECT_THROW(WriteFileAtomically((d / "busy").string(), "new"), Error);
  EXPECT_EQ(Slurp(d / "busy" / "keep"), "kept");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, PrivateDirsAreOwnerOnlyAndAFileInTheWayIsNamed) {
  const fs::path d = TempDir("dirs");
  const mode_t old = ::umask(0);
  MakePrivateDirs((d / "a" / "b").string());
  ::umask(old);
  EXPECT_EQ(ModeOf(d / "a"), 0700u);
  EXPECT_EQ(ModeOf(d / "a" / "b"), 0700u);
  MakePrivateDirs((d / "a" / "b").string());  // exists: fine
  std::ofstream(d / "file") << "x";
  try {
    MakePrivateDirs((d / "file" / "sub").string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "[roadtest.output.301] " + (d / "file").string() +
                                         ": exists and is not a folder (Not a directory)");
  }
}

}  // namespace
}  // namespace roadtest::common
