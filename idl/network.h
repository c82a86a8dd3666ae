// How a road-test participant reaches the others: the transport and the
// discovery. One place that turns a network choice (`--network`,
// ROADTEST_NETWORK, docs/dds.md "Vessel on its own computer") into the
// participant QoS, for the proctor, the evaluator, the vessel SDK and the
// tests alike.
//
//   loopback  UDPv4 on 127.0.0.1 only, unicast discovery: one host (the default)
//   shm       loopback plus Fast DDS's shared-memory transport for user data:
//             one host whose local users are trusted, fastest (docs/dds.md,
//             "Transport: shared memory")
//   default   Fast DDS's defaults (UDPv4 on every interface, multicast
//             discovery, shared memory) or FASTRTPS_DEFAULT_PROFILES_FILE
//   udp       UDPv4 on every interface and nothing else (no shared memory),
//             for a vessel on its own computer. Discovery is multicast
//             (SPDP), or unicast to `peers`, or through a Fast DDS Discovery
//             Server: `discovery_server` makes the participant its client,
//             `discovery_server_listen` makes it the server.
//
// Example (the proctor host serves discovery, the vessel host is a client):
//   NetworkOptions proctor{.mode = NetworkMode::kUdp, .discovery_server_listen =
//   "10.77.0.1:11811"}; NetworkOptions vessel{.mode = NetworkMode::kUdp, .discovery_server =
//   "10.77.0.1:11811"}; auto qos = NetworkParticipantQos(vessel, "roadtest-vessel/alpha");
//
// Errors: common::Error [roadtest.dds.104] naming the option or variable and
// the value.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/enum_names.h"

namespace eprosima::fastdds::dds {
class DomainParticipantQos;  // kept out of this header: proctor.h and others include it
}

namespace roadtest::idl {

enum class NetworkMode { kLoopback, kDefault, kUdp, kShm };
inline constexpr common::EnumNames<NetworkMode, 4> kNetworkModeNames{{{
    {NetworkMode::kLoopback, "loopback"},
    {NetworkMode::kDefault, "default"},
    {NetworkMode::kUdp, "udp"},
    {NetworkMode::kShm, "shm"},
}}};

/// The port a discovery server listens on when ADDR:PORT gives none: 11811,
/// Fast DDS's (and ROS 2's) default.
inline constexpr std::uint16_t kDiscoveryServerPort = 11811;
/// The GUID prefix of the server (Fast DDS's prefix of server id 0, as the
/// `fastdds discovery -i 0` tool uses): clients of Fast DDS 2.9 must know it.
inline constexpr const char* kDiscoveryServerGuidPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

/// A network choice. Peers and the discovery server apply to kUdp only.
struct NetworkOptions {
  NetworkMode mode = NetworkMode::kLoopback;
  /// IPv4 addresses of other hosts to discover by unicast (ROADTEST_PEERS,
  /// `--peer`). Non-empty: discovery is unicast to these and to 127.0.0.1
  /// (this host) instead of multicast.
  std::vector<std::string> peers;
  /// "IPv4[:PORT]" of the discovery server to use (ROADTEST_DISCOVERY_SERVER,
  /// `--discovery-server`); empty: none.
  std::string discovery_server;
  /// "IPv4[:PORT]" on which this participant is the discovery server
  /// (`--discovery-server-listen`); empty: not a server.
  std::string discovery_server_listen;
};

/// One "IPv4[:PORT]" endpoint (port 1..65535, default kDiscoveryServerPort).
struct UdpEndpoint {
  std::string ip;
  std::uint16_t port = kDiscoveryServerPort;
};

/// "loopback" | "default" | "udp" | "shm". Throws dds.104:
///   [roadtest.dds.104] ROADTEST_NETWORK = 'lan' must be loopback, default, udp or shm
/// where `what` names the option or variable ("ROADTEST_NETWORK", "--network").
NetworkMode ParseNetworkMode(std::string_view value, std::string_view what);

/// "a.b.c.d[,a.b.c.d...]" (spaces around commas allowed; empty: none).
/// Throws dds.104 naming `what` and the bad address.
std::vector<std::string> ParsePeers(std::string_view list, std::string_view what);

/// "a.b.c.d[:PORT]". Throws dds.104 naming `what` and the value.
UdpEndpoint ParseUdpEndpoint(std::string_view value, std::string_view what);

/// Checks every field (addresses, ports) and that peers and a discovery
/// server come only with kUdp, and not both client and server. Throws
/// dds.104 naming the field.
void ValidateNetwork(const NetworkOptions& network);

/// Throws [roadtest.dds.105] when `network` has a discovery server (client
/// or server) and `secure`: Fast DDS 2.9.1 (Debian 12) aborts in both
/// processes when a Discovery Server meets DDS Security (an assertion in
/// SecurityManager::encode_rtps_message), so a secure road test without
/// multicast uses peers instead. docs/dds.md, "Vessel on its own computer".
void CheckDiscoveryWithSecurity(const NetworkOptions& network, bool secure);

/// The participant QoS for `network` (ValidateNetwork first): for kLoopback
/// LoopbackParticipantQos (topics.h); for kShm SharedMemoryParticipantQos
/// (topics.h); for kDefault the factory's default
/// after loading the XML profiles; for kUdp as described above.
eprosima::fastdds::dds::DomainParticipantQos NetworkParticipantQos(const NetworkOptions& network,
                                                                   std::string_view name);

/// One line for logs and errors: "udp, discovery server 10.77.0.1:11811".
std::string Describe(const NetworkOptions& network);

}  // namespace roadtest::idl
