#include "idl/network.h"

#include <charconv>
#include <memory>
#include <sstream>

#include <arpa/inet.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/error.h"
#include "idl/topics.h"

namespace roadtest::idl {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Initial peers are tried at the well-known ports of participant ids
// 0..31 on each peer host (as for loopback, topics.cc).
constexpr std::uint32_t kMaxInitialPeersRange = 32;

[[noreturn]] void Bad(std::string_view what, std::string_view value, const std::string& rule) {
  throw common::Error("dds.104", std::string(what) + " = '" + std::string(value) + "' " + rule);
}

bool IsIpv4(const std::string& s) {
  in_addr a{};
  return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

rtps::Locator_t Udp4(const std::string& ip, std::uint16_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, ip);
  l.port = port;
  return l;
}

}  // namespace

NetworkMode ParseNetworkMode(std::string_view value, std::string_view what) {
  const std::optional<NetworkMode> m = kNetworkModeNames.FromName(value);
  if (!m) Bad(what, value, "must be loopback, default, udp or shm");
  return *m;
}

std::vector<std::string> ParsePeers(std::string_view list, std::string_view what) {
  std::vector<std::string> peers;
  if (Trim(list).empty()) return peers;
  std::string_view rest = list;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string ip(Trim(rest.substr(0, comma)));
    if (!IsIpv4(ip))
      Bad(what, list, "must be IPv4 addresses separated by commas ('" + ip + "' is not one)");
    peers.push_back(ip);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return peers;
}

UdpEndpoint ParseUdpEndpoint(std::string_view value, std::string_view what) {
  const std::string rule = "must be IPv4[:PORT] with PORT in 1..65535, e.g. 10.77.0.1:11811";
  UdpEndpoint e;
  const std::size_t colon = value.find(':');
  e.ip = std::string(value.substr(0, colon));
  if (!IsIpv4(e.ip)) Bad(what, value, rule);
  if (colon != std::string_view::npos) {
    const std::string_view p = value.substr(colon + 1);
    unsigned port = 0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), port);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size() || port < 1 || port > 65535)
      Bad(what, value, rule);
    e.port = static_cast<std::uint16_t>(port);
  }
  return e;
}

void ValidateNetwork(const NetworkOptions& n) {
  if (kNetworkModeNames.Name(n.mode)[0] == '?')
    throw common::Error("dds.104", "network mode " + std::to_string(static_cast<int>(n.mode)) +
                                       " must be loopback, default, udp or shm");
  for (const std::string& p : n.peers)
    if (!IsIpv4(p)) Bad("peers", p, "must be an IPv4 address");
  if (!n.discovery_server.empty()) (void)ParseUdpEndpoint(n.discovery_server, "discovery server");
  if (!n.discovery_server_listen.empty())
    (void)ParseUdpEndpoint(n.discovery_server_listen, "discovery server listen address");
  const bool extras =
      !n.peers.empty() || !n.discovery_server.empty() || !n.discovery_server_listen.empty();
  if (extras && n.mode != NetworkMode::kUdp)
    throw common::Error("dds.104", std::string("peers and a discovery server need network udp "
                                               "(the network is ") +
                                       kNetworkModeNames.Name(n.mode) + ")");
  if (!n.discovery_server.empty() && !n.discovery_server_listen.empty())
    throw common::Error("dds.104",
                        "a participant is either the discovery server or its client: give a "
                        "discovery server (" +
                            n.discovery_server + ") or a listen address (" +
                            n.discovery_server_listen + "), not both");
}

void CheckDiscoveryWithSecurity(const NetworkOptions& n, bool secure) {
  if (!secure || (n.discovery_server.empty() && n.discovery_server_listen.empty())) return;
  const std::string what = n.discovery_server.empty()
                               ? "serving discovery on " + n.discovery_server_listen
                               : "the discovery server " + n.discovery_server;
  throw common::Error(
      "dds.105", what +
                     ": Fast DDS 2.9 cannot combine a Discovery Server with DDS Security (both "
                     "ends abort); without multicast, give the hosts as unicast peers (--peer, "
                     "ROADTEST_PEERS), or run the road test --insecure");
}

fdds::DomainParticipantQos NetworkParticipantQos(const NetworkOptions& n, std::string_view name) {
  ValidateNetwork(n);
  if (n.mode == NetworkMode::kLoopback) return LoopbackParticipantQos(name);
  if (n.mode == NetworkMode::kShm) return SharedMemoryParticipantQos(name);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (n.mode == NetworkMode::kDefault) {
    // The default QoS reflects FASTRTPS_DEFAULT_PROFILES_FILE only once the
    // XML profiles are loaded, which create_participant would do too late.
    (void)factory->load_profiles();
    fdds::DomainParticipantQos qos = factory->get_default_participant_qos();
    qos.name(std::string(name));
    return qos;
  }
  fdds::DomainParticipantQos qos;
  qos.name(std::string(name));
  // UDPv4 on every interface only: no shared memory, so what crosses to
  // another host is what was tested across a link.
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->maxInitialPeersRange = kMaxInitialPeersRange;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
  rtps::BuiltinAttributes& builtin = qos.wire_protocol().builtin;
  if (!n.peers.empty()) {
    // Port 0: the well-known ports of the domain. Initial peers replace the
    // multicast announcement; 127.0.0.1 finds the participants of this host.
    builtin.initialPeersList.push_back(Udp4("127.0.0.1", 0));
    for (const std::string& p : n.peers) builtin.initialPeersList.push_back(Udp4(p, 0));
  }
  if (!n.discovery_server.empty()) {
    const UdpEndpoint s = ParseUdpEndpoint(n.discovery_server, "discovery server");
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    server.ReadguidPrefix(kDiscoveryServerGuidPrefix);
    server.metatrafficUnicastLocatorList.push_back(Udp4(s.ip, s.port));
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
  if (!n.discovery_server_listen.empty()) {
    const UdpEndpoint s =
        ParseUdpEndpoint(n.discovery_server_listen, "discovery server listen address");
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
    std::istringstream(kDiscoveryServerGuidPrefix) >> qos.wire_protocol().prefix;
    builtin.metatrafficUnicastLocatorList.push_back(Udp4(s.ip, s.port));
  }
  return qos;
}

std::string Describe(const NetworkOptions& n) {
  std::string out = kNetworkModeNames.Name(n.mode);
  if (!n.peers.empty()) {
    out += ", peers ";
    for (std::size_t i = 0; i < n.peers.size(); ++i) out += (i ? "," : "") + n.peers[i];
  }
  if (!n.discovery_server.empty()) out += ", discovery server " + n.discovery_server;
  if (!n.discovery_server_listen.empty())
    out += ", discovery server listening on " + n.discovery_server_listen;
  return out;
}

}  // namespace roadtest::idl
