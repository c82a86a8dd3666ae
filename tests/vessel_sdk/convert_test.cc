// Confirms the vessel SDK's contract on what users give it and what it sends,
// without DDS (vessel_sdk/internal/convert.h):
//   * VesselIdentity and ClientOptions are validated with pinned messages
//     naming the field and the value; an invalid session id becomes the
//     Status text of idl::PartitionFor ([roadtest.dds.101]), not an exception;
//   * the domain comes from the options, else ROADTEST_DOMAIN, else 0; the
//     network from the options, else ROADTEST_NETWORK (ROADTEST_PEERS,
//     ROADTEST_DISCOVERY_SERVER), else loopback, bad values named;
//   * samples map field by field (Join, Assignment + announce, Perception),
//     answers are validated, headings wrapped to [0, 360), unset cog/sog of a
//     self-reported state default to heading/speed;
//   * Status and Network names.
#include "vessel_sdk/internal/convert.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "idl/roadtest.h"
#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk {
namespace {

using internal::NetworkEnvironment;
using internal::ResolveNetwork;
using internal::ResolveOptions;
using internal::ValidateIdentity;

VesselIdentity GoodIdentity() {
  VesselIdentity id;
  id.session = "s1";
  id.vessel_id = "usv-7";
  id.vendor = "Acme";
  id.vessel_name = "Sea Trial 7";
  id.software_version = "3.1.4";
  id.vessel_type = "usv";
  id.length_m = 12.5;
  id.max_speed_mps = 9.75;
  id.max_turn_rate_dps = 6.5;
  id.control_mode = ControlMode::kSelfReported;
  return id;
}

TEST(Status, DefaultIsOkAndToStringNamesTheCode) {
  EXPECT_TRUE(Status().ok());
  EXPECT_EQ(Status().ToString(), "OK");
  const Status s(StatusCode::kDeadlineExceeded, "[roadtest.sdk.104] late");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kDeadlineExceeded);
  EXPECT_EQ(s.ToString(), "DEADLINE_EXCEEDED: [roadtest.sdk.104] late");
  // An OK status carries no message.
  EXPECT_EQ(Status(StatusCode::kOk, "ignored").message(), "");
}

TEST(Network, ParsesTheTwoNamesAndRejectsOthers) {
  Network n = Network::kDefault;
  ASSERT_TRUE(ParseNetwork("loopback", &n).ok());
  EXPECT_EQ(n, Network::kLoopback);
  ASSERT_TRUE(ParseNetwork("default", &n).ok());
  EXPECT_EQ(n, Network::kDefault);
  ASSERT_TRUE(ParseNetwork("udp", &n).ok());
  EXPECT_EQ(n, Network::kUdp);
  ASSERT_TRUE(ParseNetwork("shm", &n).ok());
  EXPECT_EQ(n, Network::kShm);
  const Status bad = ParseNetwork("lan", &n);
  EXPECT_EQ(bad.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(
      bad.message(),
      "[roadtest.sdk.102] network = 'lan' must be \"loopback\", \"default\", \"udp\" or \"shm\"");
  EXPECT_STREQ(NetworkName(Network::kLoopback), "loopback");
  EXPECT_STREQ(NetworkName(Network::kUdp), "udp");
  EXPECT_STREQ(NetworkName(Network::kShm), "shm");
}

TEST(Network, ComesFromTheOptionsThenRoadtestNetworkThenLoopback) {
  ClientOptions o;
  idl::NetworkOptions n;
  n.mode = idl::NetworkMode::kDefault;
  ASSERT_TRUE(ResolveNetwork(o, {}, &n).ok());
  EXPECT_EQ(n.mode, idl::NetworkMode::kLoopback);  // nothing set: one host
  ASSERT_TRUE(ResolveNetwork(o, {.network = "udp"}, &n).ok());
  EXPECT_EQ(n.mode, idl::NetworkMode::kUdp);
  ASSERT_TRUE(ResolveNetwork(o, {.network = "shm"}, &n).ok());  // `roadtest run --network shm`
  EXPECT_EQ(n.mode, idl::NetworkMode::kShm);
  o.network = Network::kDefault;
  ASSERT_TRUE(ResolveNetwork(o, {.network = "udp"}, &n).ok());  // the option wins
  EXPECT_EQ(n.mode, idl::NetworkMode::kDefault);
}

TEST(Network, PeersAndDiscoveryServerComeFromTheOptionsThenTheEnvironment) {
  ClientOptions o;
  idl::NetworkOptions n;
  const NetworkEnvironment env{
      .network = "udp", .peers = "10.77.0.1, 10.77.0.3", .discovery_server = "10.77.0.1:11811"};
  ASSERT_TRUE(ResolveNetwork(o, env, &n).ok());
  EXPECT_EQ(n.peers, (std::vector<std::string>{"10.77.0.1", "10.77.0.3"}));
  EXPECT_EQ(n.discovery_server, "10.77.0.1:11811");
  o.peers = "";  // set but empty: no peers, whatever the environment says
  o.discovery_server = "10.0.0.9";
  ASSERT_TRUE(ResolveNetwork(o, env, &n).ok());
  EXPECT_TRUE(n.peers.empty());
  EXPECT_EQ(n.discovery_server, "10.0.0.9");
}

TEST(Network, BadValuesNameTheVariableOrFieldAndTheValue) {
  idl::NetworkOptions n;
  ClientOptions o;
  const struct {
    NetworkEnvironment env;
    const char* message;
  } cases[] = {
      {{.network = "lan"},
       "[roadtest.sdk.102] ROADTEST_NETWORK = 'lan' must be \"loopback\", \"default\", \"udp\" or "
       "\"shm\""},
      {{.network = ""},
       "[roadtest.sdk.102] ROADTEST_NETWORK = '' must be \"loopback\", \"default\", \"udp\" or "
       "\"shm\""},
      {{.network = "udp", .peers = "proctor-host"},
       "[roadtest.sdk.102] ROADTEST_PEERS = 'proctor-host' must be IPv4 addresses separated by "
       "commas ('proctor-host' is not one)"},
      {{.network = "udp", .discovery_server = "10.77.0.1:99999"},
       "[roadtest.sdk.102] ROADTEST_DISCOVERY_SERVER = '10.77.0.1:99999' must be IPv4[:PORT] "
       "with PORT in 1..65535, e.g. 10.77.0.1:11811"},
      // A discovery server without udp would be ignored silently: refused instead.
      {{.discovery_server = "10.77.0.1"},
       "[roadtest.sdk.102] ROADTEST_DISCOVERY_SERVER = '10.77.0.1' needs network \"udp\", but the "
       "network is \"loopback\" (the default; set ROADTEST_NETWORK=udp)"},
      {{.network = "default", .peers = "10.77.0.1"},
       "[roadtest.sdk.102] ROADTEST_PEERS = '10.77.0.1' needs network \"udp\", but the network "
       "is \"default\" (from ROADTEST_NETWORK)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    const Status st = ResolveNetwork(o, c.env, &n);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(st.message(), c.message);
  }
  o.network = Network::kLoopback;
  o.peers = "10.77.0.1";
  EXPECT_EQ(ResolveNetwork(o, {}, &n).message(),
            "[roadtest.sdk.102] ClientOptions.peers = '10.77.0.1' needs network \"udp\", but the "
            "network is \"loopback\" (from ClientOptions.network)");
}

TEST(Identity, AValidIdentityPasses) { EXPECT_TRUE(ValidateIdentity(GoodIdentity()).ok()); }

TEST(Identity, InvalidSessionIsTheDds101TextAsAStatus) {
  VesselIdentity id = GoodIdentity();
  id.session = "s*";
  const Status st = ValidateIdentity(id);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.dds.101] session_id = 's*' must be 1..64 characters of [A-Za-z0-9._-]");
}

TEST(Identity, EveryCheckedFieldIsNamedWithItsValue) {
  struct Case {
    const char* what;
    void (*edit)(VesselIdentity&);
    const char* message;
  };
  const Case cases[] = {
      {"empty session", [](VesselIdentity& i) { i.session = ""; },
       "[roadtest.dds.101] session_id = '' must be 1..64 characters of [A-Za-z0-9._-]"},
      {"vessel id with a space", [](VesselIdentity& i) { i.vessel_id = "usv 7"; },
       "[roadtest.sdk.101] VesselIdentity.vessel_id = 'usv 7' must be 1..64 characters of "
       "[A-Za-z0-9._-]"},
      {"length unset", [](VesselIdentity& i) { i.length_m = 0.0; },
       "[roadtest.sdk.101] VesselIdentity.length_m = 0 must be finite and > 0"},
      {"negative speed", [](VesselIdentity& i) { i.max_speed_mps = -2.5; },
       "[roadtest.sdk.101] VesselIdentity.max_speed_mps = -2.5 must be finite and > 0"},
      {"NaN turn rate",
       [](VesselIdentity& i) { i.max_turn_rate_dps = std::numeric_limits<double>::quiet_NaN(); },
       "[roadtest.sdk.101] VesselIdentity.max_turn_rate_dps = nan must be finite and > 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    VesselIdentity id = GoodIdentity();
    c.edit(id);
    const Status st = ValidateIdentity(id);
    EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(st.message(), c.message);
  }
}

TEST(Options, DomainComesFromOptionsThenEnvironmentThenZero) {
  int domain = -1;
  ClientOptions o;
  ASSERT_TRUE(ResolveOptions(o, nullptr, &domain).ok());
  EXPECT_EQ(domain, 0);
  ASSERT_TRUE(ResolveOptions(o, "42", &domain).ok());
  EXPECT_EQ(domain, 42);
  o.domain_id = 7;
  ASSERT_TRUE(ResolveOptions(o, "42", &domain).ok());  // the option wins
  EXPECT_EQ(domain, 7);
}

TEST(Options, OutOfRangeOrMalformedValuesAreNamed) {
  int domain = -1;
  ClientOptions o;
  EXPECT_EQ(ResolveOptions(o, "x1", &domain).message(),
            "[roadtest.sdk.102] ROADTEST_DOMAIN = 'x1' must be an integer in [0, 232]");
  EXPECT_EQ(ResolveOptions(o, "233", &domain).message(),
            "[roadtest.sdk.102] ROADTEST_DOMAIN = '233' must be an integer in [0, 232]");
  EXPECT_EQ(ResolveOptions(o, "", &domain).message(),
            "[roadtest.sdk.102] ROADTEST_DOMAIN = '' must be an integer in [0, 232]");
  o.domain_id = -1;
  EXPECT_EQ(ResolveOptions(o, nullptr, &domain).message(),
            "[roadtest.sdk.102] ClientOptions.domain_id = -1 must be in [0, 232]");
  o.domain_id.reset();
  o.join_timeout_s = 0.0;
  const Status st = ResolveOptions(o, nullptr, &domain);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.102] ClientOptions.join_timeout_s = 0 must be finite and > 0");
}

TEST(Convert, JoinCarriesEveryIdentityField) {
  const msg::Join j = internal::ToJoin(GoodIdentity());
  EXPECT_EQ(j.session_id(), "s1");
  EXPECT_EQ(j.vessel_id(), "usv-7");
  EXPECT_EQ(j.vendor(), "Acme");
  EXPECT_EQ(j.vessel_name(), "Sea Trial 7");
  EXPECT_EQ(j.software_version(), "3.1.4");
  EXPECT_EQ(j.vessel_type(), "usv");
  EXPECT_EQ(j.length_m(), 12.5);
  EXPECT_EQ(j.max_speed_mps(), 9.75);
  EXPECT_EQ(j.max_turn_rate_dps(), 6.5);
  EXPECT_EQ(j.control_mode(), msg::CONTROL_MODE_SELF_REPORTED);
}

TEST(Convert, AssignmentTakesRouteFromTheSampleAndClockFromTheAnnounce) {
  msg::Assignment m;
  m.session_id("s1");
  m.scenario_id("crossing-45");
  m.vessel_id("usv-7");
  msg::Pose p;
  p.x_m(-100.0);
  p.y_m(20.0);
  p.heading_deg(45.0);
  p.speed_mps(3.0);
  m.start_pose(p);
  msg::Waypoint w;
  w.x_m(1.0);
  w.y_m(2.0);
  m.mission().waypoints().push_back(w);
  w.x_m(3.0);
  m.mission().waypoints().push_back(w);
  m.mission().cruise_speed_mps(4.0);
  m.truth_mode(msg::TRUTH_MODE_SELF_REPORTED);
  m.evaluation().preset("usv");
  m.evaluation().detect_m(300.0);
  m.evaluation().preferred_m(80.0);  // a suite's override of the usv 50 m
  m.evaluation().minimum_m(25.0);
  m.evaluation().near_miss_m(10.0);
  m.evaluation().collision_m(3.0);
  m.evaluation().visibility_m(150.0);
  msg::SessionAnnounce a;
  a.scenario_id("crossing-45");
  a.scenario_index(2);
  a.scenario_count(5);
  a.clock_mode(msg::CLOCK_MODE_REAL_TIME);
  a.tick_period_s(0.5);
  a.time_limit_s(600.0);

  const Assignment got = internal::ToAssignment(m, a);
  EXPECT_EQ(got.scenario_id, "crossing-45");
  EXPECT_EQ(got.evaluation.preset, "usv");
  EXPECT_EQ(got.evaluation.detect_m, 300.0);
  EXPECT_EQ(got.evaluation.preferred_m, 80.0);
  EXPECT_EQ(got.evaluation.minimum_m, 25.0);
  EXPECT_EQ(got.evaluation.near_miss_m, 10.0);
  EXPECT_EQ(got.evaluation.collision_m, 3.0);
  EXPECT_EQ(got.evaluation.visibility_m, 150.0);
  EXPECT_EQ(got.scenario_index, 2u);
  EXPECT_EQ(got.scenario_count, 5u);
  EXPECT_EQ(got.clock_mode, ClockMode::kRealTime);
  EXPECT_EQ(got.tick_period_s, 0.5);
  EXPECT_EQ(got.clock_rate, 1.0);  // no rate announced (an older proctor): real time
  EXPECT_EQ(got.time_limit_s, 600.0);
  EXPECT_EQ(got.start.x_m, -100.0);
  EXPECT_EQ(got.start.y_m, 20.0);
  EXPECT_EQ(got.start.heading_deg, 45.0);
  EXPECT_EQ(got.start.speed_mps, 3.0);
  ASSERT_EQ(got.waypoints.size(), 2u);
  EXPECT_EQ(got.waypoints[1].x_m, 3.0);
  EXPECT_EQ(got.waypoints[1].y_m, 2.0);
  EXPECT_EQ(got.cruise_speed_mps, 4.0);
  EXPECT_EQ(got.truth_mode, TruthMode::kSelfReported);
}

TEST(Convert, ThePacedClockRateReachesTheAssignmentAndLockStepHasNone) {
  msg::Assignment m;
  m.scenario_id("x");
  msg::SessionAnnounce a;
  a.clock_mode(msg::CLOCK_MODE_REAL_TIME);
  a.clock_rate(20.0);  // `roadtest run --realtime --rate 20`
  EXPECT_EQ(internal::ToAssignment(m, a).clock_rate, 20.0);
  a.clock_mode(msg::CLOCK_MODE_LOCK_STEP);
  a.clock_rate(0.0);
  EXPECT_EQ(internal::ToAssignment(m, a).clock_rate, 0.0);
}

TEST(Convert, TheScenariosOriginOnTheEarthReachesTheAssignment) {
  msg::Assignment m;
  msg::SessionAnnounce a;
  EXPECT_FALSE(internal::ToAssignment(m, a).origin.has_value());  // a local frame only
  m.has_origin(true);
  m.origin_lat_deg(63.44);
  m.origin_lon_deg(10.38);
  const auto got = internal::ToAssignment(m, a).origin;
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->lat_deg, 63.44);
  EXPECT_EQ(got->lon_deg, 10.38);
}

TEST(Convert, PerceptionBecomesTickInput) {
  msg::Perception p;
  p.scenario_id("x");
  p.tick(12);
  p.t_s(6.0);
  p.own().x_m(1.0);
  p.own().y_m(2.0);
  p.own().heading_deg(90.0);
  p.own().speed_mps(3.0);
  p.own().cog_deg(92.0);
  p.own().sog_mps(3.1);
  msg::ContactReport c;
  c.contact_id("c1");
  c.x_m(100.0);
  c.y_m(0.0);
  c.heading_deg(270.0);
  c.speed_mps(2.0);
  c.range_m(99.0);
  c.true_bearing_deg(89.0);
  p.contacts().push_back(c);

  const TickInput in = internal::ToTickInput(p);
  EXPECT_EQ(in.scenario_id, "x");
  EXPECT_EQ(in.tick, 12u);
  EXPECT_EQ(in.t_s, 6.0);
  EXPECT_EQ(in.own.x_m, 1.0);
  EXPECT_EQ(in.own.heading_deg, 90.0);
  EXPECT_EQ(in.own.cog_deg, 92.0);
  EXPECT_EQ(in.own.sog_mps, 3.1);
  ASSERT_EQ(in.contacts.size(), 1u);
  EXPECT_EQ(in.contacts[0].id, "c1");
  EXPECT_EQ(in.contacts[0].x_m, 100.0);
  EXPECT_EQ(in.contacts[0].heading_deg, 270.0);
  EXPECT_EQ(in.contacts[0].speed_mps, 2.0);
  EXPECT_EQ(in.contacts[0].range_m, 99.0);
  EXPECT_EQ(in.contacts[0].true_bearing_deg, 89.0);
  // Not set on the wire: power-driven (0), status 0, not in sight (false).
  EXPECT_EQ(in.contacts[0].kind, VesselKind::kPowerDriven);
  EXPECT_EQ(in.contacts[0].nav_status, 0);
  EXPECT_FALSE(in.contacts[0].in_sight);
  p.contacts()[0].in_sight(true);
  EXPECT_TRUE(internal::ToTickInput(p).contacts[0].in_sight);
  // No fog signal heard unless the wire says one and when.
  EXPECT_EQ(in.contacts[0].fog_signal, FogSignal::kNone);
  EXPECT_FALSE(in.contacts[0].fog_signal_t_s);
  p.contacts()[0].fog_signal(msg::FOG_SIGNAL_PROLONGED_TWO_SHORT);
  p.contacts()[0].fog_signal_t_s(37.0);
  const Contact heard = internal::ToTickInput(p).contacts[0];
  EXPECT_EQ(heard.fog_signal, FogSignal::kProlongedTwoShort);
  EXPECT_EQ(heard.fog_signal_t_s, 37.0);
  EXPECT_STREQ(FogSignalName(heard.fog_signal), "prolonged-two-short");
  // A value from a newer IDL is a signal heard all the same.
  p.contacts()[0].fog_signal(static_cast<msg::FogSignal>(9));
  EXPECT_EQ(internal::ToTickInput(p).contacts[0].fog_signal, FogSignal::kOneProlonged);
  // A negative time is "none" whatever the value.
  p.contacts()[0].fog_signal_t_s(-1.0);
  EXPECT_EQ(internal::ToTickInput(p).contacts[0].fog_signal, FogSignal::kNone);
}

// The SDK's VesselKind follows the IDL's order (it is cast from the wire
// value) and spells the scoring core's names (evaluator/responsibility.h).
TEST(Convert, ContactKindAndNavStatusFromTheWire) {
  const char* names[] = {"power-driven",      "sailing",
                         "fishing",           "restricted-maneuverability",
                         "not-under-command", "constrained-by-draught"};
  const msg::VesselKind wire[] = {
      msg::VESSEL_KIND_POWER_DRIVEN,      msg::VESSEL_KIND_SAILING,
      msg::VESSEL_KIND_FISHING,           msg::VESSEL_KIND_RESTRICTED_MANEUVERABILITY,
      msg::VESSEL_KIND_NOT_UNDER_COMMAND, msg::VESSEL_KIND_CONSTRAINED_BY_DRAUGHT};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(names[i]);
    msg::Perception p;
    msg::ContactReport c;
    c.contact_id("c1");
    c.kind(wire[i]);
    c.nav_status(7);
    p.contacts().push_back(c);
    const Contact got = internal::ToTickInput(p).contacts.at(0);
    EXPECT_STREQ(VesselKindName(got.kind), names[i]);
    EXPECT_EQ(got.nav_status, 7);
  }
  // A kind this SDK does not know (a newer proctor): power-driven; a status
  // above 15 (no such AIS value): 15, undefined.
  msg::Perception p;
  msg::ContactReport c;
  c.kind(static_cast<msg::VesselKind>(6));
  c.nav_status(99);
  p.contacts().push_back(c);
  const Contact got = internal::ToTickInput(p).contacts.at(0);
  EXPECT_EQ(got.kind, VesselKind::kPowerDriven);
  EXPECT_EQ(got.nav_status, 15);
}

TickInput Tick12() {
  TickInput in;
  in.scenario_id = "x";
  in.tick = 12;
  in.t_s = 6.0;
  return in;
}

TEST(Convert, HelmCommandWrapsTheHeadingAndAnswersTheTick) {
  msg::HelmCommand cmd;
  ASSERT_TRUE(internal::ToHelmCommand(HelmOrder{-10.0, 2.5}, GoodIdentity(), Tick12(), &cmd).ok());
  EXPECT_EQ(cmd.session_id(), "s1");
  EXPECT_EQ(cmd.scenario_id(), "x");
  EXPECT_EQ(cmd.vessel_id(), "usv-7");
  EXPECT_EQ(cmd.tick(), 12u);
  EXPECT_EQ(cmd.desired_heading_deg(), 350.0);
  EXPECT_EQ(cmd.desired_speed_mps(), 2.5);
  EXPECT_EQ(cmd.fault(), "");
}

TEST(Convert, AnAbandonReasonIsSentAsTheFaultUpTo240Characters) {
  msg::HelmCommand cmd;
  HelmOrder order{90.0, 1.0, "MOOSDB was killed by signal 9 (Killed)"};
  ASSERT_TRUE(internal::ToHelmCommand(order, GoodIdentity(), Tick12(), &cmd).ok());
  EXPECT_EQ(cmd.fault(), "MOOSDB was killed by signal 9 (Killed)");
  EXPECT_EQ(cmd.desired_heading_deg(), 90.0);  // the order is sent with it
  order.abandon_reason = std::string(240, 'x');
  EXPECT_TRUE(internal::ToHelmCommand(order, GoodIdentity(), Tick12(), &cmd).ok());
  order.abandon_reason = std::string(241, 'x');
  const Status st = internal::ToHelmCommand(order, GoodIdentity(), Tick12(), &cmd);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnTick for tick 12 of scenario 'x' returned an "
            "abandon_reason of 241 characters, which must be at most 240");
}

TEST(Convert, InvalidHelmOrdersAreNamed) {
  msg::HelmCommand cmd;
  Status st = internal::ToHelmCommand(HelmOrder{10.0, -1.0}, GoodIdentity(), Tick12(), &cmd);
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnTick for tick 12 of scenario 'x' returned "
            "desired_speed_mps = -1, which must be finite and >= 0");
  st = internal::ToHelmCommand(HelmOrder{std::numeric_limits<double>::infinity(), 1.0},
                               GoodIdentity(), Tick12(), &cmd);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnTick for tick 12 of scenario 'x' returned "
            "desired_heading_deg = inf, which must be finite");
}

TEST(Convert, SelfReportedStateDefaultsCourseAndSpeedOverGround) {
  OwnState s;
  s.x_m = 10.0;
  s.y_m = -5.0;
  s.heading_deg = 370.0;
  s.speed_mps = 2.0;
  msg::VesselState out;
  ASSERT_TRUE(internal::ToVesselState(s, GoodIdentity(), Tick12(), &out).ok());
  EXPECT_EQ(out.vessel_id(), "usv-7");
  EXPECT_EQ(out.tick(), 12u);
  EXPECT_EQ(out.t_s(), 6.0);
  EXPECT_EQ(out.x_m(), 10.0);
  EXPECT_EQ(out.y_m(), -5.0);
  EXPECT_EQ(out.heading_deg(), 10.0);  // 370 wrapped
  EXPECT_EQ(out.cog_deg(), 10.0);      // unset -> heading
  EXPECT_EQ(out.sog_mps(), 2.0);       // unset -> speed
  EXPECT_EQ(out.vessel_type(), "usv");
  EXPECT_EQ(out.length_m(), 12.5);

  s.sog_mps = -0.5;
  const Status st = internal::ToVesselState(s, GoodIdentity(), Tick12(), &out);
  EXPECT_EQ(st.message(),
            "[roadtest.sdk.107] Handler::OnSelfReportedTick for tick 12 of scenario 'x' "
            "returned sog_mps = -0.5, which must be finite and >= 0");
}

}  // namespace
}  // namespace roadtest::vessel_sdk
