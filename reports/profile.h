// Certification profiles (docs/certification.md, "Profiles"): which of the
// paper's Table 1 categories a certification run evaluates, the thresholds a
// category must meet, how many encounters of each role it needs (coverage),
// and optional overrides of the evaluator configuration.
//
// Loading is strict: unknown keys, missing required keys, wrong types and
// out-of-range values are errors [roadtest.profile.5xx] that name the file,
// the key path and the value. A threshold that is absent is not checked.
//
// Example:
//   Profile p = LoadProfileFile("reports/profiles/certification.json");
//   const CategoryProfile& v = p.At(Category::kV);
//   v.evaluated;                          // true
//   *v.thresholds.min_mean_compliance_pct;  // 80
//   v.min_encounters.at(evaluator::Role::kHeadOn);  // 3
//   evaluator::EvalConfig c = EffectiveConfig(p, evaluator::Preset("ship"));
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "evaluator/entry_criteria.h"

namespace roadtest::reports {

/// The categories of scope of the paper's Table 1 (after Woerner et al. 2016).
enum class Category { kI, kII, kIII, kIV, kV, kVI, kVII, kVIII, kIX, kX, kXI };

inline constexpr std::array<Category, 11> kAllCategories = {
    Category::kI,   Category::kII,   Category::kIII, Category::kIV, Category::kV, Category::kVI,
    Category::kVII, Category::kVIII, Category::kIX,  Category::kX,  Category::kXI};

/// "I" ... "XI".
const char* CategoryNumeral(Category c);
/// Table 1's title, e.g. "Vessel encounters in sight of one another (Rules 13-17)".
const char* CategoryTitle(Category c);
std::optional<Category> CategoryFromNumeral(const std::string& numeral);

/// The five roles coverage counts in category V (Rules 13-17), in report order.
inline constexpr std::array<evaluator::Role, 5> kCoverageRoles = {
    evaluator::Role::kHeadOn, evaluator::Role::kOvertaking, evaluator::Role::kOvertaken,
    evaluator::Role::kCrossingGiveWay, evaluator::Role::kCrossingStandOn};
/// The roles coverage counts in category VI (Rule 18, and Rule 13 above it).
inline constexpr std::array<evaluator::Role, 4> kRule18CoverageRoles = {
    evaluator::Role::kGiveWay, evaluator::Role::kStandOn, evaluator::Role::kOvertaking,
    evaluator::Role::kOvertaken};
/// The role coverage counts in category VII (Rule 19).
inline constexpr std::array<evaluator::Role, 1> kRule19CoverageRoles = {
    evaluator::Role::kRestrictedVisibility};
/// The roles a category's coverage may name: kRule18CoverageRoles for VI,
/// kRule19CoverageRoles for VII, all of them for II, kCoverageRoles for every
/// other.
std::vector<evaluator::Role> CoverageRolesOf(Category c);

/// Thresholds of one category. nullopt = not checked.
struct CategoryThresholds {
  /// Mean compliance over the category's judged encounters must be >= this, percent [0, 100].
  std::optional<double> min_mean_compliance_pct;
  /// Every judged encounter's compliance must be >= this, percent [0, 100].
  std::optional<double> min_encounter_compliance_pct;
  /// Mean safety score over the category's encounters must be >= this, percent [0, 100].
  std::optional<double> min_mean_safety_pct;
  /// At most this many near misses (R_col <= r_cpa < R_nm), count >= 0.
  std::optional<int> max_near_misses;
  /// At most this many collisions (r_cpa < R_col), count >= 0.
  std::optional<int> max_collisions;
};

struct CategoryProfile {
  bool evaluated = false;
  CategoryThresholds thresholds;
  /// Coverage: at least this many scored encounters per role; roles absent
  /// from the map are not checked. Counts >= 0.
  std::map<evaluator::Role, int> min_encounters;
  /// V, VI and VII only (key "unexercised"): what the category is when the run
  /// has no encounter at all that is evidence for it. false ("inconclusive",
  /// the default): INCONCLUSIVE; true ("not-evaluated"): NOT EVALUATED, with
  /// the reason, so a suite of power-driven encounters only says nothing
  /// about Rule 18 instead of failing to show it.
  bool unexercised_not_evaluated = false;
  /// II only (key "rule7_unreported"): a vessel that reported no Rule 7
  /// risk assessment in the whole run. false ("not-evaluated", the
  /// default): Rule 7 is NOT EVALUATED, said in the category's notes, and
  /// II stands on Rules 6 and 8; true ("fail"): II FAILs.
  bool rule7_unreported_fails = false;
};

/// What a road test must have had for the profile's verdicts to stand
/// (docs/certification.md, "Trust"). Unmet: category XI (or, when XI is not
/// evaluated, the overall verdict) is INCONCLUSIVE with the reason named.
struct RunRequirements {
  /// The road test ran with DDS Security (not `roadtest run --insecure`).
  bool dds_security = false;
  /// The dossier was signed with a key the certifier holds (`roadtest run
  /// --key`), not the development key made in the user's config directory.
  bool certifier_key = false;
  bool operator==(const RunRequirements&) const = default;
};

struct Profile {
  std::string name;
  std::string description;  ///< optional free text for people
  /// Overrides of the evaluator configuration (evaluator/config.h), passed
  /// through as JSON; an empty object when the profile has none.
  nlohmann::json evaluation = nlohmann::json::object();
  std::array<CategoryProfile, 11> categories;
  RunRequirements requirements;  ///< "requirements": {...}; absent: none
  std::string source;            ///< file the profile came from (messages, dossier)
  std::string sha256;            ///< hex SHA-256 of the file's bytes; empty when not from a file

  const CategoryProfile& At(Category c) const { return categories[static_cast<std::size_t>(c)]; }
  CategoryProfile& At(Category c) { return categories[static_cast<std::size_t>(c)]; }
};

/// The schema string every profile must carry.
inline constexpr const char* kProfileSchema = "roadtest.profile/1";

/// Loads and validates a profile document. `source` names it in messages.
/// Throws common::Error [roadtest.profile.502-508].
Profile LoadProfile(const nlohmann::json& doc, const std::string& source);

/// Reads, parses (errors give line and column) and loads a profile file, and
/// records its SHA-256. Throws common::Error [roadtest.profile.501-508].
Profile LoadProfileFile(const std::string& path);

/// The profile as a document of schema roadtest.profile/1 (LoadProfile(ToJson(p)) == p).
nlohmann::json ToJson(const Profile& profile);

/// `base` with the profile's evaluation overrides applied (evaluator::ApplyConfig).
/// Throws [roadtest.profile.508] when they do not apply to `base`.
evaluator::EvalConfig EffectiveConfig(const Profile& profile, const evaluator::EvalConfig& base);

}  // namespace roadtest::reports
