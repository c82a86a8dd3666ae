#include <string>
#include <string_view>
#include <utility>

#include "common/enum_names.h"
#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk {

namespace {

constexpr common::EnumNames<StatusCode, 7> kStatusCodeNames{{{
    {StatusCode::kOk, "OK"},
    {StatusCode::kInvalidArgument, "INVALID_ARGUMENT"},
    {StatusCode::kDeadlineExceeded, "DEADLINE_EXCEEDED"},
    {StatusCode::kUnavailable, "UNAVAILABLE"},
    {StatusCode::kCancelled, "CANCELLED"},
    {StatusCode::kFailedPrecondition, "FAILED_PRECONDITION"},
    {StatusCode::kInternal, "INTERNAL"},
}}};

constexpr common::EnumNames<Network, 4> kNetworkNames{{{
    {Network::kLoopback, "loopback"},
    {Network::kDefault, "default"},
    {Network::kUdp, "udp"},
    {Network::kShm, "shm"},
}}};

constexpr common::EnumNames<VesselKind, 6> kVesselKindNames{{{
    {VesselKind::kPowerDriven, "power-driven"},
    {VesselKind::kSailing, "sailing"},
    {VesselKind::kFishing, "fishing"},
    {VesselKind::kRestrictedManeuverability, "restricted-maneuverability"},
    {VesselKind::kNotUnderCommand, "not-under-command"},
    {VesselKind::kConstrainedByDraught, "constrained-by-draught"},
}}};

}  // namespace

const char* VesselKindName(VesselKind kind) { return kVesselKindNames.Name(kind); }

constexpr common::EnumNames<FogSignal, 4> kFogSignalNames{{{
    {FogSignal::kNone, "none"},
    {FogSignal::kOneProlonged, "one-prolonged"},
    {FogSignal::kTwoProlonged, "two-prolonged"},
    {FogSignal::kProlongedTwoShort, "prolonged-two-short"},
}}};

const char* FogSignalName(FogSignal signal) { return kFogSignalNames.Name(signal); }

constexpr common::EnumNames<AssessedRole, 5> kAssessedRoleNames{{{
    {AssessedRole::kNone, "none"},
    {AssessedRole::kGiveWay, "give-way"},
    {AssessedRole::kStandOn, "stand-on"},
    {AssessedRole::kHeadOn, "head-on"},
    {AssessedRole::kRestrictedVisibility, "restricted-visibility"},
}}};
const char* AssessedRoleName(AssessedRole role) { return kAssessedRoleNames.Name(role); }

const char* StatusCodeName(StatusCode code) { return kStatusCodeNames.Name(code); }

Status::Status(StatusCode code, std::string message) : code_(code) {
  if (code != StatusCode::kOk) message_ = std::move(message);
}

std::string Status::ToString() const {
  if (ok()) return "OK";
  return std::string(StatusCodeName(code_)) + ": " + message_;
}

const char* NetworkName(Network network) { return kNetworkNames.Name(network); }

Status ParseNetwork(std::string_view name, Network* network) {
  const std::optional<Network> n = kNetworkNames.FromName(name);
  if (!n) {
    return Status(StatusCode::kInvalidArgument,
                  "[roadtest.sdk.102] network = '" + std::string(name) +
                      "' must be \"loopback\", \"default\", \"udp\" or \"shm\"");
  }
  *network = *n;
  return Status();
}

}  // namespace roadtest::vessel_sdk
