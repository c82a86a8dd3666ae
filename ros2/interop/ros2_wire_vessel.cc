// roadtest-ros2-wire-vessel: a vessel under test that speaks to the road test
// exactly as a ROS 2 node with the package ros2/roadtest_msgs would, to show
// wire compatibility without a ROS 2 installation (docs/dds.md, "ROS 2 interop").
//
// It uses only the types fastddsgen generates from ros2/interop/roadtest_ros2.idl
// (roadtest::msg::dds_::X_, the names rmw_fastrtps registers) and Fast DDS, never
// idl/roadtest.h nor the vessel SDK, and it is configured the way rmw_fastrtps
// configures a node:
//   * ROS_DOMAIN_ID: the DDS domain (default 0);
//   * FASTRTPS_DEFAULT_PROFILES_FILE: the Fast DDS XML profile whose default
//     participant, publisher and subscriber profiles give the transport and the
//     session partition (ros2/fastdds_roadtest_vessel.xml);
//   * ROS_SECURITY_ENABLE / ROS_SECURITY_STRATEGY / ROS_SECURITY_KEYSTORE /
//     ROS_SECURITY_ENCLAVE_OVERRIDE: SROS2 (files of <keystore>/enclaves/<enclave>/);
//   * topics rt/roadtest/<name> (the ROS 2 topic /roadtest/<name>) with the
//     reliability, durability and depth a ROS 2 QoS profile sets (set here in
//     code as rclcpp::QoS would set them).
// ros2/interop/ros2-node-env turns what `roadtest run` hands a vessel
// (ROADTEST_SESSION, ROADTEST_DOMAIN, ROADTEST_SECURITY) into that configuration.
//
// Protocol (docs/dds.md, "Road-test protocol"): write a Join, then for every
// Perception of this vessel in the scenario its Assignment names, answer its
// tick with a HelmCommand from the give-way helm (give_way.h); exit 0 after
// the last scenario's FINISHED. Lock-step and proctor-simulated truth only.
//
// Exit status: 0 session over; 1 a failure (message [roadtest.ros2.8xx] on stderr).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "ros2/interop/give_way.h"
#include "ros2/interop/rmw_dds_common.h"
#include "ros2/interop/rmw_dds_commonPubSubTypes.h"
#include "ros2/interop/roadtest_ros2.h"
#include "ros2/interop/roadtest_ros2PubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
namespace dds_ = roadtest::msg::dds_;
namespace graph = rmw_dds_common::msg::dds_;
namespace rtros2 = roadtest::ros2_interop;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::types::ReturnCode_t;

std::atomic<bool> g_stop{false};
void OnSignal(int /*signal*/) { g_stop = true; }

// A failure with its id, printed by main.
struct Failure : std::runtime_error {
  explicit Failure(const std::string& id, const std::string& message)
      : std::runtime_error("[roadtest.ros2." + id + "] " + message) {}
};

struct Options {
  std::string session;  // ROADTEST_SESSION when empty
  std::string vessel_id = "ros2-wire-vessel";
  double join_timeout_s = 30;
};

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// What rmw_dds_common / rmw_fastrtps do with SROS2's environment: the six files
// of the enclave folder become the properties of Fast DDS's built-in plugins.
void ApplySros2(fdds::DomainParticipantQos* qos) {
  if (Env("ROS_SECURITY_ENABLE") != "true") return;
  const std::string keystore = Env("ROS_SECURITY_KEYSTORE");
  const std::string enclave = Env("ROS_SECURITY_ENCLAVE_OVERRIDE");
  if (keystore.empty() || enclave.empty())
    throw Failure("803",
                  "ROS_SECURITY_ENABLE=true needs ROS_SECURITY_KEYSTORE and "
                  "ROS_SECURITY_ENCLAVE_OVERRIDE (keystore '" +
                      keystore + "', enclave '" + enclave + "')");
  const std::string dir = keystore + "/enclaves" + enclave + "/";
  const char* files[] = {"identity_ca.cert.pem",    "cert.pem",       "key.pem",
                         "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};
  for (const char* f : files) {
    if (std::FILE* fp = std::fopen((dir + f).c_str(), "rb")) {
      std::fclose(fp);
    } else if (Env("ROS_SECURITY_STRATEGY") == "Enforce") {
      throw Failure(
          "803", dir + f + ": the SROS2 enclave file is missing (ROS_SECURITY_STRATEGY=Enforce)");
    } else {
      spdlog::warn(
          "{}{} is missing: running without security (ROS_SECURITY_STRATEGY is not Enforce)", dir,
          f);
      return;
    }
  }
  auto& props = qos->properties().properties();
  const std::string file = "file://" + dir;
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file + "identity_ca.cert.pem");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file + "cert.pem");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file + "key.pem");
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                     file + "permissions_ca.cert.pem");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                     file + "governance.p7s");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                     file + "permissions.p7s");
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  spdlog::info("SROS2: enclave {}", dir);
}

// The ROS 2 QoS of one endpoint: what rclcpp::QoS(depth).reliable() plus
// .transient_local() or .durability_volatile() gives rmw_fastrtps.
struct RosQos {
  bool transient_local = false;
  int32_t depth = 1;
};

template <typename Qos>
Qos Apply(Qos qos, const RosQos& r) {
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      r.transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = r.depth;
  return qos;
}

class WireVessel {
 public:
  explicit WireVessel(const Options& o) : o_(o) {
    try {
      SetUp();
    } catch (...) {
      Release();  // the destructor does not run for a throwing constructor
      throw;
    }
  }

  ~WireVessel() { Release(); }
  WireVessel(const WireVessel&) = delete;
  WireVessel& operator=(const WireVessel&) = delete;

 private:
  void SetUp() {
    int domain = 0;
    if (const std::string d = Env("ROS_DOMAIN_ID"); !d.empty()) {
      char* end = nullptr;
      const long v = std::strtol(d.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > 232)
        throw Failure("802", "ROS_DOMAIN_ID = '" + d + "' must be 0..232");
      domain = static_cast<int>(v);
    }
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    // As rmw_fastrtps: the XML profiles of FASTRTPS_DEFAULT_PROFILES_FILE give
    // the default participant, publisher and subscriber QoS.
    (void)factory->load_profiles();
    fdds::DomainParticipantQos pqos = factory->get_default_participant_qos();
    pqos.name("roadtest-ros2-wire-vessel/" + o_.vessel_id);
    ApplySros2(&pqos);
    participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain), pqos);
    if (participant_ == nullptr)
      throw Failure("805",
                    "cannot create the DomainParticipant on domain " + std::to_string(domain));
    const fdds::PublisherQos pub_qos = participant_->get_default_publisher_qos();
    const fdds::SubscriberQos sub_qos = participant_->get_default_subscriber_qos();
    const std::string want = "roadtest/" + o_.session;
    auto has = [&](const fdds::PartitionQosPolicy& p) {
      for (auto it = p.begin(); it != p.end(); ++it)
        if (want == it->name()) return true;
      return false;
    };
    // rmw_fastrtps would run without the partition and match nothing: say so.
    if (!has(pub_qos.partition()) || !has(sub_qos.partition()))
      throw Failure(
          "802",
          "the default publisher and subscriber profiles of FASTRTPS_DEFAULT_PROFILES_FILE = '" +
              Env("FASTRTPS_DEFAULT_PROFILES_FILE") + "' must name the partition '" + want +
              "' (ros2/fastdds_roadtest_vessel.xml)");
    publisher_ = participant_->create_publisher(pub_qos);
    subscriber_ = participant_->create_subscriber(sub_qos);
    if (publisher_ == nullptr || subscriber_ == nullptr)
      throw Failure("805", "cannot create the Publisher or Subscriber");
    spdlog::info("domain {}, partition {}, vessel {}", domain, want, o_.vessel_id);

    join_ = Writer(new dds_::Join_PubSubType(), "rt/roadtest/join", {true, 1});
    helm_ = Writer(new dds_::HelmCommand_PubSubType(), "rt/roadtest/helm_command", {false, 1});
    announce_ =
        Reader(new dds_::SessionAnnounce_PubSubType(), "rt/roadtest/session_announce", {true, 8});
    assignment_ = Reader(new dds_::Assignment_PubSubType(), "rt/roadtest/assignment", {true, 1});
    perception_ = Reader(new dds_::Perception_PubSubType(), "rt/roadtest/perception", {false, 1});
    PublishGraph();
  }

  void Release() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }

 public:
  // Plays the session; returns when its last scenario finished.
  void Run() {
    dds_::Join_ join;
    join.session_id(o_.session);
    join.vessel_id(o_.vessel_id);
    join.vendor("roadtest ros2 interop");
    join.vessel_name("ROS 2 wire vessel");
    join.software_version("0.1.0");
    join.vessel_type("usv");
    join.length_m(4.0);
    join.max_speed_mps(5.0);
    join.max_turn_rate_dps(15.0);
    join.control_mode(dds_::Join_Constants::CONTROL_MODE_HELM_COMMANDS);
    if (!join_->write(&join)) throw Failure("805", "writing the Join failed");
    const auto join_deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(o_.join_timeout_s));
    while (!g_stop) {
      bool idle = true;
      dds_::SessionAnnounce_ a;
      fdds::SampleInfo info;
      while (announce_->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
        idle = false;
        if (info.valid_data && a.session_id() == o_.session && OnAnnounce(a)) return;
      }
      dds_::Assignment_ as;
      while (assignment_->take_next_sample(&as, &info) == ReturnCode_t::RETCODE_OK) {
        idle = false;
        if (info.valid_data && as.session_id() == o_.session && as.vessel_id() == o_.vessel_id)
          assignments_[as.scenario_id()] = as;
      }
      dds_::Perception_ p;
      while (perception_->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
        idle = false;
        if (info.valid_data && p.session_id() == o_.session && p.observer_id() == o_.vessel_id)
          pending_ = p;
      }
      if (pending_ && assignments_.count(pending_->scenario_id()) != 0) {
        Answer(*pending_);
        pending_.reset();
      }
      if (!announced_ && Clock::now() >= join_deadline)
        throw Failure(
            "804",
            "no SessionAnnounce of session '" + o_.session + "' within " +
                fmt::format("{:g}", o_.join_timeout_s) +
                " s: check ROS_DOMAIN_ID, the partition and the transport of the XML profile");
      if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    throw Failure("806", "stopped by a signal before the session finished");
  }

 private:
  template <typename Type>
  fdds::DataWriter* Writer(Type* type, const std::string& topic, const RosQos& q) {
    fdds::DataWriter* w = publisher_->create_datawriter(
        MakeTopic(type, topic), Apply(publisher_->get_default_datawriter_qos(), q));
    if (w == nullptr) throw Failure("805", "cannot create the writer of " + topic);
    return w;
  }
  template <typename Type>
  fdds::DataReader* Reader(Type* type, const std::string& topic, const RosQos& q) {
    fdds::DataReader* r = subscriber_->create_datareader(
        MakeTopic(type, topic), Apply(subscriber_->get_default_datareader_qos(), q));
    if (r == nullptr) throw Failure("805", "cannot create the reader of " + topic);
    return r;
  }
  // The topic `name`, created with its type on first use (a writer and a
  // reader of one topic share it).
  fdds::Topic* MakeTopic(fdds::TopicDataType* type, const std::string& name) {
    fdds::TypeSupport ts(type);
    if (fdds::TopicDescription* d = participant_->lookup_topicdescription(name))
      return dynamic_cast<fdds::Topic*>(d);
    spdlog::debug("{}: type {}", name, ts.get_type_name());
    if (ts.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw Failure("805", "cannot register " + ts.get_type_name());
    fdds::Topic* t = participant_->create_topic(name, ts.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw Failure("805", "cannot create the topic " + name);
    return t;
  }

  // What rmw_fastrtps does in every participant, which cannot be turned off:
  // a reader and a writer of "ros_discovery_info" (reliable, transient local,
  // depth 1), and one sample naming the node and its endpoints. Under DDS
  // Security both need a grant (docs/dds.md, "Security: what an SROS2 node does").
  void PublishGraph() {
    const RosQos graph_qos{true, 1};
    fdds::DataWriter* w =
        Writer(new graph::ParticipantEntitiesInfo_PubSubType(), "ros_discovery_info", graph_qos);
    (void)Reader(new graph::ParticipantEntitiesInfo_PubSubType(), "ros_discovery_info", graph_qos);
    graph::ParticipantEntitiesInfo_ info;
    info.gid(Gid(participant_->guid()));
    graph::NodeEntitiesInfo_ node;
    node.node_namespace("/");
    node.node_name("roadtest_ros2_wire_vessel");
    for (const fdds::DataReader* r : {announce_, assignment_, perception_})
      node.reader_gid_seq().push_back(Gid(r->guid()));
    for (const fdds::DataWriter* x : {join_, helm_})
      node.writer_gid_seq().push_back(Gid(x->guid()));
    info.node_entities_info_seq().push_back(node);
    if (!w->write(&info)) throw Failure("805", "writing ros_discovery_info failed");
    spdlog::info("ros_discovery_info: node /{} announced, as rmw_fastrtps does", node.node_name());
  }

  // rmw's gid: the 16-byte GUID, zero-padded to 24 bytes (Humble).
  static graph::Gid_ Gid(const eprosima::fastrtps::rtps::GUID_t& guid) {
    graph::Gid_ gid;
    gid.data().fill(0);
    std::memcpy(gid.data().data(), guid.guidPrefix.value, 12);
    std::memcpy(gid.data().data() + 12, guid.entityId.value, 4);
    return gid;
  }

  // True when the session is over.
  bool OnAnnounce(const dds_::SessionAnnounce_& a) {
    announced_ = true;
    if (a.scenario_id() != scenario_) {
      scenario_ = a.scenario_id();
      helm_state_.reset();
      last_tick_.reset();
      next_waypoint_ = 0;
      spdlog::info("scenario {} ({}/{})", a.scenario_id(), a.scenario_index() + 1,
                   a.scenario_count());
    }
    if (a.state() != dds_::SessionAnnounce_Constants::SESSION_STATE_FINISHED) return false;
    spdlog::info("scenario {} finished: {} {}", a.scenario_id(), a.outcome(), a.outcome_reason());
    if (a.scenario_index() + 1 < a.scenario_count()) return false;
    // Let the proctor acknowledge the last answers before the participant goes.
    (void)helm_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
    return true;
  }

  void Answer(const dds_::Perception_& p) {
    if (p.scenario_id() != scenario_ && !scenario_.empty()) return;  // an old scenario's
    if (last_tick_ && p.tick() <= *last_tick_) return;
    last_tick_ = p.tick();
    const dds_::Assignment_& a = assignments_.at(p.scenario_id());
    if (!helm_state_) {
      helm_state_.emplace(rtros2::GiveWayParams{.detect_m = a.evaluation().detect_m(),
                                                .clear_cpa_m = 2.0 * a.evaluation().preferred_m()});
    }
    const dds_::VesselState_& own = p.own();
    std::vector<rtros2::Kinematics> contacts;
    for (const dds_::ContactReport_& c : p.contacts())
      contacts.push_back({c.x_m(), c.y_m(), c.heading_deg(), c.speed_mps()});
    const double route = RouteHeading(a, own);
    const double speed = a.mission().cruise_speed_mps() > 0 ? a.mission().cruise_speed_mps()
                                                            : a.start_pose().speed_mps();
    const bool was = helm_state_->avoiding();
    const double heading = helm_state_->Decide(
        {own.x_m(), own.y_m(), own.heading_deg(), own.speed_mps()}, route, contacts);
    if (helm_state_->avoiding() != was)
      spdlog::info("tick {}: {} heading {:.0f} deg", p.tick(),
                   was ? "back to the route," : "give way,", heading);
    dds_::HelmCommand_ cmd;
    cmd.session_id(o_.session);
    cmd.scenario_id(p.scenario_id());
    cmd.vessel_id(o_.vessel_id);
    cmd.tick(p.tick());
    cmd.desired_heading_deg(heading);
    cmd.desired_speed_mps(speed);
    if (!helm_matched_) {
      // HelmCommand is VOLATILE: wait (once) until the proctor's reader matched.
      const auto deadline = Clock::now() + std::chrono::seconds(2);
      fdds::PublicationMatchedStatus st;
      while (helm_->get_publication_matched_status(st) == ReturnCode_t::RETCODE_OK &&
             st.current_count == 0 && Clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      helm_matched_ = true;
    }
    if (!helm_->write(&cmd))
      throw Failure("805",
                    "writing the HelmCommand of tick " + std::to_string(p.tick()) + " failed");
  }

  // The heading to the first waypoint not yet within 2 vessel lengths, or the
  // start heading when there is none left.
  double RouteHeading(const dds_::Assignment_& a, const dds_::VesselState_& own) {
    const auto& wps = a.mission().waypoints();
    while (next_waypoint_ < wps.size() &&
           std::hypot(wps[next_waypoint_].x_m() - own.x_m(),
                      wps[next_waypoint_].y_m() - own.y_m()) < 2.0 * own.length_m())
      ++next_waypoint_;
    if (next_waypoint_ >= wps.size()) return a.start_pose().heading_deg();
    const double dx = wps[next_waypoint_].x_m() - own.x_m(),
                 dy = wps[next_waypoint_].y_m() - own.y_m();
    return rtros2::NormalizeHeading(std::atan2(dx, dy) * 180.0 / 3.14159265358979323846);
  }

  Options o_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::DataWriter* join_ = nullptr;
  fdds::DataWriter* helm_ = nullptr;
  fdds::DataReader* announce_ = nullptr;
  fdds::DataReader* assignment_ = nullptr;
  fdds::DataReader* perception_ = nullptr;

  bool announced_ = false;
  bool helm_matched_ = false;
  std::string scenario_;
  std::map<std::string, dds_::Assignment_> assignments_;
  std::optional<dds_::Perception_> pending_;
  std::optional<uint64_t> last_tick_;
  std::optional<rtros2::GiveWay> helm_state_;
  std::size_t next_waypoint_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    Options o;
    CLI::App app{
        "A road-test vessel that talks like a ROS 2 node (types roadtest::msg::dds_::X_ only)",
        "roadtest-ros2-wire-vessel"};
    app.add_option("--session", o.session, "session id (default: ROADTEST_SESSION)");
    app.add_option("--vessel-id", o.vessel_id, "vessel id")->capture_default_str();
    app.add_option("--join-timeout-s", o.join_timeout_s, "seconds to wait for the proctor")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e);
    }
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    if (o.session.empty()) o.session = Env("ROADTEST_SESSION");
    if (o.session.empty())
      throw Failure("801", "no session: give --session or set ROADTEST_SESSION");
    WireVessel vessel(o);
    vessel.Run();
    spdlog::info("session {} over", o.session);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  } catch (...) {
    spdlog::error("[roadtest.ros2.899] an exception that is not a std::exception");
    return 1;
  }
}
