// Scratch files and folders of a test program, under ::testing::TempDir().
// Each name carries the process id, since CTest runs every test case in a
// process of its own and several at once. Everything handed out is removed
// when the program ends with every test passed; after a failure it stays,
// as the evidence.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace roadtest_test {

inline std::vector<std::filesystem::path>& ScratchPaths() {
  static std::vector<std::filesystem::path> paths;
  return paths;
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Failed()) return;
    for (const auto& p : ScratchPaths()) {
      std::error_code ignored;  // already gone, or never created: nothing to do
      std::filesystem::remove_all(p, ignored);
    }
  }
};
[[maybe_unused]] inline ::testing::Environment* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

// Registers `path` (a file or a folder, which need not exist yet) for removal
// at the end of a passing program, and returns it.
inline std::string Scratch(const std::string& path) {
  ScratchPaths().emplace_back(path);
  return path;
}

// TempDir()/<prefix><pid>_<name>, registered for removal; nothing is created.
inline std::string ScratchPath(const std::string& prefix, const std::string& name) {
  return Scratch(::testing::TempDir() + prefix + std::to_string(::getpid()) + "_" + name);
}

}  // namespace roadtest_test
