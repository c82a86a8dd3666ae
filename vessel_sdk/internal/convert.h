// Internal to the vessel SDK (never installed): validation of what users
// give the SDK, and the mapping between the SDK's plain structs and the
// generated DDS samples (idl/roadtest.h). Pure functions, so the contract of
// every field is unit-tested without DDS (tests/vessel_sdk/convert_test.cc).
//
// Status ids used here (table in docs/vessel-sdk.md):
//   roadtest.dds.101  invalid session id (the text of idl::PartitionFor)
//   roadtest.sdk.101  a VesselIdentity field breaks its contract
//   roadtest.sdk.102  a ClientOptions field (or ROADTEST_DOMAIN, ROADTEST_NETWORK,
//                     ROADTEST_PEERS, ROADTEST_DISCOVERY_SERVER) breaks its contract
//   roadtest.sdk.107  a Handler answer breaks its contract
#pragma once

#include <cstdint>
#include <string>

#include "idl/network.h"
#include "idl/roadtest.h"
#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk::internal {

/// Thrown by the default Handler::OnSelfReportedTick and caught by Run(),
/// which turns it into [roadtest.sdk.107]. Not a std::exception, so a user's
/// catch (const std::exception&) never swallows it.
struct SelfReportedTickNotOverridden {};

/// Largest DDS domain id whose UDP ports (7400 + 250 * domain + ...) fit in 16 bits.
inline constexpr int kMaxDomainId = 232;

/// OK, or the first field that breaks its contract: session (roadtest.dds.101,
/// the exact text of idl::PartitionFor), vessel_id, length_m, max_speed_mps,
/// max_turn_rate_dps (roadtest.sdk.101).
Status ValidateIdentity(const VesselIdentity& identity);

/// Validates `options` and resolves the domain: options.domain_id when set,
/// else `env_domain` (the value of ROADTEST_DOMAIN, nullptr when unset), else
/// 0. kInvalidArgument [roadtest.sdk.102] names the field or the variable.
Status ResolveOptions(const ClientOptions& options, const char* env_domain, int* domain_id);

/// The values of the environment variables the network comes from;
/// nullptr when unset.
struct NetworkEnvironment {
  const char* network = nullptr;           ///< ROADTEST_NETWORK
  const char* peers = nullptr;             ///< ROADTEST_PEERS
  const char* discovery_server = nullptr;  ///< ROADTEST_DISCOVERY_SERVER
};
/// This process's environment.
NetworkEnvironment NetworkEnvironmentOfProcess();

/// Resolves the network: each of options.network, .peers and
/// .discovery_server when set, else its variable in `env`, else loopback
/// and none. kInvalidArgument [roadtest.sdk.102] names the field or the
/// variable and its value; peers and a discovery server need Network::kUdp.
Status ResolveNetwork(const ClientOptions& options, const NetworkEnvironment& env,
                      idl::NetworkOptions* network);

/// The Join sample announcing `identity`.
msg::Join ToJoin(const VesselIdentity& identity);

/// The SDK's Assignment from the proctor's sample and the announce of the
/// same scenario (which carries index, count and clock).
Assignment ToAssignment(const msg::Assignment& assignment, const msg::SessionAnnounce& announce);

/// The SDK's view of one Perception sample.
TickInput ToTickInput(const msg::Perception& perception);

/// Fills `*out` with the HelmCommand answering `input`, or returns
/// kInvalidArgument [roadtest.sdk.107] naming the bad field of `order`.
Status ToHelmCommand(const HelmOrder& order, const VesselIdentity& identity, const TickInput& input,
                     msg::HelmCommand* out);

/// Fills `*out` with the self-reported VesselState answering `input`
/// (vessel_type and length_m from `identity`; unset cog/sog = heading/speed),
/// or returns kInvalidArgument [roadtest.sdk.107] naming the bad field.
Status ToVesselState(const OwnState& state, const VesselIdentity& identity, const TickInput& input,
                     msg::VesselState* out);

/// "tick 12 of scenario 'crossing-45'", for messages.
std::string TickName(const TickInput& input);

}  // namespace roadtest::vessel_sdk::internal
