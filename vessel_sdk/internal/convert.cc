#include "vessel_sdk/internal/convert.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "common/angles.h"
#include "common/error.h"
#include "common/number_format.h"
#include "idl/topics.h"

namespace roadtest::vessel_sdk::internal {

namespace {

Status Invalid(const std::string& id, const std::string& message) {
  return Status(StatusCode::kInvalidArgument, "[roadtest." + id + "] " + message);
}

bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

std::string IdRule() { return "must be 1..64 characters of [A-Za-z0-9._-]"; }

}  // namespace

Status ValidateIdentity(const VesselIdentity& identity) {
  // The session id becomes the DDS partition; PartitionFor is the one place
  // that validates it, and its error text (roadtest.dds.101) is the contract.
  try {
    (void)idl::PartitionFor(identity.session);
  } catch (const common::Error& e) {
    return Status(StatusCode::kInvalidArgument, e.what());
  }
  if (!idl::IsValidId(identity.vessel_id)) {
    return Invalid("sdk.101",
                   "VesselIdentity.vessel_id = '" + identity.vessel_id + "' " + IdRule());
  }
  const struct {
    const char* name;
    double value;
  } positive[] = {{"length_m", identity.length_m},
                  {"max_speed_mps", identity.max_speed_mps},
                  {"max_turn_rate_dps", identity.max_turn_rate_dps}};
  for (const auto& f : positive) {
    if (!PositiveFinite(f.value)) {
      return Invalid("sdk.101", std::string("VesselIdentity.") + f.name + " = " +
                                    common::FormatNumber(f.value) + " must be finite and > 0");
    }
  }
  return Status();
}

Status ResolveOptions(const ClientOptions& options, const char* env_domain, int* domain_id) {
  if (!PositiveFinite(options.join_timeout_s)) {
    return Invalid("sdk.102", "ClientOptions.join_timeout_s = " +
                                  common::FormatNumber(options.join_timeout_s) +
                                  " must be finite and > 0");
  }
  if (options.network && *options.network != Network::kLoopback &&
      *options.network != Network::kDefault && *options.network != Network::kUdp &&
      *options.network != Network::kShm) {
    return Invalid("sdk.102",
                   "ClientOptions.network = " + std::to_string(static_cast<int>(*options.network)) +
                       " must be Network::kLoopback, Network::kDefault, Network::kUdp or "
                       "Network::kShm");
  }
  const std::string range = "[0, " + std::to_string(kMaxDomainId) + "]";
  if (options.domain_id) {
    if (*options.domain_id < 0 || *options.domain_id > kMaxDomainId) {
      return Invalid("sdk.102", "ClientOptions.domain_id = " + std::to_string(*options.domain_id) +
                                    " must be in " + range);
    }
    *domain_id = *options.domain_id;
    return Status();
  }
  if (env_domain != nullptr) {
    const std::string_view s(env_domain);
    int id = -1;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || id < 0 ||
        id > kMaxDomainId) {
      return Invalid("sdk.102",
                     "ROADTEST_DOMAIN = '" + std::string(s) + "' must be an integer in " + range);
    }
    *domain_id = id;
    return Status();
  }
  *domain_id = 0;
  return Status();
}

NetworkEnvironment NetworkEnvironmentOfProcess() {
  return {.network = std::getenv("ROADTEST_NETWORK"),
          .peers = std::getenv("ROADTEST_PEERS"),
          .discovery_server = std::getenv("ROADTEST_DISCOVERY_SERVER")};
}

Status ResolveNetwork(const ClientOptions& options, const NetworkEnvironment& env,
                      idl::NetworkOptions* network) {
  idl::NetworkOptions n;
  // Where each value came from, for the messages.
  std::string mode_from = "from ClientOptions.network";
  std::string peers_from = "ClientOptions.peers", server_from = "ClientOptions.discovery_server";
  std::string peers, server;
  Network mode = Network::kLoopback;
  if (options.network) {
    mode = *options.network;
  } else if (env.network != nullptr) {
    mode_from = "from ROADTEST_NETWORK";
    if (!ParseNetwork(env.network, &mode).ok()) {
      return Invalid("sdk.102", std::string("ROADTEST_NETWORK = '") + env.network +
                                    "' must be \"loopback\", \"default\", \"udp\" or \"shm\"");
    }
  } else {
    mode_from = "the default; set ROADTEST_NETWORK=udp";
  }
  if (options.peers) {
    peers = *options.peers;
  } else if (env.peers != nullptr) {
    peers = env.peers;
    peers_from = "ROADTEST_PEERS";
  }
  if (options.discovery_server) {
    server = *options.discovery_server;
  } else if (env.discovery_server != nullptr) {
    server = env.discovery_server;
    server_from = "ROADTEST_DISCOVERY_SERVER";
  }
  n.mode = mode == Network::kUdp       ? idl::NetworkMode::kUdp
           : mode == Network::kDefault ? idl::NetworkMode::kDefault
           : mode == Network::kShm     ? idl::NetworkMode::kShm
                                       : idl::NetworkMode::kLoopback;
  // The idl parsers' rule, under the SDK's id.
  auto rewrap = [](const common::Error& e) {
    std::string what = e.what();
    const std::size_t end = what.find("] ");
    return Invalid("sdk.102", end == std::string::npos ? what : what.substr(end + 2));
  };
  try {
    n.peers = idl::ParsePeers(peers, peers_from);
    if (!server.empty()) (void)idl::ParseUdpEndpoint(server, server_from);
    n.discovery_server = server;
  } catch (const common::Error& e) {
    return rewrap(e);
  }
  if (mode != Network::kUdp) {
    const std::string& from = !server.empty() ? server_from : peers_from;
    const std::string& value = !server.empty() ? server : peers;
    if (!value.empty()) {
      return Invalid("sdk.102", from + " = '" + value +
                                    "' needs network \"udp\", but the network is \"" +
                                    NetworkName(mode) + "\" (" + mode_from + ")");
    }
  }
  *network = n;
  return Status();
}

msg::Join ToJoin(const VesselIdentity& identity) {
  msg::Join j;
  j.session_id(identity.session);
  j.vessel_id(identity.vessel_id);
  j.vendor(identity.vendor);
  j.vessel_name(identity.vessel_name);
  j.software_version(identity.software_version);
  j.vessel_type(identity.vessel_type);
  j.length_m(identity.length_m);
  j.max_speed_mps(identity.max_speed_mps);
  j.max_turn_rate_dps(identity.max_turn_rate_dps);
  j.control_mode(identity.control_mode == ControlMode::kSelfReported
                     ? msg::CONTROL_MODE_SELF_REPORTED
                     : msg::CONTROL_MODE_HELM_COMMANDS);
  return j;
}

Assignment ToAssignment(const msg::Assignment& assignment, const msg::SessionAnnounce& announce) {
  Assignment a;
  a.scenario_id = assignment.scenario_id();
  a.scenario_index = announce.scenario_index();
  a.scenario_count = announce.scenario_count();
  a.clock_mode = announce.clock_mode() == msg::CLOCK_MODE_REAL_TIME ? ClockMode::kRealTime
                                                                    : ClockMode::kLockStep;
  a.tick_period_s = announce.tick_period_s();
  // A real-time proctor that sets no rate (0): real time.
  if (a.clock_mode == ClockMode::kRealTime)
    a.clock_rate = announce.clock_rate() > 0.0 ? announce.clock_rate() : 1.0;
  a.time_limit_s = announce.time_limit_s();
  if (assignment.has_origin())
    a.origin = GeoOrigin{assignment.origin_lat_deg(), assignment.origin_lon_deg()};
  const msg::Pose& p = assignment.start_pose();
  a.start = Pose{p.x_m(), p.y_m(), p.heading_deg(), p.speed_mps()};
  a.waypoints.reserve(assignment.mission().waypoints().size());
  for (const msg::Waypoint& w : assignment.mission().waypoints()) {
    a.waypoints.push_back(Waypoint{w.x_m(), w.y_m()});
  }
  a.cruise_speed_mps = assignment.mission().cruise_speed_mps();
  a.truth_mode = assignment.truth_mode() == msg::TRUTH_MODE_SELF_REPORTED
                     ? TruthMode::kSelfReported
                     : TruthMode::kProctorSimulated;
  const msg::EvaluationRanges& ev = assignment.evaluation();
  a.evaluation =
      EvaluationRanges{ev.preset(),      ev.detect_m(),    ev.preferred_m(), ev.minimum_m(),
                       ev.near_miss_m(), ev.collision_m(), ev.visibility_m()};
  return a;
}

TickInput ToTickInput(const msg::Perception& perception) {
  TickInput in;
  in.scenario_id = perception.scenario_id();
  in.tick = perception.tick();
  in.t_s = perception.t_s();
  const msg::VesselState& own = perception.own();
  in.own.x_m = own.x_m();
  in.own.y_m = own.y_m();
  in.own.heading_deg = own.heading_deg();
  in.own.speed_mps = own.speed_mps();
  in.own.cog_deg = own.cog_deg();
  in.own.sog_mps = own.sog_mps();
  in.contacts.reserve(perception.contacts().size());
  for (const msg::ContactReport& c : perception.contacts()) {
    const auto kind = static_cast<std::uint32_t>(c.kind());
    in.contacts.push_back(
        Contact{c.contact_id(), c.x_m(), c.y_m(), c.heading_deg(), c.speed_mps(), c.range_m(),
                c.true_bearing_deg(),
                kind <= static_cast<std::uint32_t>(VesselKind::kConstrainedByDraught)
                    ? static_cast<VesselKind>(kind)
                    : VesselKind::kPowerDriven,
                static_cast<int>(std::min<std::uint32_t>(c.nav_status(), 15)), c.in_sight()});
    // A signal value from a newer IDL than this SDK's: heard, but not known.
    const auto signal = static_cast<std::uint32_t>(c.fog_signal());
    if (signal != 0 && c.fog_signal_t_s() >= 0.0) {
      in.contacts.back().fog_signal =
          signal <= static_cast<std::uint32_t>(FogSignal::kProlongedTwoShort)
              ? static_cast<FogSignal>(signal)
              : FogSignal::kOneProlonged;
      in.contacts.back().fog_signal_t_s = c.fog_signal_t_s();
    }
  }
  return in;
}

std::string TickName(const TickInput& input) {
  return "tick " + std::to_string(input.tick) + " of scenario '" + input.scenario_id + "'";
}

namespace {

// "Handler::OnTick for tick 3 of scenario 'x' returned desired_speed_mps = -1, which must be ..."
constexpr std::size_t kMaxAbandonReason = 240;  // HelmOrder::abandon_reason, vessel_sdk.h

Status BadAnswer(const char* callback, const TickInput& input, const char* field, double value,
                 const char* rule) {
  return Invalid("sdk.107", std::string("Handler::") + callback + " for " + TickName(input) +
                                " returned " + field + " = " + common::FormatNumber(value) +
                                ", which must be " + rule);
}

}  // namespace

Status ToHelmCommand(const HelmOrder& order, const VesselIdentity& identity, const TickInput& input,
                     msg::HelmCommand* out) {
  if (!std::isfinite(order.desired_heading_deg)) {
    return BadAnswer("OnTick", input, "desired_heading_deg", order.desired_heading_deg, "finite");
  }
  if (!std::isfinite(order.desired_speed_mps) || order.desired_speed_mps < 0.0) {
    return BadAnswer("OnTick", input, "desired_speed_mps", order.desired_speed_mps,
                     "finite and >= 0");
  }
  out->session_id(identity.session);
  out->scenario_id(input.scenario_id);
  out->vessel_id(identity.vessel_id);
  out->tick(input.tick);
  out->desired_heading_deg(common::Wrap360(order.desired_heading_deg));
  out->desired_speed_mps(order.desired_speed_mps);
  if (order.abandon_reason.size() > kMaxAbandonReason) {
    return Invalid("sdk.107",
                   "Handler::OnTick for " + TickName(input) + " returned an abandon_reason of " +
                       std::to_string(order.abandon_reason.size()) +
                       " characters, which must be at most " + std::to_string(kMaxAbandonReason));
  }
  out->fault(order.abandon_reason);
  return Status();
}

Status ToVesselState(const OwnState& state, const VesselIdentity& identity, const TickInput& input,
                     msg::VesselState* out) {
  const double cog = state.cog_deg.value_or(state.heading_deg);
  const double sog = state.sog_mps.value_or(state.speed_mps);
  const char* cb = "OnSelfReportedTick";
  if (!std::isfinite(state.x_m)) return BadAnswer(cb, input, "x_m", state.x_m, "finite");
  if (!std::isfinite(state.y_m)) return BadAnswer(cb, input, "y_m", state.y_m, "finite");
  if (!std::isfinite(state.heading_deg)) {
    return BadAnswer(cb, input, "heading_deg", state.heading_deg, "finite");
  }
  if (!std::isfinite(state.speed_mps) || state.speed_mps < 0.0) {
    return BadAnswer(cb, input, "speed_mps", state.speed_mps, "finite and >= 0");
  }
  if (!std::isfinite(cog)) return BadAnswer(cb, input, "cog_deg", cog, "finite");
  if (!std::isfinite(sog) || sog < 0.0) {
    return BadAnswer(cb, input, "sog_mps", sog, "finite and >= 0");
  }
  out->session_id(identity.session);
  out->scenario_id(input.scenario_id);
  out->vessel_id(identity.vessel_id);
  out->tick(input.tick);
  out->t_s(input.t_s);
  out->x_m(state.x_m);
  out->y_m(state.y_m);
  out->heading_deg(common::Wrap360(state.heading_deg));
  out->speed_mps(state.speed_mps);
  out->cog_deg(common::Wrap360(cog));
  out->sog_mps(sog);
  out->vessel_type(identity.vessel_type);
  out->length_m(identity.length_m);
  return Status();
}

}  // namespace roadtest::vessel_sdk::internal
