#include <string>
#include <string_view>
#include <utility>

#include "roadtest/vessel_sdk.h"

namespace roadtest::vessel_sdk {

const char* StatusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "OK";
    case StatusCode::kInvalidArgument:
      return "INVALID_ARGUMENT";
    case StatusCode::kDeadlineExceeded:
      return "DEADLINE_EXCEEDED";
    case StatusCode::kUnavailable:
      return "UNAVAILABLE";
    case StatusCode::kCancelled:
      return "CANCELLED";
    case StatusCode::kFailedPrecondition:
      return "FAILED_PRECONDITION";
    case StatusCode::kInternal:
      return "INTERNAL";
  }
  return "UNKNOWN";
}

Status::Status(StatusCode code, std::string message) : code_(code) {
  if (code != StatusCode::kOk) message_ = std::move(message);
}

std::string Status::ToString() const {
  if (ok()) return "OK";
  return std::string(StatusCodeName(code_)) + ": " + message_;
}

const char* NetworkName(Network network) {
  switch (network) {
    case Network::kLoopback:
      return "loopback";
    case Network::kDefault:
      return "default";
  }
  return "loopback";
}

Status ParseNetwork(std::string_view name, Network* network) {
  if (name == "loopback") {
    *network = Network::kLoopback;
  } else if (name == "default") {
    *network = Network::kDefault;
  } else {
    return Status(StatusCode::kInvalidArgument, "[roadtest.sdk.102] network = '" +
                                                    std::string(name) +
                                                    "' must be \"loopback\" or \"default\"");
  }
  return Status();
}

}  // namespace roadtest::vessel_sdk
