// Shared by the road-test integration tests: run `roadtest` commands from
// the build tree, keep their output folders (removed at the end unless a
// test failed), and read their JSON. Every run gets a private user config
// directory (XDG_CONFIG_HOME), so the road-test CA and the development key
// they create stay out of the user's home.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/common/scratch.h"

namespace roadtest_it {

using nlohmann::json;
namespace fs = std::filesystem;

inline std::string Bin() {
  const char* b = std::getenv("ROADTEST_BIN");
  return b ? b : ROADTEST_BINARY_DIR "/bin";
}
inline std::string Src(const std::string& rel) {
  return std::string(ROADTEST_SOURCE_DIR) + "/" + rel;
}

struct Result {
  int exit_code = -1;
  std::string output;
};

inline Result Sh(const std::string& cmd) {
  // One log per call: tests run commands from several threads at once.
  static std::atomic<int> calls{0};
  const std::string log = ::testing::TempDir() + "/rt-cmd-" + std::to_string(::getpid()) + "-" +
                          std::to_string(calls++) + ".log";
  const int status = std::system((cmd + " > " + log + " 2>&1").c_str());
  std::stringstream ss;
  {
    std::ifstream f(log);
    ss << f.rdbuf();
  }
  fs::remove(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

inline std::string ConfigHome() {
  return ::testing::TempDir() + "/rt-xdg-" + std::to_string(::getpid());
}
class RunEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    ::setenv("XDG_CONFIG_HOME", roadtest_test::Scratch(ConfigHome()).c_str(), 1);
  }
};
[[maybe_unused]] inline ::testing::Environment* const kRunEnvironment =
    ::testing::AddGlobalTestEnvironment(new RunEnvironment);

// The output folder of a run, removed at the end unless a test failed (then
// it is the evidence), as is every file named `OutDir(...) + "-..."` that a
// test registers with roadtest_test::Scratch.
inline std::string OutDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/rt-" + name + "-" + std::to_string(::getpid());
  fs::remove_all(d);
  return roadtest_test::Scratch(d);
}

inline Result RunRoadTest(const std::string& suite, const std::string& behavior,
                          const std::string& out, const std::string& extra = "") {
  const std::string vessel =
      Bin() + "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain $ROADTEST_DOMAIN" +
      (behavior.empty() ? "" : " --behavior " + behavior);
  return Sh(Bin() + "/roadtest run --suite " + Src(suite) + " --vessel '" + vessel + "' --out " +
            out + " --profile " + Src("reports/profiles/development.json") + " " +
            (extra.empty() ? "--join-timeout-s 20 --tick-timeout-s 3" : extra));
}

// A missing or broken file is a test failure, not a crash that hides the
// command's output.
inline json ReadJson(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    ADD_FAILURE() << path << " was not written";
    return json::object();
  }
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    ADD_FAILURE() << path << ": " << e.what();
    return json::object();
  }
}

inline const json& Category(const json& dossier, const std::string& numeral) {
  static const json kMissing = json::object();
  if (dossier.contains("verdict"))
    for (const auto& c : dossier["verdict"]["categories"])
      if (c["category"] == numeral) return c;
  ADD_FAILURE() << "no category " << numeral << " in the dossier";
  return kMissing;
}

// Each scenario's one encounter of the vessel under test, by scenario id
// (a scenario with another number of encounters is a test failure).
inline std::map<std::string, json> EncounterByScenario(const json& d) {
  std::map<std::string, json> out;
  for (const auto& s : d["scenarios"]) {
    EXPECT_EQ(s["encounters"].size(), 1u) << s["id"];
    if (!s["encounters"].empty()) out[s["id"].get<std::string>()] = s["encounters"][0];
  }
  return out;
}

}  // namespace roadtest_it
