// idl/network.h: the network choice (loopback | default | udp, peers, a
// discovery server) parses strictly, names the option and the value when it
// is wrong, and becomes the participant QoS docs/dds.md describes. No
// participant is created: these tests only build QoS.
#include "idl/network.h"

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace roadtest::idl {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

// The message of what `f` throws ("" when nothing is thrown).
template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}

TEST(NetworkMode, ParsesTheThreeNamesAndNamesTheVariableOtherwise) {
  EXPECT_EQ(ParseNetworkMode("loopback", "--network"), NetworkMode::kLoopback);
  EXPECT_EQ(ParseNetworkMode("default", "--network"), NetworkMode::kDefault);
  EXPECT_EQ(ParseNetworkMode("udp", "--network"), NetworkMode::kUdp);
  EXPECT_EQ(ParseNetworkMode("shm", "--network"), NetworkMode::kShm);
  EXPECT_EQ(ErrorOf([] { ParseNetworkMode("lan", "ROADTEST_NETWORK"); }),
            "[roadtest.dds.104] ROADTEST_NETWORK = 'lan' must be loopback, default, udp or shm");
  EXPECT_EQ(ErrorOf([] { ParseNetworkMode("UDP", "--network"); }),  // names are case-sensitive
            "[roadtest.dds.104] --network = 'UDP' must be loopback, default, udp or shm");
}

TEST(Peers, ACommaListOfIpv4AddressesWithSpacesAllowed) {
  EXPECT_EQ(ParsePeers("10.77.0.2", "ROADTEST_PEERS"), (std::vector<std::string>{"10.77.0.2"}));
  EXPECT_EQ(ParsePeers("10.0.0.1, 10.0.0.2", "ROADTEST_PEERS"),
            (std::vector<std::string>{"10.0.0.1", "10.0.0.2"}));
  EXPECT_TRUE(ParsePeers("", "ROADTEST_PEERS").empty());
  EXPECT_EQ(ErrorOf([] { ParsePeers("10.0.0.1,vessel.local", "ROADTEST_PEERS"); }),
            "[roadtest.dds.104] ROADTEST_PEERS = '10.0.0.1,vessel.local' must be IPv4 addresses "
            "separated by commas ('vessel.local' is not one)");
  EXPECT_EQ(ErrorOf([] { ParsePeers("10.0.0.1,", "--peer"); }),
            "[roadtest.dds.104] --peer = '10.0.0.1,' must be IPv4 addresses separated by commas "
            "('' is not one)");
}

TEST(UdpEndpoint, PortDefaultsTo11811AndMustBe1To65535) {
  const UdpEndpoint a = ParseUdpEndpoint("10.77.0.1", "x");
  EXPECT_EQ(a.ip, "10.77.0.1");
  EXPECT_EQ(a.port, 11811);
  const UdpEndpoint b = ParseUdpEndpoint("10.77.0.1:5000", "x");
  EXPECT_EQ(b.port, 5000);
  const std::string rule = "must be IPv4[:PORT] with PORT in 1..65535, e.g. 10.77.0.1:11811";
  for (const char* bad : {"10.77.0.1:0", "10.77.0.1:65536", "10.77.0.1:", "10.77.0.1:x",
                          "host:11811", "10.77.0.300:1"}) {
    SCOPED_TRACE(bad);
    EXPECT_EQ(ErrorOf([&] { ParseUdpEndpoint(bad, "ROADTEST_DISCOVERY_SERVER"); }),
              std::string("[roadtest.dds.104] ROADTEST_DISCOVERY_SERVER = '") + bad + "' " + rule);
  }
}

TEST(Validate, PeersAndServersNeedUdpAndAParticipantIsServerOrClient) {
  NetworkOptions n;
  n.discovery_server = "10.77.0.1";
  EXPECT_EQ(ErrorOf([&] { ValidateNetwork(n); }),
            "[roadtest.dds.104] peers and a discovery server need network udp (the network is "
            "loopback)");
  n.mode = NetworkMode::kUdp;
  EXPECT_EQ(ErrorOf([&] { ValidateNetwork(n); }), "");
  n.discovery_server_listen = "10.77.0.1:11812";
  EXPECT_EQ(ErrorOf([&] { ValidateNetwork(n); }),
            "[roadtest.dds.104] a participant is either the discovery server or its client: give "
            "a discovery server (10.77.0.1) or a listen address (10.77.0.1:11812), not both");
}

TEST(Validate, ADiscoveryServerIsRefusedWithSecurity) {
  // Fast DDS 2.9.1 aborts when both meet (docs/dds.md); peers are the secure way.
  const NetworkOptions client{.mode = NetworkMode::kUdp, .discovery_server = "10.77.0.1:11811"};
  EXPECT_EQ(ErrorOf([&] { CheckDiscoveryWithSecurity(client, true); }),
            "[roadtest.dds.105] the discovery server 10.77.0.1:11811: Fast DDS 2.9 cannot combine "
            "a Discovery Server with DDS Security (both ends abort); without multicast, give the "
            "hosts as unicast peers (--peer, ROADTEST_PEERS), or run the road test --insecure");
  const NetworkOptions server{.mode = NetworkMode::kUdp, .discovery_server_listen = "10.77.0.1"};
  EXPECT_NE(ErrorOf([&] {
              CheckDiscoveryWithSecurity(server, true);
            }).find("[roadtest.dds.105] serving discovery on 10.77.0.1: "),
            std::string::npos);
  EXPECT_EQ(ErrorOf([&] { CheckDiscoveryWithSecurity(client, false); }), "");
  EXPECT_EQ(ErrorOf([&] {
              CheckDiscoveryWithSecurity({.mode = NetworkMode::kUdp, .peers = {"10.77.0.1"}}, true);
            }),
            "");
}

TEST(Qos, UdpUsesOneUdpTransportOnEveryInterfaceAndMulticastDiscovery) {
  const auto qos = NetworkParticipantQos({.mode = NetworkMode::kUdp}, "p");
  EXPECT_FALSE(qos.transport().use_builtin_transports);  // no shared memory
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto* udp = dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(
      qos.transport().user_transports[0].get());
  ASSERT_NE(udp, nullptr);
  EXPECT_TRUE(udp->interfaceWhiteList.empty());
  EXPECT_EQ(udp->maxInitialPeersRange, 32u);
  const auto& b = qos.wire_protocol().builtin;
  EXPECT_TRUE(b.initialPeersList.empty());  // Fast DDS then announces by multicast
  EXPECT_EQ(b.discovery_config.discoveryProtocol, rtps::DiscoveryProtocol_t::SIMPLE);
  EXPECT_EQ(qos.name().to_string(), "p");
}

TEST(Qos, ShmPutsSharedMemoryFirstBesideUdpOnLoopback) {
  const auto qos = NetworkParticipantQos({.mode = NetworkMode::kShm}, "p");
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  EXPECT_NE(dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
                qos.transport().user_transports[0].get()),
            nullptr);
  const auto* udp = dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(
      qos.transport().user_transports[1].get());
  ASSERT_NE(udp, nullptr);
  ASSERT_EQ(udp->interfaceWhiteList.size(), 1u);
  EXPECT_EQ(udp->interfaceWhiteList[0], "127.0.0.1");
  // Discovery as for loopback: unicast to 127.0.0.1 only.
  const auto& b = qos.wire_protocol().builtin;
  ASSERT_EQ(b.initialPeersList.size(), 1u);
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*b.initialPeersList.begin()), "127.0.0.1");
  ASSERT_EQ(b.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*b.metatrafficUnicastLocatorList.begin()), "127.0.0.1");
  // No user-data locator given: each transport announces its own (an SHM
  // port and UDP 127.0.0.1).
  EXPECT_TRUE(qos.wire_protocol().default_unicast_locator_list.empty());
  EXPECT_EQ(qos.name().to_string(), "p");
}

TEST(Qos, PeersAreUnicastInitialPeersBesideThisHost) {
  const auto qos = NetworkParticipantQos({.mode = NetworkMode::kUdp, .peers = {"10.77.0.2"}}, "p");
  const auto& peers = qos.wire_protocol().builtin.initialPeersList;
  ASSERT_EQ(peers.size(), 2u);
  auto it = peers.begin();
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*it), "127.0.0.1");
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*++it), "10.77.0.2");
  EXPECT_EQ(it->port, 0u);  // the domain's well-known ports
}

TEST(Qos, ServerAndClientShareThePrefixAndTheLocator) {
  const auto server = NetworkParticipantQos(
      {.mode = NetworkMode::kUdp, .discovery_server_listen = "10.77.0.1:11900"}, "s");
  const auto& sb = server.wire_protocol().builtin;
  EXPECT_EQ(sb.discovery_config.discoveryProtocol, rtps::DiscoveryProtocol_t::SERVER);
  ASSERT_EQ(sb.metatrafficUnicastLocatorList.size(), 1u);
  const rtps::Locator_t& listen = *sb.metatrafficUnicastLocatorList.begin();
  EXPECT_EQ(rtps::IPLocator::ip_to_string(listen), "10.77.0.1");
  EXPECT_EQ(listen.port, 11900u);

  const auto client = NetworkParticipantQos(
      {.mode = NetworkMode::kUdp, .discovery_server = "10.77.0.1:11900"}, "c");
  const auto& cb = client.wire_protocol().builtin;
  EXPECT_EQ(cb.discovery_config.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(cb.discovery_config.m_DiscoveryServers.size(), 1u);
  const auto& remote = cb.discovery_config.m_DiscoveryServers.front();
  EXPECT_EQ(remote.guidPrefix, server.wire_protocol().prefix);  // the client finds this server
  EXPECT_EQ(*remote.metatrafficUnicastLocatorList.begin(), listen);
}

TEST(Describe, OneLineForLogs) {
  EXPECT_EQ(Describe({}), "loopback");
  EXPECT_EQ(Describe({.mode = NetworkMode::kShm}), "shm");
  EXPECT_EQ(Describe({.mode = NetworkMode::kUdp, .peers = {"10.0.0.1", "10.0.0.2"}}),
            "udp, peers 10.0.0.1,10.0.0.2");
  EXPECT_EQ(Describe({.mode = NetworkMode::kUdp, .discovery_server = "10.77.0.1:11811"}),
            "udp, discovery server 10.77.0.1:11811");
}

}  // namespace
}  // namespace roadtest::idl
