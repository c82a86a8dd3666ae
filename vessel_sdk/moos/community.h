// The processes of one MOOS community (MOOSDB and the mission's apps) that
// the bridge starts for a scenario and stops after it. Each runs with the
// scenario's folder as its working directory, its output in <app>.log
// there, and dies with the bridge (PR_SET_PDEATHSIG), so that no helm
// outlives a road test. No MOOS code.
//
// Example:
//   Community c("out/moos/head-on-0", "/opt/moos/bin");
//   c.Start("MOOSDB", {"mission.moos"});
//   if (auto dead = c.FirstExited()) spdlog::error("{}", *dead);  // "MOOSDB exited with status 1"
//   c.StopAll();
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace roadtest::vessel_sdk::moos {

class Community {
 public:
  /// `dir`: working directory of every process (created); `bin_dir`: where
  /// the MOOS executables are (empty: PATH).
  Community(std::string dir, std::string bin_dir);
  ~Community();  ///< StopAll()
  Community(const Community&) = delete;
  Community& operator=(const Community&) = delete;

  /// Starts `app` with `args`. Throws common::Error [roadtest.moos.102] when
  /// it cannot be started (not found, not executable).
  void Start(const std::string& app, const std::vector<std::string>& args);

  /// The first process that has ended, as "pHelmIvP exited with status 1" or
  /// "MOOSDB was killed by signal 9 (Killed)"; nullopt while every one runs.
  std::optional<std::string> FirstExited();

  /// SIGTERM to each process still running, SIGKILL after 2 s, and reaps
  /// them; how each ended, in start order ("pHelmIvP was killed by signal
  /// 15 (Terminated)").
  std::vector<std::string> StopAll();

  const std::string& dir() const { return dir_; }

 private:
  struct Child {
    std::string app;
    pid_t pid = -1;
    std::optional<std::string> ended;  // how it ended, once reaped
  };
  std::string dir_, bin_dir_;
  std::vector<Child> children_;
};

/// A TCP port on 127.0.0.1 that was free a moment ago (bound to port 0 and
/// released), for the community's MOOSDB. Throws common::Error [roadtest.moos.102].
int FreeLocalPort();

}  // namespace roadtest::vessel_sdk::moos
