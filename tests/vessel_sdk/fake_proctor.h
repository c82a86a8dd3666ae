// A fake proctor for the vessel SDK tests: the proctor's side of the
// road-test protocol (docs/dds.md), driven step by step by a test. One
// DomainParticipant over idl::LoopbackParticipantQos, endpoints in the
// session's partition with the QoS of idl/topics.h. Every wait is bounded.
#pragma once

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "common/error.h"
#include "idl/participant.h"
#include "idl/roadtest.h"
#include "idl/topics.h"

namespace roadtest::testing {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

inline constexpr std::chrono::milliseconds kWait{5000};

/// ROADTEST_DOMAIN when it is a valid domain id, else 1 + pid % 100 (ids above ~101 put the
/// well-known ports in the ephemeral range) (as tests/idl), so concurrent test processes rarely
/// share a domain.
inline int TestDomain() {
  if (const char* env = std::getenv("ROADTEST_DOMAIN")) {
    int id = -1;
    const std::string_view s(env);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
    if (ec == std::errc() && end == s.data() + s.size() && id >= 0 && id <= 232) return id;
  }
  return 1 + static_cast<int>(getpid() % 100);
}

/// A session id private to this process: "<base>-<pid>".
inline std::string PrivateSession(const std::string& base) {
  return base + "-" + std::to_string(getpid());
}

/// Samples between participants of this process go through the transport,
/// as between processes. Call before creating any participant.
inline void IntraprocessOff() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

/// Polls `done` every 2 ms until it holds or `limit` passes.
template <typename Pred>
bool WaitUntil(Pred done, std::chrono::milliseconds limit = kWait) {
  const auto deadline = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

class FakeProctor {
 public:
  FakeProctor(int domain, std::string session) : session_(std::move(session)) {
    try {
      dds_.emplace(idl::Participant::Options{
          .domain_id = domain, .session = session_, .name = "fake-proctor"});
      announce_ = dds_->Writer(idl::Topic::kSessionAnnounce);
      assignment_ = dds_->Writer(idl::Topic::kAssignment);
      perception_ = dds_->Writer(idl::Topic::kPerception);
      join_ = dds_->Reader(idl::Topic::kJoin);
      helm_ = dds_->Reader(idl::Topic::kHelmCommand);
      state_ = dds_->Reader(idl::Topic::kVesselState);
      assess_ = dds_->Reader(idl::Topic::kRiskAssessment);
    } catch (const common::Error& e) {
      error_ = e.what();  // ok() is false; tests print error()
    }
  }
  FakeProctor(const FakeProctor&) = delete;
  FakeProctor& operator=(const FakeProctor&) = delete;

  bool ok() const {
    return announce_ && assignment_ && perception_ && join_ && helm_ && state_ && assess_;
  }
  const std::string& error() const { return error_; }
  const std::string& session() const { return session_; }

  // ---------------------------------------------------------- writing

  bool Announce(const std::string& scenario, uint32_t index, uint32_t count,
                msg::SessionState state) {
    msg::SessionAnnounce a;
    a.session_id(session_);
    a.scenario_id(scenario);
    a.scenario_index(index);
    a.scenario_count(count);
    a.state(state);
    a.clock_mode(msg::CLOCK_MODE_LOCK_STEP);
    a.tick_period_s(0.5);
    a.time_limit_s(120.0);
    return announce_->write(&a);
  }

  bool Assign(const std::string& vessel, const std::string& scenario, const msg::Pose& start,
              const std::vector<msg::Waypoint>& waypoints, double cruise_mps,
              msg::TruthMode truth = msg::TRUTH_MODE_PROCTOR_SIMULATED) {
    msg::Assignment a;
    a.session_id(session_);
    a.scenario_id(scenario);
    a.vessel_id(vessel);
    a.start_pose(start);
    a.mission().waypoints(waypoints);
    a.mission().cruise_speed_mps(cruise_mps);
    a.truth_mode(truth);
    return assignment_->write(&a);
  }

  /// Perception is VOLATILE: call once before the first tick so that it is
  /// not written before the vessel's reader matched.
  bool WaitVesselReaders() {
    return WaitUntil([&] { return Matched(perception_) && Matched(assignment_); });
  }

  bool Perceive(const std::string& vessel, const std::string& scenario, uint64_t tick,
                const msg::VesselState& own, const std::vector<msg::ContactReport>& contacts) {
    msg::Perception p;
    p.session_id(session_);
    p.scenario_id(scenario);
    p.observer_id(vessel);
    p.tick(tick);
    p.t_s(0.5 * static_cast<double>(tick));
    p.own(own);
    p.contacts(contacts);
    return perception_->write(&p);
  }

  // ---------------------------------------------------------- reading

  /// The Join of `vessel` (remembered: a vessel joins once per session).
  std::optional<msg::Join> WaitJoin(const std::string& vessel) {
    for (const msg::Join& j : joins_) {
      if (j.vessel_id() == vessel) return j;
    }
    std::optional<msg::Join> j = TakeUntil<msg::Join>(
        join_,
        [&](const msg::Join& s) {
          joins_.push_back(s);
          return s.vessel_id() == vessel;
        },
        kWait);
    return j;
  }

  std::optional<msg::HelmCommand> WaitHelm(const std::string& vessel, const std::string& scenario,
                                           uint64_t tick, std::chrono::milliseconds limit = kWait) {
    return TakeUntil<msg::HelmCommand>(
        helm_,
        [&](const msg::HelmCommand& c) {
          return c.session_id() == session_ && c.vessel_id() == vessel &&
                 c.scenario_id() == scenario && c.tick() == tick;
        },
        limit);
  }

  /// Every HelmCommand received within `window`.
  std::vector<msg::HelmCommand> HelmsDuring(std::chrono::milliseconds window) {
    std::vector<msg::HelmCommand> out;
    (void)TakeUntil<msg::HelmCommand>(
        helm_,
        [&](const msg::HelmCommand& c) {
          out.push_back(c);
          return false;
        },
        window);
    return out;
  }

  /// Every RiskAssessment received within `window`, in order.
  std::vector<msg::RiskAssessment> AssessmentsDuring(std::chrono::milliseconds window) {
    std::vector<msg::RiskAssessment> out;
    (void)TakeUntil<msg::RiskAssessment>(
        assess_,
        [&](const msg::RiskAssessment& a) {
          out.push_back(a);
          return false;
        },
        window);
    return out;
  }

  std::optional<msg::VesselState> WaitState(const std::string& vessel, const std::string& scenario,
                                            uint64_t tick) {
    return TakeUntil<msg::VesselState>(
        state_,
        [&](const msg::VesselState& s) {
          return s.vessel_id() == vessel && s.scenario_id() == scenario && s.tick() == tick;
        },
        kWait);
  }

 private:
  static bool Matched(fdds::DataWriter* w) {
    fdds::PublicationMatchedStatus st;
    return w->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK &&
           st.current_count > 0;
  }
  template <typename T, typename Pred>
  static std::optional<T> TakeUntil(fdds::DataReader* r, Pred want,
                                    std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    while (Clock::now() < deadline) {
      r->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 10'000'000));
      T data;
      fdds::SampleInfo info;
      while (r->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && want(data)) return data;
      }
    }
    return std::nullopt;
  }

  std::string session_;
  std::string error_;
  std::vector<msg::Join> joins_;
  std::optional<idl::Participant> dds_;
  fdds::DataWriter* announce_ = nullptr;
  fdds::DataWriter* assignment_ = nullptr;
  fdds::DataWriter* perception_ = nullptr;
  fdds::DataReader* join_ = nullptr;
  fdds::DataReader* helm_ = nullptr;
  fdds::DataReader* state_ = nullptr;
  fdds::DataReader* assess_ = nullptr;
};

/// A VesselState of `vessel` as the proctor would put it in a Perception.
inline msg::VesselState OwnState(const std::string& vessel, double x, double y, double heading,
                                 double speed) {
  msg::VesselState s;
  s.vessel_id(vessel);
  s.x_m(x);
  s.y_m(y);
  s.heading_deg(heading);
  s.speed_mps(speed);
  s.cog_deg(heading);
  s.sog_mps(speed);
  return s;
}

/// A perceived contact.
inline msg::ContactReport ContactReport(const std::string& observer, const std::string& contact,
                                        double x, double y, double heading, double speed,
                                        double range, double bearing) {
  msg::ContactReport c;
  c.observer_id(observer);
  c.contact_id(contact);
  c.x_m(x);
  c.y_m(y);
  c.heading_deg(heading);
  c.speed_mps(speed);
  c.range_m(range);
  c.true_bearing_deg(bearing);
  return c;
}

inline msg::Pose PoseOf(double x, double y, double heading, double speed) {
  msg::Pose p;
  p.x_m(x);
  p.y_m(y);
  p.heading_deg(heading);
  p.speed_mps(speed);
  return p;
}

}  // namespace roadtest::testing
