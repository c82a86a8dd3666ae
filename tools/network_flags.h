// The network options of `roadtest proctor`, `roadtest evaluator` and
// `roadtest run` (--network, --peer, --discovery-server,
// --discovery-server-listen), and how they become idl::NetworkOptions. An
// option not given is taken from the environment variable the vessel SDK
// reads too (ROADTEST_NETWORK, ROADTEST_PEERS, ROADTEST_DISCOVERY_SERVER),
// else loopback and none. docs/dds.md, "Vessel on its own computer".
#pragma once

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "idl/network.h"

namespace roadtest::tools {

struct NetworkFlags {
  std::optional<std::string> mode;              ///< --network loopback | default | udp | shm
  std::vector<std::string> peers;               ///< --peer IPv4 (repeatable; "a,b" too)
  std::optional<std::string> discovery_server;  ///< --discovery-server IPv4[:PORT]
  std::string discovery_server_listen;          ///< --discovery-server-listen IPv4[:PORT]

  /// The network these flags and the environment give. Throws
  /// common::Error [roadtest.dds.104] naming the option or variable and the
  /// value. A listen address makes this participant the server, so
  /// ROADTEST_DISCOVERY_SERVER is then not read.
  idl::NetworkOptions Resolve() const {
    idl::NetworkOptions n;
    if (mode) {
      n.mode = idl::ParseNetworkMode(*mode, "--network");
    } else if (const char* env = std::getenv("ROADTEST_NETWORK")) {
      n.mode = idl::ParseNetworkMode(env, "ROADTEST_NETWORK");
    }
    if (!peers.empty()) {
      for (const std::string& p : peers)
        for (std::string& ip : idl::ParsePeers(p, "--peer")) n.peers.push_back(std::move(ip));
    } else if (const char* env = std::getenv("ROADTEST_PEERS")) {
      n.peers = idl::ParsePeers(env, "ROADTEST_PEERS");
    }
    if (!discovery_server_listen.empty()) {
      (void)idl::ParseUdpEndpoint(discovery_server_listen, "--discovery-server-listen");
      n.discovery_server_listen = discovery_server_listen;
    } else if (discovery_server) {
      (void)idl::ParseUdpEndpoint(*discovery_server, "--discovery-server");
      n.discovery_server = *discovery_server;
    } else if (const char* env = std::getenv("ROADTEST_DISCOVERY_SERVER")) {
      (void)idl::ParseUdpEndpoint(env, "ROADTEST_DISCOVERY_SERVER");
      n.discovery_server = env;
    }
    idl::ValidateNetwork(n);
    return n;
  }
};

}  // namespace roadtest::tools
