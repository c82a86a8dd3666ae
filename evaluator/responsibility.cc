#include "evaluator/responsibility.h"

#include <array>
#include <charconv>
#include <cmath>

namespace roadtest::evaluator {

const char* VesselKindWords(VesselKind k) {
  switch (k) {
    case VesselKind::kPowerDriven:
      return "a power-driven vessel";
    case VesselKind::kSailing:
      return "a sailing vessel";
    case VesselKind::kFishing:
      return "a vessel engaged in fishing";
    case VesselKind::kRestrictedManeuverability:
      return "a vessel restricted in her ability to manoeuvre";
    case VesselKind::kNotUnderCommand:
      return "a vessel not under command";
    case VesselKind::kConstrainedByDraught:
      return "a vessel constrained by her draught";
  }
  return "a vessel";
}

std::optional<VesselKind> KindFromAisNavStatus(int status) {
  switch (status) {
    case 2:
      return VesselKind::kNotUnderCommand;
    case 3:
      return VesselKind::kRestrictedManeuverability;
    case 4:
      return VesselKind::kConstrainedByDraught;
    case 7:
      return VesselKind::kFishing;
    case 8:
      return VesselKind::kSailing;
    default:
      if (status >= 0 && status <= 15) return VesselKind::kPowerDriven;
      return std::nullopt;
  }
}

namespace {
constexpr std::array<const char*, 16> kAisNavStatusNames = {
    "Under way using engine",
    "At anchor",
    "Not under command",
    "Restricted maneuverability",
    "Constrained by her draught",
    "Moored",
    "Aground",
    "Engaged in fishing",
    "Under way sailing",
    "Reserved for future amendment DG, HS, MP, C, HSC",
    "Reserved for future amendment DG, HS, MP, A, WIG",
    "Power-driven vessel towing astern",
    "Power-driven vessel pushing ahead or towing alongside",
    "Reserved for future use",
    "AIS-SART (active)",
    "Undefined (default)"};
}  // namespace

const char* AisNavStatusName(int status) {
  if (status < 0 || status >= static_cast<int>(kAisNavStatusNames.size())) return nullptr;
  return kAisNavStatusNames[static_cast<std::size_t>(status)];
}

std::optional<int> AisNavStatusFromName(std::string_view name) {
  for (std::size_t i = 0; i < kAisNavStatusNames.size(); ++i)
    if (name == kAisNavStatusNames[i]) return static_cast<int>(i);
  return std::nullopt;
}

int AisNavStatusOfKind(VesselKind k) {
  switch (k) {
    case VesselKind::kPowerDriven:
      return 0;
    case VesselKind::kNotUnderCommand:
      return 2;
    case VesselKind::kRestrictedManeuverability:
      return 3;
    case VesselKind::kConstrainedByDraught:
      return 4;
    case VesselKind::kFishing:
      return 7;
    case VesselKind::kSailing:
      return 8;
  }
  return 15;
}

std::optional<VesselKind> ParseVesselKind(std::string_view text) {
  if (auto k = VesselKindFromName(text)) return k;
  // A number (integral: "7" or "7.0", as a float column of a table writes it).
  double status = -1.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, status);
  if (ec != std::errc() || ptr != end || text.empty() || status != std::floor(status) ||
      status < 0.0 || status > 15.0)
    return std::nullopt;
  return KindFromAisNavStatus(static_cast<int>(status));
}

namespace {

// The privileged kinds of Rule 18(a)-(c), highest first: each keeps out of
// the way of those above it. Not under command and restricted in her ability
// to manoeuvre share the top (neither keeps out of the other's way).
int Rank(VesselKind k) {
  switch (k) {
    case VesselKind::kNotUnderCommand:
    case VesselKind::kRestrictedManeuverability:
      return 0;
    case VesselKind::kFishing:
      return 1;
    case VesselKind::kSailing:
      return 2;
    case VesselKind::kPowerDriven:
    case VesselKind::kConstrainedByDraught:  // a power-driven vessel (Rule 3(h))
      return 3;
  }
  return 3;
}

// The paragraph of Rule 18 that binds a vessel of rank `lower` (a: power-
// driven, b: sailing, c: fishing) and the item that names the kind it gives
// way to ((i) NUC, (ii) RAM, (iii) fishing, (iv) sailing).
std::string ClauseFor(VesselKind keeps_out, VesselKind privileged) {
  const char* para = Rank(keeps_out) == 3 ? "a" : Rank(keeps_out) == 2 ? "b" : "c";
  const char* item = "";
  switch (privileged) {
    case VesselKind::kNotUnderCommand:
      item = "i";
      break;
    case VesselKind::kRestrictedManeuverability:
      item = "ii";
      break;
    case VesselKind::kFishing:
      item = "iii";
      break;
    case VesselKind::kSailing:
      item = "iv";
      break;
    default:
      break;
  }
  return std::string("18(") + para + ")(" + item + ")";
}

}  // namespace

Rule18Duty Rule18(VesselKind own, VesselKind contact) {
  Rule18Duty d;
  const bool own_cbd = own == VesselKind::kConstrainedByDraught;
  const bool contact_cbd = contact == VesselKind::kConstrainedByDraught;
  const int ro = Rank(own), rc = Rank(contact);
  if (ro == 3 && rc == 3 && own_cbd == contact_cbd) return d;  // Rules 14 and 15
  // Two vessels engaged in fishing are power-driven vessels (Rule 3(b)) that
  // Rule 18 ranks equal: Rules 14 and 15 decide (docs/scoring.md 8.8).
  if (own == VesselKind::kFishing && contact == VesselKind::kFishing) return d;
  d.applies = true;
  // 18(d)(i): every vessel other than NUC or RAM avoids impeding a vessel
  // constrained by her draught (docs/scoring.md, "Rule 18": scored as giving
  // way, also for sailing vessels and vessels engaged in fishing).
  if (contact_cbd != own_cbd) {
    const VesselKind other = own_cbd ? contact : own;
    if (Rank(other) != 0) {
      d.own_keeps_out = contact_cbd;
      d.contact_keeps_out = own_cbd;
      d.clause = "18(d)(i)";
      return d;
    }
  }
  if (ro == rc) return d;  // no duty between equals (Rule 12 for sailing vessels)
  d.own_keeps_out = ro > rc;
  d.contact_keeps_out = rc > ro;
  d.clause = d.own_keeps_out ? ClauseFor(own, contact) : ClauseFor(contact, own);
  return d;
}

}  // namespace roadtest::evaluator
