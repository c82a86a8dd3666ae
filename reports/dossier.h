// The certification dossier (docs/certification.md, "Dossier"): one run's
// evidence and verdicts as four files for four readers.
//
//   dossier.json    schema "roadtest.dossier/1", the record that is signed
//   dossier.html    for a person: verdict table, effective thresholds, then
//                   per scenario one plot of every vessel and per encounter
//                   range / heading / speed over time and the score
//                   breakdown. Fully offline, and a pure function of
//                   dossier.json (RenderHtml): `roadtest render` rebuilds it
//                   byte for byte and `roadtest verify` checks it.
//   encounters.csv  one row per encounter of the vessel under test
//   junit.xml       one testcase per scenario and per category, for CI
//
// Example:
//   DossierInput in{.session = {.id = "2024-05-01-acme"}, .profile = profile,
//                   .config = EffectiveConfig(profile, base), .run = run, ...};
//   RunVerdict verdict = Judge(in.run, in.profile, in.config);
//   WriteDossierFiles("out/", in, verdict);  // out/dossier.json, .html, .csv, junit.xml
//   std::string envelope = Sign(ReadFileBytes("out/dossier.json"), key);
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/config.h"
#include "reports/profile.h"
#include "reports/verdict.h"

namespace roadtest::reports {

inline constexpr const char* kDossierSchema = "roadtest.dossier/1";
/// Names the HTML rendering of a dossier (recorded in dossier.json as
/// "html_renderer"): `roadtest verify` compares dossier.html byte for byte
/// with its own rendering only when this matches. Bump it with any change to
/// what RenderHtml writes.
inline constexpr const char* kDossierHtmlRenderer = "roadtest.dossier-html/6";
/// At most this many samples per vessel and scenario go into dossier.json's
/// "tracks" (every k-th sample and the last one, k the smallest stride that fits).
inline constexpr std::size_t kDossierTrackPoints = 300;

struct SessionInfo {
  std::string id;           ///< unique name of the certification session
  std::string started_utc;  ///< ISO-8601, may be empty
  std::string ended_utc;    ///< ISO-8601, may be empty
};

/// Who and what was tested, as the vendor declared it.
struct VesselIdentity {
  std::string vessel_id;  ///< id of the vessel under test in the logs
  std::string vendor;
  std::string vessel_name;
  std::string software_version;  ///< version of the autonomy software under test
  std::string vessel_type;       ///< e.g. "usv", "cargo"
  std::optional<double> length_m;
  std::optional<double> beam_m;
  std::optional<double> max_speed_mps;
  std::map<std::string, std::string> extra;  ///< further declared facts, free form
};

/// A file the dossier refers to, by path and content hash.
struct FileRef {
  std::string path;
  std::string sha256;  ///< hex SHA-256 of the bytes
};

/// The suite or profile used, by name and content hash.
struct NamedRef {
  std::string name;
  std::string sha256;
};

struct ToolInfo {
  std::string name = "roadtest";
  std::string version;
};

/// One sample of a plotted track: time s, x east m, y north m (local frame),
/// heading (compass, deg in [0, 360), 0 = north, clockwise) and speed m/s
/// (evaluator::State's: along the heading, the ones the maneuver measurement
/// uses). NaN heading or speed: not known (no heading / speed chart).
struct TrackPoint {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;
  double heading_deg = std::numeric_limits<double>::quiet_NaN();
  double speed_mps = std::numeric_limits<double>::quiet_NaN();
};
/// Vessel id -> its track, in time order.
using TrackSet = std::map<std::string, std::vector<TrackPoint>>;

struct DossierInput {
  SessionInfo session;
  NamedRef suite;
  Profile profile;               ///< name and sha256 go into the dossier
  evaluator::EvalConfig config;  ///< the effective configuration the encounters were scored with
  /// The configuration before the profile's evaluation overrides (suite or
  /// preset): the "base" column of the dossier's threshold table. nullopt:
  /// not known (the table shows only the effective values and the overrides).
  std::optional<evaluator::EvalConfig> base_config;
  VesselIdentity vessel;
  std::string truth_mode;  ///< what the vessel under test was given, e.g. "ground-truth", "sensed"
  RunDescription run;
  FileRef track_log;
  /// Every other file the run ships (proctor tracks, events and outcome,
  /// dossier.html, encounters.csv, junit.xml, ...), paths relative to the
  /// dossier's folder: dossier.json binds them by SHA-256, so `roadtest
  /// verify` detects an edit to any of them.
  std::vector<FileRef> files;
  /// "certifier" (roadtest run --key), "development" (a development key from
  /// the user's config directory) or "none" (unsigned).
  std::string signing_key = "none";
  std::string signing_key_id;  ///< PublicKey::KeyId() of the signing key; empty when unsigned
  /// The proctor's account of each scenario by id (ticks, missed_ticks,
  /// late_answers, stale_commands, wall_time_s from its outcome.json), so that
  /// stalls of the vessel are in the signed record; absent ids: null.
  std::map<std::string, nlohmann::json> proctor_stats;
  ToolInfo tool;
  /// Tracks for the plots, by scenario id; they go into dossier.json
  /// (scenarios[].tracks, decimated to kDossierTrackPoints) so that the HTML
  /// can be rendered from it. A scenario without tracks gets no plot.
  std::map<std::string, TrackSet> tracks;
};

/// The dossier document (schema roadtest.dossier/1, docs/certification.md).
nlohmann::json DossierJson(const DossierInput& in, const RunVerdict& verdict);

/// dossier.html from a dossier document alone (what DossierJson wrote, as
/// parsed back from dossier.json): no external resource of any kind, every
/// text escaped, nothing that the document does not hold (no clock, no
/// environment), so the same document always gives the same bytes. Throws
/// common::Error [roadtest.dossier.543] when `dossier` is not an object of
/// schema roadtest.dossier/1; a missing optional part (tracks, thresholds)
/// leaves out what needs it.
std::string RenderHtml(const nlohmann::json& dossier);

/// RenderHtml of DossierJson(in, verdict) as dossier.json would hold it.
void WriteHtml(const DossierInput& in, const RunVerdict& verdict, std::ostream& out);

/// One row per encounter of the vessel under test (header line first).
void WriteEncountersCsv(const DossierInput& in, const RunVerdict& verdict, std::ostream& out);

/// JUnit XML: suite "scenarios" (one testcase per scenario) and suite
/// "categories" (one per Table 1 category). FAIL -> <failure>,
/// INCONCLUSIVE and scenario ERROR -> <error>, NOT EVALUATED -> <skipped>.
void WriteJUnit(const DossierInput& in, const RunVerdict& verdict, std::ostream& out);

struct DossierFiles {
  FileRef json, html, csv, junit;
};

/// Writes encounters.csv and junit.xml, then dossier.json (2-space indented,
/// trailing newline; its "files" are in.files plus those two), then
/// dossier.html as RenderHtml of the dossier.json just written (so the two
/// can never differ; dossier.html is bound by being that rendering, not by a
/// hash), into `dir` (created if missing), each through a temporary file and
/// a rename, and returns their paths and hashes. Throws common::Error
/// [roadtest.dossier.541] naming a file that cannot be written.
DossierFiles WriteDossierFiles(const std::string& dir, const DossierInput& in,
                               const RunVerdict& verdict);

}  // namespace roadtest::reports
