#include "vessel_sdk/moos/moos_bridge.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>
#include <thread>

#include <spdlog/spdlog.h>

#include "MOOS/libMOOS/Comms/MOOSAsyncCommClient.h"
#include "MOOS/libMOOS/Utils/MOOSUtilityFunctions.h"
#include "common/angles.h"
#include "common/error.h"
#include "common/number_format.h"

namespace roadtest::vessel_sdk::moos {
namespace {

namespace fs = std::filesystem;

// How long a hold-course route reaches ahead when the assignment has none, m.
constexpr double kHoldCourseLegM = 100000.0;
constexpr auto kPoll = std::chrono::milliseconds(2);
constexpr auto kBetweenLaunches = std::chrono::milliseconds(50);

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// "points=x1,y1:x2,y2 # speed=S" for BHV_Waypoint's updates variable.
std::string RouteUpdate(const Assignment& a) {
  std::ostringstream s;
  s << "points=";
  if (a.waypoints.empty()) {
    const double h = common::DegToRad(a.start.heading_deg);
    s << common::FormatNumber(a.start.x_m + kHoldCourseLegM * std::sin(h)) << ","
      << common::FormatNumber(a.start.y_m + kHoldCourseLegM * std::cos(h));
  } else {
    for (std::size_t i = 0; i < a.waypoints.size(); ++i)
      s << (i ? ":" : "") << common::FormatNumber(a.waypoints[i].x_m) << ","
        << common::FormatNumber(a.waypoints[i].y_m);
  }
  const double speed = a.cruise_speed_mps > 0 ? a.cruise_speed_mps : a.start.speed_mps;
  s << " # speed=" << common::FormatNumber(speed);
  return s.str();
}

// The prefix of BHV_AvdColregsV22's per-contact mode variable, posted in its
// run and complete states as "mode[:submode]" (postStatusInfo).
constexpr std::string_view kAvoidModePrefix = "COLREGS_AVOID_MODE_";
// MOOS refuses a larger time warp (MAX_TIME_WARP in MOOSUtilityFunctions.cpp).
constexpr double kMaxMoosTimeWarp = 400.0;

std::string Upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

}  // namespace

MoosBridge::MoosBridge(BridgeOptions options, Mission mission)
    : options_(std::move(options)), mission_(std::move(mission)), config_(ConfigOf(mission_)) {}

MoosBridge::~MoosBridge() { StopCommunity(); }

MoosBridge::Wall::time_point MoosBridge::StartupDeadline() const {
  return Wall::now() + std::chrono::duration_cast<Wall::duration>(
                           std::chrono::duration<double>(options_.startup_timeout_s));
}

void MoosBridge::Abandon(const std::string& why) {
  if (!fault_.empty()) return;
  fault_ = why;
  spdlog::error("abandoning the scenario: {}", why);
}

void MoosBridge::OnAssignment(const Assignment& a) {
  StopCommunity();
  fault_.clear();
  start_ = a.start;
  origin_ = a.origin;
  if (a.clock_mode != ClockMode::kRealTime) {
    Abandon(
        "MOOS-IvP runs on the wall clock and cannot follow a lock-step clock: run the road test "
        "with --realtime --rate R (R = the MOOSTimeWarp the machine sustains)");
    return;
  }
  rate_ = a.clock_rate > 0 ? a.clock_rate : 1.0;
  if (rate_ > kMaxMoosTimeWarp || !SetMOOSTimeWarp(rate_)) {
    Abandon("the clock rate " + common::FormatNumber(rate_) +
            " is beyond MOOS's largest MOOSTimeWarp (400): run the road test with --rate 400 or "
            "less");
    return;
  }
  try {
    StartCommunity(a);
    if (fault_.empty()) Deploy(a);
  } catch (const std::exception& e) {  // common::Error, and std::filesystem's errors
    Abandon(e.what());
  }
}

void MoosBridge::StartCommunity(const Assignment& a) {
  const std::string dir =
      options_.work_dir + "/" + std::to_string(a.scenario_index) + "-" + a.scenario_id;
  community_ = std::make_unique<Community>(dir, options_.moos_bin);
  // The mission's other files (behaviour files) beside the copy, so that
  // its relative paths resolve.
  const fs::path src_dir = fs::absolute(mission_.path).parent_path();
  for (const auto& e : fs::directory_iterator(src_dir))
    if (e.is_regular_file() && e.path().extension() != ".moos")
      fs::copy_file(e.path(), fs::path(dir) / e.path().filename(),
                    fs::copy_options::overwrite_existing);
  const int port = options_.moos_port > 0 ? options_.moos_port : FreeLocalPort();
  {
    std::ofstream f(dir + "/mission.moos");
    f << mission_.WithOverrides({.time_warp = rate_, .server_port = port, .origin = a.origin});
    if (!f) throw common::Error("moos.102", dir + "/mission.moos: cannot write the mission copy");
  }
  community_->Start("MOOSDB", {"mission.moos"});
  comms_ = std::make_unique<MOOS::MOOSAsyncCommClient>();
  comms_->SetQuiet(true);
  comms_->Run(mission_.server_host, port, kBridgeAppName);
  const auto deadline = StartupDeadline();
  while (!comms_->IsConnected()) {
    if (auto dead = community_->FirstExited())
      return Abandon(*dead + " before the bridge connected");
    if (Wall::now() >= deadline)
      return Abandon("MOOSDB accepted no connection on " + mission_.server_host + ":" +
                     std::to_string(port) + " within " +
                     common::FormatNumber(options_.startup_timeout_s) + " s");
    std::this_thread::sleep_for(kPoll);
  }
  for (const char* var : {"DESIRED_HEADING", "DESIRED_SPEED", "IVPHELM_STATE", "IVPHELM_LOOP_CPU"})
    comms_->Register(var, 0.0);
  comms_->Register(std::string(kAvoidModePrefix) + "*", "*", 0.0);
  PostNav({.x_m = a.start.x_m,
           .y_m = a.start.y_m,
           .heading_deg = a.start.heading_deg,
           .speed_mps = a.start.speed_mps});
  for (const std::string& app : mission_.apps) {
    if (std::find(config_.skip_apps.begin(), config_.skip_apps.end(), app) !=
        config_.skip_apps.end()) {
      spdlog::debug("not starting {}: the proctor simulates the vessel (skip_apps)", app);
      continue;
    }
    std::this_thread::sleep_for(kBetweenLaunches);
    community_->Start(app, {"mission.moos"});
  }
  spdlog::info("scenario {}: MOOS community up in {} (port {}, MOOSTimeWarp {})", a.scenario_id,
               dir, port, common::FormatNumber(rate_));
}

void MoosBridge::Deploy(const Assignment& a) {
  // The helm posts IVPHELM_STATE once it runs (after its `initialize`
  // posts): deploying before that would be overwritten.
  const auto deadline = StartupDeadline();
  while (helm_state_.empty()) {
    DrainMail();
    if (auto dead = community_->FirstExited()) return Abandon(*dead + " while starting up");
    if (Wall::now() >= deadline)
      return Abandon("pHelmIvP posted no IVPHELM_STATE within " +
                     common::FormatNumber(options_.startup_timeout_s) + " s of its start");
    std::this_thread::sleep_for(kPoll);
  }
  comms_->Notify(config_.route_var, RouteUpdate(a));
  std::istringstream posts(config_.deploy);
  std::string post;
  while (std::getline(posts, post, ',')) {
    const auto eq = post.find('=');
    if (eq == std::string::npos) continue;
    const std::string var = post.substr(0, eq), value = post.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (!value.empty() && *end == '\0')
      comms_->Notify(var, v);
    else
      comms_->Notify(var, value);
  }
}

void MoosBridge::StopCommunity() {
  if (comms_) {
    comms_->Close(true);
    comms_.reset();
  }
  community_.reset();  // SIGTERM, then SIGKILL, every process
  helm_state_.clear();
  desired_heading_.reset();
  desired_speed_.reset();
  avoid_modes_.clear();
  started_driving_ = false;
}

void MoosBridge::OnScenarioEnd(const std::string& scenario_id) {
  (void)scenario_id;
  StopCommunity();
}

void MoosBridge::PostNav(const OwnState& own) {
  const double t = MOOSTime();
  comms_->Notify("NAV_X", own.x_m, t);
  comms_->Notify("NAV_Y", own.y_m, t);
  comms_->Notify("NAV_HEADING", own.heading_deg, t);
  comms_->Notify("NAV_SPEED", own.speed_mps, t);
  comms_->Notify("NAV_DEPTH", 0.0, t);
  if (origin_) {
    const GeoOrigin g = GeoOf(*origin_, own.x_m, own.y_m);
    comms_->Notify("NAV_LAT", g.lat_deg, t);
    comms_->Notify("NAV_LONG", g.lon_deg, t);
  }
}

void MoosBridge::PostContacts(const TickInput& in) {
  const double t = MOOSTime();
  for (const Contact& c : in.contacts) {
    // pContactMgrV20's NODE_REPORT (NodeRecord): X/Y in the local frame.
    std::ostringstream s;
    s << "NAME=" << c.id << ",TYPE=" << config_.contact_type << ",TIME=" << std::fixed
      << std::setprecision(3) << t << std::defaultfloat << ",X=" << common::FormatNumber(c.x_m)
      << ",Y=" << common::FormatNumber(c.y_m) << ",SPD=" << common::FormatNumber(c.speed_mps)
      << ",HDG=" << common::FormatNumber(c.heading_deg)
      << ",DEPTH=0,LENGTH=" << common::FormatNumber(config_.contact_length_m);
    if (origin_) {
      const GeoOrigin g = GeoOf(*origin_, c.x_m, c.y_m);
      s << std::setprecision(10) << ",LAT=" << g.lat_deg << ",LON=" << g.lon_deg;
    }
    comms_->Notify("NODE_REPORT", s.str(), t);
  }
}

void MoosBridge::DrainMail() {
  MOOSMSG_LIST mail;
  if (!comms_ || !comms_->Fetch(mail)) return;
  for (const CMOOSMsg& m : mail) {
    const std::string& key = m.GetKey();
    if (key == "DESIRED_HEADING" && m.IsDouble()) {
      desired_heading_ = m.GetDouble();
    } else if (key == "DESIRED_SPEED" && m.IsDouble()) {
      desired_speed_ = m.GetDouble();
    } else if (key == "IVPHELM_STATE") {
      helm_state_ = m.GetString();
      last_helm_iteration_ = Wall::now();
    } else if (key == "IVPHELM_LOOP_CPU") {
      last_helm_iteration_ = Wall::now();
    } else if (key.rfind(kAvoidModePrefix, 0) == 0) {
      const std::string& full = m.GetString();
      avoid_modes_[key.substr(kAvoidModePrefix.size())] = full.substr(0, full.find(':'));
    }
  }
}

bool MoosBridge::AwaitHelmDriving() {
  const auto deadline = StartupDeadline();
  // Any decision counts: the community is this scenario's own, and a helm in
  // all-stop posts its DESIRED_* once.
  while (helm_state_ != "DRIVE" || !desired_heading_ || !desired_speed_) {
    if (auto dead = community_->FirstExited()) {
      Abandon(*dead + " before the helm drove");
      return false;
    }
    if (Wall::now() >= deadline) {
      Abandon("pHelmIvP did not drive with a decision within " +
              common::FormatNumber(options_.startup_timeout_s) + " s (IVPHELM_STATE = '" +
              helm_state_ + "')");
      return false;
    }
    std::this_thread::sleep_for(kPoll);
    DrainMail();
  }
  last_helm_iteration_ = Wall::now();
  started_driving_ = true;
  return true;
}

void MoosBridge::CheckHealth() {
  if (auto dead = community_->FirstExited()) return Abandon(*dead);
  if (!comms_->IsConnected()) {
    // A MOOSDB that died closes the connection as it exits: name it when
    // it has, within a moment.
    for (int i = 0; i < 50; ++i) {
      if (auto dead = community_->FirstExited()) return Abandon(*dead);
      std::this_thread::sleep_for(kPoll);
    }
    return Abandon("the bridge lost its connection to MOOSDB");
  }
  const double quiet_wall = std::max(config_.helm_quiet_s / rate_, config_.helm_quiet_min_wall_s);
  const double since = Seconds(Wall::now() - last_helm_iteration_);
  if (since > quiet_wall)
    Abandon("pHelmIvP went quiet: no helm iteration for " + common::FormatNumber(since) +
            " s of wall time (" + common::FormatNumber(since * rate_) + " s simulated)");
}

std::optional<HelmOrder> MoosBridge::OnTick(const TickInput& in) {
  HelmOrder hold{in.own.heading_deg, in.own.speed_mps, ""};
  if (fault_.empty() && (!community_ || !comms_)) Abandon("no MOOS community is running");
  if (fault_.empty()) {
    PostNav(in.own);
    PostContacts(in);
    DrainMail();
    if (!started_driving_) AwaitHelmDriving();
  }
  if (fault_.empty()) CheckHealth();
  if (!fault_.empty()) {
    hold.abandon_reason = fault_.substr(0, 240);  // the proctor makes it printable ASCII
    return hold;
  }
  return HelmOrder{*desired_heading_, std::max(0.0, *desired_speed_), ""};
}

std::vector<RiskAssessment> MoosBridge::OnRiskAssessment(const TickInput& in) {
  // Every perceived contact the helm has a mode for; the SDK sends only
  // those that changed.
  std::vector<RiskAssessment> out;
  if (!fault_.empty()) return out;
  for (const Contact& c : in.contacts) {
    const auto it = avoid_modes_.find(Upper(c.id));
    if (it != avoid_modes_.end()) out.push_back(ModeToAssessment(c.id, it->second));
  }
  return out;
}

}  // namespace roadtest::vessel_sdk::moos
