// roadtest-moos-bridge's vessel: a vessel SDK Handler that runs one MOOS-IvP
// community per scenario (MOOSDB and the apps of the mission's ANTLER block,
// pHelmIvP among them) and connects the road test to it through a MOOS
// client (docs/vessel-sdk.md, "MOOS-IvP vessels"):
//
//   OnAssignment  starts the community with MOOSTimeWarp = the proctor's
//                 clock rate, posts the start state, waits for pHelmIvP and
//                 deploys it on the route (MOOS_MANUAL_OVERRIDE=false,
//                 DEPLOY=true, RETURN=false, WPT_UPDATE="points=...");
//   OnTick        posts NAV_X, NAV_Y, NAV_HEADING, NAV_SPEED (metres of the
//                 scenario's local frame, compass degrees, m/s) and a
//                 NODE_REPORT per perceived contact, and answers with the
//                 helm's latest DESIRED_HEADING and DESIRED_SPEED;
//   OnRiskAssessment reports, per perceived contact, the mode that the
//                 helm's BHV_AvdColregsV22 posts for it
//                 (COL22_AVOID_MODE_<CONTACT>, with post_per_contact_info =
//                 true) as the vessel's Rule 7 assessment (ModeToAssessment);
//   OnScenarioEnd stops the community.
//
// A community process that dies, a lost MOOSDB connection, or a helm that
// does not drive or goes quiet abandons the scenario (HelmOrder::
// abandon_reason), so the proctor ends it INCONCLUSIVE with the reason.
// MOOS runs on the wall clock: on a lock-step clock every scenario is
// abandoned with the reason.
//
// Links MOOS (GPLv3/LGPLv3): only this executable does.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/moos/community.h"
#include "vessel_sdk/moos/mission.h"

namespace MOOS {
class MOOSAsyncCommClient;
}

namespace roadtest::vessel_sdk::moos {

struct BridgeOptions {
  std::string moos_bin;  ///< folder of MOOSDB, pHelmIvP, ...; empty: PATH
  std::string work_dir;  ///< one sub-folder per scenario: its mission copy and app logs
  int moos_port = 0;     ///< the community's ServerPort; 0: a free port per scenario
  /// Wall time for MOOSDB to accept the bridge and for pHelmIvP to reach
  /// DRIVE with a first decision, s.
  double startup_timeout_s = 30.0;
};

class MoosBridge : public Handler {
 public:
  MoosBridge(BridgeOptions options, Mission mission);
  ~MoosBridge() override;
  MoosBridge(const MoosBridge&) = delete;
  MoosBridge& operator=(const MoosBridge&) = delete;

  void OnAssignment(const Assignment& assignment) override;
  std::optional<HelmOrder> OnTick(const TickInput& input) override;
  std::vector<RiskAssessment> OnRiskAssessment(const TickInput& input) override;
  void OnScenarioEnd(const std::string& scenario_id) override;

 private:
  using Wall = std::chrono::steady_clock;
  void StartCommunity(const Assignment& a);
  void Deploy(const Assignment& a);
  void StopCommunity();
  void PostNav(const OwnState& own);
  void PostContacts(const TickInput& input);
  void DrainMail();
  bool AwaitHelmDriving();
  void CheckHealth();
  void Abandon(const std::string& why);
  Wall::time_point StartupDeadline() const;  // now + startup_timeout_s

  BridgeOptions options_;
  Mission mission_;
  BridgeConfig config_;
  std::unique_ptr<Community> community_;
  std::unique_ptr<MOOS::MOOSAsyncCommClient> comms_;
  std::string fault_;  // non-empty: the scenario is abandoned with this reason
  double rate_ = 1.0;
  bool started_driving_ = false;
  std::string helm_state_;
  std::optional<double> desired_heading_, desired_speed_;
  std::map<std::string, std::string> avoid_modes_;  // upper-case contact name -> COL22 mode
  Wall::time_point last_helm_iteration_;
  Pose start_;
  std::optional<GeoOrigin> origin_;  // the scenario's, for NAV_LAT / NAV_LONG
};

}  // namespace roadtest::vessel_sdk::moos
