// roadtest vessel SDK: connects the autonomy of a vessel under test to a
// roadtest proctor, which runs the COLREGS road test. The SDK speaks the
// road-test protocol over DDS (docs/dds.md, "Road-test protocol") so that the
// vessel only answers one question per tick: given what I perceive, what is
// my helm order (or, when the vessel moves itself, my new state)?
//
// The vessel presents itself (VesselIdentity), the SDK joins the session and
// calls the vessel's Handler on the thread that called Run():
//   OnAssignment   once per scenario: start pose, route, truth mode;
//   OnTick         once per tick: own state + perceived contacts -> HelmOrder;
//   OnScenarioEnd  once per scenario.
// Run() returns when the session's last scenario has finished, on Stop(), or
// with an error Status. Nothing is thrown out of the SDK; every failure is a
// Status whose message starts with a stable id ("[roadtest.sdk.104] ...",
// table in docs/vessel-sdk.md).
//
// Frames and units (as common/angles.h): x_m metres east and y_m metres
// north of the scenario's local origin; headings, courses and bearings in
// compass degrees (0 = north, clockwise, [0, 360)); speeds m/s; times s.
//
// Example (the complete program is vessel_sdk/examples/hold_course.cc):
//
//   namespace sdk = roadtest::vessel_sdk;
//   class HoldCourse : public sdk::Handler {
//     std::optional<sdk::HelmOrder> OnTick(const sdk::TickInput& in) override {
//       return sdk::HelmOrder{in.own.heading_deg, in.own.speed_mps};
//     }
//   };
//   sdk::VesselIdentity id{.session = "s1", .vessel_id = "usv-7", ...};
//   std::unique_ptr<sdk::VesselClient> client;
//   sdk::Status st = sdk::VesselClient::Create(id, {}, &client);
//   HoldCourse vessel;
//   if (st.ok()) st = client->Run(vessel);
//   if (!st.ok()) std::cerr << st.ToString() << "\n";
//
// This header depends on the C++ standard library only (no Fast DDS, no
// spdlog); link target roadtest::vessel_sdk (find_package(roadtest)).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roadtest::vessel_sdk {

// --------------------------------------------------------------- Status

/// What kind of failure a Status reports, and when each is used.
enum class StatusCode {
  kOk = 0,
  /// A field of VesselIdentity or ClientOptions, or a value the Handler
  /// returned, breaks its contract. The message names the field and value.
  kInvalidArgument,
  /// Run() saw no SessionAnnounce of the session within join_timeout_s.
  kDeadlineExceeded,
  /// DDS could not be set up, a sample could not be written, or the proctor
  /// went away before the session finished.
  kUnavailable,
  /// Stop() was called.
  kCancelled,
  /// The call is not allowed in the client's state (Run() called twice).
  kFailedPrecondition,
  /// A Handler callback threw; the message carries its what().
  kInternal,
};

/// "OK", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "UNAVAILABLE", "CANCELLED",
/// "FAILED_PRECONDITION", "INTERNAL".
const char* StatusCodeName(StatusCode code);

/// The outcome of an SDK call: OK, or a code and a message that names the
/// thing, the field and the value, prefixed with a stable id, e.g.
///   [roadtest.dds.101] session_id = 's*' must be 1..64 characters of [A-Za-z0-9._-]
class [[nodiscard]] Status {
 public:
  /// OK.
  Status() = default;
  /// `code` kOk ignores `message`.
  Status(StatusCode code, std::string message);

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  /// Empty when ok().
  const std::string& message() const { return message_; }
  /// "OK" or "<CODE NAME>: <message>".
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

// ---------------------------------------------------------------- enums

/// How the vessel controls its motion (announced in its Join).
enum class ControlMode {
  kHelmCommands,  ///< the vessel answers ticks with HelmOrders; the proctor moves it
  kSelfReported,  ///< the vessel moves itself and reports its own state each tick
};

/// Who publishes the vessel's ground truth in a scenario (decided by the
/// proctor, given in the Assignment). The SDK answers ticks as the truth mode
/// asks: kProctorSimulated -> Handler::OnTick, kSelfReported ->
/// Handler::OnSelfReportedTick.
enum class TruthMode {
  kProctorSimulated,  ///< the proctor integrates the vessel's motion from its HelmOrders
  kSelfReported,      ///< the vessel reports its own state
};

/// How simulated time advances in a scenario.
enum class ClockMode {
  kLockStep,  ///< the next tick comes only after the vessel answered (or timed out)
  kRealTime,  ///< one tick every tick_period_s of wall-clock time
};

/// Which network the DDS participant uses.
enum class Network {
  kLoopback,  ///< UDP on 127.0.0.1 only, unicast discovery: one host (tests, CI, demos)
  kDefault,   ///< Fast DDS defaults (every interface, multicast discovery, shared
              ///< memory) or the XML profile in FASTRTPS_DEFAULT_PROFILES_FILE
  kUdp,       ///< UDPv4 on every interface, no shared memory: the vessel on its own
              ///< computer. Multicast discovery, or unicast to ClientOptions::peers,
              ///< or through ClientOptions::discovery_server (docs/dds.md)
  kShm,       ///< kLoopback plus Fast DDS shared memory for the samples: one host
              ///< whose local users are trusted, fastest (docs/dds.md,
              ///< "Transport: shared memory")
};

/// "loopback", "default", "udp" or "shm".
const char* NetworkName(Network network);
/// Parses "loopback", "default", "udp" or "shm" into `*network`; kInvalidArgument otherwise.
Status ParseNetwork(std::string_view name, Network* network);

// ---------------------------------------------------------- plain data

/// Who the vessel is. Sent once, in the Join; the proctor and the dossier
/// show it. Ids are 1..64 characters of [A-Za-z0-9._-].
struct VesselIdentity {
  /// Session id to join (the proctor's --session). Empty: the environment
  /// variable ROADTEST_SESSION, which `roadtest run` sets for the vessel.
  std::string session;
  std::string vessel_id;            ///< unique within the session
  std::string vendor;               ///< free text
  std::string vessel_name;          ///< free text
  std::string software_version;     ///< free text, e.g. "3.1.4"
  std::string vessel_type = "usv";  ///< e.g. "usv", "cargo" (the evaluator's vessel type)
  double length_m = 0.0;            ///< overall length, m; must be > 0
  double max_speed_mps = 0.0;       ///< maximum speed through the water, m/s; must be > 0
  double max_turn_rate_dps = 0.0;   ///< maximum rate of turn, deg/s; must be > 0
  ControlMode control_mode = ControlMode::kHelmCommands;
};

/// A point of the mission route.
struct Waypoint {
  double x_m = 0.0;  ///< metres east of the local origin
  double y_m = 0.0;  ///< metres north of the local origin
};

/// A position with heading and speed.
struct Pose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;  ///< compass, [0, 360)
  double speed_mps = 0.0;    ///< >= 0
};

/// What the vessel must do in one scenario, with the scenario's clock.
/// The scale the evaluator judges a scenario at (the suite's "evaluation":
/// its preset and ranges after overrides, docs/scoring.md). Metres. A vessel
/// tuned for ships is meaningless at usv scale (R_detect 300 m), so act on
/// these. Zero ranges and an empty preset: a proctor that sends none.
struct EvaluationRanges {
  std::string preset;        ///< "usv" | "ship"
  double detect_m = 0.0;     ///< R_detect: encounters are judged from this range
  double preferred_m = 0.0;  ///< R_pref: pass at least this far apart for full safety
  double minimum_m = 0.0;    ///< R_min: the minimum acceptable range at CPA
  double near_miss_m = 0.0;  ///< R_nm: closer is a near miss
  double collision_m = 0.0;  ///< R_col: closer is a collision
  /// The scenario's visibility: a contact farther away is not in sight and
  /// Rule 19 applies (Contact::in_sight false); 0 = not restricted.
  double visibility_m = 0.0;
};

/// Where a scenario's local frame lies on the earth: x_m east and y_m north
/// on the tangent plane at this point (WGS84), as in an imported traffic
/// situation.
struct GeoOrigin {
  double lat_deg = 0.0;  ///< WGS84 latitude of x_m = y_m = 0, degrees north
  double lon_deg = 0.0;  ///< WGS84 longitude, degrees east
};

struct Assignment {
  std::string scenario_id;
  std::uint32_t scenario_index = 0;  ///< 0-based position in the session
  std::uint32_t scenario_count = 1;  ///< scenarios in the session, >= 1
  ClockMode clock_mode = ClockMode::kLockStep;
  double tick_period_s = 0.0;  ///< simulated seconds per tick
  /// kRealTime: simulated seconds per wall-clock second (1 = real time; 10 =
  /// a paced clock ten times faster, `roadtest run --realtime --rate 10`), the
  /// time warp an autonomy on the wall clock must run at. 0 in kLockStep.
  double clock_rate = 0.0;
  double time_limit_s = 0.0;  ///< the scenario ends at t_s >= time_limit_s at the latest
  Pose start;                 ///< the vessel's pose at t_s = 0
  /// Route to follow when no encounter demands otherwise, in order of visit;
  /// empty = hold the start heading.
  std::vector<Waypoint> waypoints;
  double cruise_speed_mps = 0.0;  ///< speed along the route
  TruthMode truth_mode = TruthMode::kProctorSimulated;
  EvaluationRanges evaluation;  ///< how the vessel is judged in this scenario
  /// The scenario's frame on the earth, when it has one (a DNV traffic
  /// situation); unset: a local frame only.
  std::optional<GeoOrigin> origin;
};

/// The vessel's own kinematic state.
struct OwnState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_deg = 0.0;  ///< compass heading (bow direction), [0, 360)
  double speed_mps = 0.0;    ///< speed through the water, >= 0
  /// Course / speed over ground. Always set in a TickInput. In an answer to
  /// OnSelfReportedTick, unset means "equal to heading_deg / speed_mps".
  std::optional<double> cog_deg;
  std::optional<double> sog_mps;
};

/// What a vessel is under COLREGS Rule 3, which decides under Rule 18 who
/// keeps out of whose way (in this order on the wire, idl/roadtest.idl).
enum class VesselKind : std::uint8_t {
  kPowerDriven,                ///< Rule 3(b)
  kSailing,                    ///< Rule 3(c): under sail
  kFishing,                    ///< Rule 3(d): engaged in fishing
  kRestrictedManeuverability,  ///< Rule 3(g): restricted in her ability to manoeuvre
  kNotUnderCommand,            ///< Rule 3(f)
  kConstrainedByDraught,       ///< Rule 3(h)
};
/// "power-driven", "sailing", "fishing", "restricted-maneuverability",
/// "not-under-command", "constrained-by-draught".
const char* VesselKindName(VesselKind kind);

/// A fog signal (COLREGS Rule 35), in this order on the wire.
enum class FogSignal : std::uint8_t {
  kNone,               ///< none heard
  kOneProlonged,       ///< 35(a): a power-driven vessel making way
  kTwoProlonged,       ///< 35(b): a power-driven vessel under way but stopped
  kProlongedTwoShort,  ///< 35(c): NUC, RAM, CBD, sailing, engaged in fishing
};
/// "none", "one-prolonged", "two-prolonged", "prolonged-two-short".
const char* FogSignalName(FogSignal signal);

/// Another vessel as the vessel under test perceives it (with the scenario's
/// sensor noise, within its detection range).
struct Contact {
  std::string id;    ///< the contact's vessel id
  double x_m = 0.0;  ///< perceived position
  double y_m = 0.0;
  double heading_deg = 0.0;       ///< perceived heading, compass
  double speed_mps = 0.0;         ///< perceived speed, >= 0
  double range_m = 0.0;           ///< perceived range from the vessel under test
  double true_bearing_deg = 0.0;  ///< compass bearing of the contact from the vessel under test
  /// What the contact shows it is (lights, shapes, AIS). A value from a
  /// proctor built from a newer IDL, unknown to this SDK, arrives as
  /// kPowerDriven; nav_status still carries what the contact broadcast.
  VesselKind kind = VesselKind::kPowerDriven;
  /// The contact's AIS navigational status, 0-15 (ITU-R M.1371: 0 under way
  /// using engine, 2 not under command, 7 engaged in fishing, 8 under way
  /// sailing, ..., 15 undefined).
  int nav_status = 15;
  /// Seen from the vessel under test: within the scenario's visibility (or
  /// visibility not restricted). false = detected by radar only, not in
  /// sight (Rule 3(k)): Rule 19 applies, not Rules 11-18.
  bool in_sight = true;
  /// The last fog signal of this contact that the vessel under test heard
  /// (in restricted visibility the proctor sounds one for every contact
  /// every two minutes, heard within Annex III's range for her length), and
  /// when, s; kNone and unset when none was heard.
  FogSignal fog_signal = FogSignal::kNone;
  std::optional<double> fog_signal_t_s;
};

/// Everything the vessel may know at one tick.
struct TickInput {
  std::string scenario_id;
  std::uint64_t tick = 0;  ///< 0, 1, 2, ... within the scenario
  double t_s = 0.0;        ///< simulated time of the tick, s since the scenario started
  /// Own state: the proctor's truth (kProctorSimulated) or the vessel's own
  /// last report (kSelfReported).
  OwnState own;
  std::vector<Contact> contacts;
};

/// The vessel's order for one tick. The proctor steers toward it within the
/// vessel's max_turn_rate_dps and max_speed_mps.
struct HelmOrder {
  double desired_heading_deg = 0.0;  ///< compass; any finite value, sent wrapped to [0, 360)
  double desired_speed_mps = 0.0;    ///< finite, >= 0
  /// Non-empty: the vessel cannot go on with this scenario (its autonomy
  /// failed: a process died, the helm went quiet) and says why, in at most
  /// 240 characters. The proctor ends the scenario INCONCLUSIVE with
  /// "vessel abandoned the scenario: <reason>" at this tick (its heading,
  /// speed and risk assessments are not applied) and moves on to the next.
  std::string abandon_reason;
};

/// The role the vessel says it takes toward a contact (COLREGS Rule 7
/// self-assessment, in this order on the wire, idl/roadtest.idl).
enum class AssessedRole : std::uint8_t {
  kNone,                  ///< no role: no risk of collision
  kGiveWay,               ///< keeps out of the way (Rules 13, 15, 16, 18)
  kStandOn,               ///< keeps her course and speed (Rule 17)
  kHeadOn,                ///< Rule 14: each alters to starboard
  kRestrictedVisibility,  ///< Rule 19: the contact is not in sight
};
/// "none", "give-way", "stand-on", "head-on", "restricted-visibility".
const char* AssessedRoleName(AssessedRole role);

/// The vessel's own assessment of one contact under Rule 7: does a risk of
/// collision exist, and which role does it take. The evaluator scores it
/// against its own rule entry and role (docs/scoring.md 8.11); a vessel that
/// never reports has Rule 7 NOT EVALUATED, which a certification profile
/// may count as a failure of category II.
struct RiskAssessment {
  std::string contact_id;  ///< Contact::id; an id of [A-Za-z0-9._-], 1..64 characters
  bool risk_of_collision = false;
  AssessedRole role = AssessedRole::kNone;  ///< kNone when no risk
};

// -------------------------------------------------------------- handler

/// The vessel's autonomy, as the SDK sees it. Every callback runs on the
/// thread that called VesselClient::Run(), one at a time. A callback that
/// throws ends Run() with kInternal (the exception never leaves Run()).
class Handler {
 public:
  virtual ~Handler() = default;

  /// The vessel's assignment for a new scenario, before its first tick.
  virtual void OnAssignment(const Assignment& assignment) { (void)assignment; }

  /// Proctor-simulated truth: the helm order answering `input.tick`. Return
  /// std::nullopt to leave the tick unanswered (the proctor counts it as
  /// missed and the previous order holds).
  virtual std::optional<HelmOrder> OnTick(const TickInput& input) = 0;

  /// Self-reported truth: the vessel's own state at `input.t_s`, published
  /// as its VesselState for `input.tick`; std::nullopt leaves the tick
  /// unanswered. Vessels with ControlMode::kSelfReported must override it;
  /// the default ends Run() with kInvalidArgument [roadtest.sdk.107].
  virtual std::optional<OwnState> OnSelfReportedTick(const TickInput& input);

  /// Rule 7: the vessel's assessments after OnTick (or OnSelfReportedTick)
  /// for the same `input`, so that the autonomy can return what it decided
  /// there. The SDK sends those that changed (per contact, within the
  /// scenario) before the tick's answer; the proctor times each by the tick
  /// at which it arrives. Return nothing for a contact whose assessment
  /// stands. Called even when the tick is left unanswered. The default
  /// reports nothing.
  virtual std::vector<RiskAssessment> OnRiskAssessment(const TickInput& input) {
    (void)input;
    return {};
  }
  /// The scenario ended (FINISHED, or the proctor moved on to the next one).
  virtual void OnScenarioEnd(const std::string& scenario_id) { (void)scenario_id; }
};

// --------------------------------------------------------------- client

/// How the client reaches the proctor.
struct ClientOptions {
  /// DDS domain, [0, 232]. Unset: the environment variable ROADTEST_DOMAIN
  /// when set, else 0. Must equal the proctor's domain.
  std::optional<int> domain_id;
  /// Unset: the environment variable ROADTEST_NETWORK ("loopback" |
  /// "default" | "udp" | "shm"), which `roadtest run` sets for the vessel, else
  /// Network::kLoopback. Must let the vessel reach the proctor's network.
  std::optional<Network> network;
  /// Network::kUdp only: IPv4 addresses "a.b.c.d[,a.b.c.d...]" of the hosts
  /// to discover by unicast instead of multicast (the proctor's host, for a
  /// network without multicast). Unset: ROADTEST_PEERS when set, else none.
  std::optional<std::string> peers;
  /// Network::kUdp only: "IPv4[:PORT]" (PORT default 11811) of the Fast DDS
  /// Discovery Server (`roadtest run --discovery-server-listen`), for a
  /// network without multicast. Unset: ROADTEST_DISCOVERY_SERVER when set,
  /// else none.
  std::optional<std::string> discovery_server;
  /// How long Run() waits for the proctor's first SessionAnnounce of the
  /// session, s; finite, > 0.
  double join_timeout_s = 60.0;
  /// Folder of this vessel's DDS Security credentials (the six files
  /// `roadtest run` issues into OUT/security/vessel/, docs/dds.md
  /// "Security"). Unset: the environment variable ROADTEST_SECURITY when
  /// set, else none; empty: none (the road test runs with --insecure).
  std::optional<std::string> security_dir;
};

/// One vessel in one road-test session. Create() validates the identity and
/// options and creates every DDS entity; Run() joins and plays the session.
/// Destroy the client only after Run() has returned (Stop() first if it
/// runs on another thread); destruction leaves the DDS domain.
class VesselClient {
 public:
  /// On success sets `*client`; otherwise leaves it empty and returns
  /// kInvalidArgument (a field named in the message) or kUnavailable (DDS
  /// setup failed). Precondition: client != nullptr.
  static Status Create(const VesselIdentity& identity, const ClientOptions& options,
                       std::unique_ptr<VesselClient>* client);

  ~VesselClient();
  VesselClient(const VesselClient&) = delete;
  VesselClient& operator=(const VesselClient&) = delete;

  /// Publishes the Join and plays the session with `handler` until the last
  /// scenario (scenario_index == scenario_count - 1) is FINISHED (OK), Stop()
  /// (kCancelled), no SessionAnnounce within join_timeout_s
  /// (kDeadlineExceeded), the proctor going away (kUnavailable), or a
  /// callback failure (kInternal, kInvalidArgument). Blocks the calling
  /// thread; may be called once per client (again: kFailedPrecondition).
  Status Run(Handler& handler);

  /// Makes Run() return kCancelled as soon as the callback in progress, if
  /// any, returns; a later Run() returns kCancelled at once. Thread-safe;
  /// not async-signal-safe (call it from a thread, not a signal handler).
  void Stop();

  const VesselIdentity& identity() const;
  /// The domain in use (options or ROADTEST_DOMAIN resolved).
  int domain_id() const;
  /// The network in use (options or ROADTEST_NETWORK, ROADTEST_PEERS and
  /// ROADTEST_DISCOVERY_SERVER resolved), for logs: "udp, discovery server
  /// 10.77.0.1:11811".
  std::string network() const;

 private:
  struct Impl;
  explicit VesselClient(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace roadtest::vessel_sdk
