#include "service/rescore.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/sha256.h"
#include "evaluator/encounter.h"
#include "evaluator/io/readers.h"
#include "evaluator/report.h"
#include "evaluator/risk_assessment.h"
#include "reports/signing.h"
#include "reports/verdict.h"

namespace roadtest::service {

std::string AssessmentsFileOf(const std::string& id) {
  return "observed/" + id + ".assessments.csv";
}

ScenarioScore ScoreObservedLog(const std::string& path, const std::string& vut_id,
                               const evaluator::EvalConfig& config,
                               const std::optional<std::string>& assessments_path) {
  ScenarioScore out;
  if (!std::filesystem::exists(path)) return out;
  out.sha256 = reports::Sha256HexOfFile(path);
  std::ifstream probe(path);
  std::string header, first;
  std::getline(probe, header);
  if (!std::getline(probe, first)) return out;  // header only: nothing observed
  evaluator::io::LoadOptions lo;
  lo.max_gap_s = config.encounter.max_gap_s;
  const evaluator::io::LoadedLog log = evaluator::io::LoadTrackCsv(path, lo);
  std::vector<evaluator::EncounterResult> all = evaluator::EvaluateTracks(log.tracks, config);
  evaluator::SortEncounters(&all);
  for (auto& r : all)
    if (r.vessel == vut_id) out.encounters.push_back(std::move(r));
  if (assessments_path)
    evaluator::ApplyRiskAssessments(evaluator::LoadRiskReportsCsv(*assessments_path), vut_id,
                                    config, &out.encounters);
  for (const auto& t : log.tracks) {
    if (t.FirstNonPowerKind()) out.rule18_vessels.insert(t.info().id);
    auto& pts = out.tracks[t.info().id];
    const std::size_t stride = std::max<std::size_t>(1, t.size() / 400);
    auto point = [](const evaluator::State& s) {
      return reports::TrackPoint{s.t_s, s.pos_m.x(), s.pos_m.y(), s.heading_deg, s.speed_mps};
    };
    for (std::size_t i = 0; i < t.size(); i += stride) pts.push_back(point(t[i]));
    if (!t.empty()) pts.push_back(point(t.back()));
  }
  return out;
}

namespace {

// The scenario's restricted visibility as the dossier records it (absent or
// null: not restricted). Throws dossier.542 for anything but a number > 0.
std::optional<double> VisibilityOf(const nlohmann::json& sj) {
  if (!sj.contains("visibility_m") || sj.at("visibility_m").is_null()) return std::nullopt;
  const nlohmann::json& v = sj.at("visibility_m");
  if (!v.is_number() || !(v.get<double>() > 0.0))
    throw common::Error("dossier.542", "dossier scenario " + sj.at("id").get<std::string>() +
                                           ": visibility_m " + v.dump() +
                                           " must be a number > 0 or null");
  return v.get<double>();
}

// A scenario of the dossier with the rescored encounters in place of its own.
reports::ScenarioOutcome OutcomeOf(const nlohmann::json& sj,
                                   std::vector<evaluator::EncounterResult> encounters,
                                   std::set<std::string> rule18_contacts) {
  reports::ScenarioOutcome o;
  o.scenario_id = sj.at("id").get<std::string>();
  const auto status = reports::ScenarioStatusFromName(sj.at("status").get<std::string>());
  if (!status)
    throw common::Error("dossier.542", "dossier scenario " + o.scenario_id + ": status " +
                                           sj.at("status").dump() + " is not a scenario status");
  o.status = *status;
  if (sj.at("reason").is_string()) o.reason = sj.at("reason").get<std::string>();
  if (sj.at("intended_role").is_string()) {
    const auto role = evaluator::RoleFromName(sj.at("intended_role").get<std::string>());
    if (!role)
      throw common::Error("dossier.542", "dossier scenario " + o.scenario_id + ": intended_role " +
                                             sj.at("intended_role").dump() + " is not a role");
    o.intended_role = *role;
  }
  if (sj.contains("intended_roles"))
    for (const auto& [contact, name] : sj.at("intended_roles").items()) {
      const auto role = evaluator::RoleFromName(name.get<std::string>());
      if (!role)
        throw common::Error("dossier.542", "dossier scenario " + o.scenario_id +
                                               ": intended_roles." + contact + " " + name.dump() +
                                               " is not a role");
      o.intended_roles[contact] = *role;
    }
  o.rule18_contacts = std::move(rule18_contacts);
  o.visibility_m = VisibilityOf(sj);
  const auto& rc = sj.at("role_check");
  if (rc.contains("note")) o.role_mismatch = rc.at("note").get<std::string>();
  o.encounters = std::move(encounters);
  return o;
}

// Judges the rescored run against the dossier's own profile and conditions:
// a verdict that differs from the signed one is a difference.
void CompareVerdict(const nlohmann::json& d, const evaluator::EvalConfig& config,
                    reports::RunDescription run, std::vector<std::string>* diffs) {
  reports::DossierInput in;
  in.profile = reports::LoadProfile(d.at("profile").at("document"), "dossier profile");
  in.config = config;
  in.run = std::move(run);
  if (d.contains("conditions")) {
    const auto& c = d.at("conditions");
    in.run.conditions.dds_security = c.at("dds_security").get<bool>();
    in.run.conditions.certifier_key = c.at("signing_key").get<std::string>() == "certifier";
  }
  const reports::RunVerdict v = reports::Judge(in.run, in.profile, in.config);
  const nlohmann::json mine = reports::DossierJson(in, v).at("verdict");
  const nlohmann::json& theirs = d.at("verdict");
  if (mine.at("overall") != theirs.at("overall"))
    diffs->push_back("overall verdict is " + theirs.at("overall").dump() + " in the dossier, " +
                     mine.at("overall").dump() + " when recomputed from the logs and the profile");
  const auto& mc = mine.at("categories");
  const auto& tc = theirs.at("categories");
  for (std::size_t i = 0; i < mc.size(); ++i) {
    if (i >= tc.size() || mc[i] != tc[i])
      diffs->push_back("category " + mc[i].at("category").get<std::string>() + ": the dossier's " +
                       (i < tc.size() ? tc[i].at("verdict").dump() : std::string("(missing)")) +
                       " verdict and its reasons differ from the recomputed " +
                       mc[i].at("verdict").dump());
  }
  if (tc.size() > mc.size())
    diffs->push_back("the dossier has " + std::to_string(tc.size()) + " categories, expected " +
                     std::to_string(mc.size()));
}

}  // namespace

std::vector<std::string> Rescore(const nlohmann::json& d, const std::string& dir) {
  std::vector<std::string> diffs;
  try {
    const evaluator::EvalConfig config =
        evaluator::LoadConfig(d.at("evaluator_config"), "dossier evaluator_config");
    const std::string vut = d.at("vessel").at("vessel_id").get<std::string>();
    const std::string manifest_path = dir + "/" + d.at("track_log").at("path").get<std::string>();
    const std::string manifest = reports::ReadFileBytes(manifest_path);
    if (common::Sha256Hex(manifest) != d.at("track_log").at("sha256").get<std::string>())
      diffs.push_back("track log manifest " + manifest_path +
                      " does not match the dossier's SHA-256");
    std::map<std::string, std::string> sha_of;  // relative path -> sha
    reports::RunDescription rescored;
    std::istringstream ms(manifest);
    for (std::string line; std::getline(ms, line);) {
      const auto sp = line.find("  ");
      if (sp != std::string::npos) sha_of[line.substr(sp + 2)] = line.substr(0, sp);
    }
    // Rule 7: the assessments the vessel reported anywhere in the run (each
    // scenario's file checked against the manifest) decide whether it is scored.
    // A file that is missing or does not match is a difference, and is not
    // read (its scenario is not rescored).
    std::size_t reports = 0;
    std::set<std::string> bad_assessments;
    for (const auto& sj : d.at("scenarios")) {
      const std::string id = sj.at("id").get<std::string>();
      const std::string rel = AssessmentsFileOf(id);
      const std::string path = dir + "/" + rel;
      // A dossier of a version before Rule 7 lists none: rescored by this
      // version, its encounters differ in their Rule 7 fields (the scoring
      // changed; rescore with the version named in its "tool").
      if (!sha_of.count(rel)) continue;
      if (!std::filesystem::is_regular_file(path)) {
        diffs.push_back("scenario " + id + ": " + rel + " is in the manifest but missing");
        bad_assessments.insert(id);
      } else if (reports::Sha256HexOfFile(path) != sha_of[rel]) {
        diffs.push_back("scenario " + id + ": " + rel +
                        " does not match its SHA-256 in the manifest");
        bad_assessments.insert(id);
      } else {
        reports += evaluator::LoadRiskReportsCsv(path).size();
      }
    }
    rescored.risk_assessments = reports;
    const std::size_t theirs_reports =
        d.contains("conditions") && d.at("conditions").contains("risk_assessments")
            ? d.at("conditions").at("risk_assessments").get<std::size_t>()
            : 0;
    if (theirs_reports != reports)
      diffs.push_back("the dossier counts " + std::to_string(theirs_reports) +
                      " risk assessments, the recorded files " + std::to_string(reports));
    for (const auto& sj : d.at("scenarios")) {
      const std::string id = sj.at("id").get<std::string>();
      const std::string rel = "observed/" + id + ".csv";
      const std::string path = dir + "/" + rel;
      if (!sha_of.count(rel)) {
        diffs.push_back("scenario " + id + ": " + rel + " is not in the track log manifest");
        continue;
      }
      if (std::filesystem::exists(path) && reports::Sha256HexOfFile(path) != sha_of[rel]) {
        diffs.push_back("scenario " + id + ": " + rel +
                        " does not match its SHA-256 in the manifest");
        continue;
      }
      if (bad_assessments.count(id)) continue;
      ScenarioScore s = ScoreObservedLog(
          path, vut, evaluator::WithVisibility(config, VisibilityOf(sj)),
          reports > 0 ? std::optional<std::string>(dir + "/" + AssessmentsFileOf(id))
                      : std::nullopt);
      const auto& enc = sj.at("encounters");
      rescored.scenarios.push_back(OutcomeOf(sj, s.encounters, s.rule18_vessels));
      if (enc.size() != s.encounters.size()) {
        diffs.push_back("scenario " + id + ": dossier has " + std::to_string(enc.size()) +
                        " encounters, rescoring gives " + std::to_string(s.encounters.size()));
        continue;
      }
      for (std::size_t i = 0; i < enc.size(); ++i) {
        const nlohmann::json mine = evaluator::EncounterToJson(s.encounters[i]);
        for (const char* key : {"contact", "rule", "kind", "contact_kind", "responsibility",
                                "t_cpa", "r_cpa", "safety", "compliance", "penalties", "conduct",
                                "conduct_penalties", "assessment", "assessment_penalties"}) {
          const nlohmann::json theirs = enc[i].contains(key) ? enc[i].at(key) : nlohmann::json();
          if (theirs != mine.at(key))
            diffs.push_back("scenario " + id + ", encounter " + std::to_string(i + 1) + " (" +
                            mine.at("contact").get<std::string>() + "): " + key + " is " +
                            theirs.dump() + " in the dossier, " + mine.at(key).dump() +
                            " when rescored");
        }
      }
    }
    if (diffs.empty()) CompareVerdict(d, config, std::move(rescored), &diffs);
  } catch (const nlohmann::json::exception& e) {
    diffs.push_back(std::string("dossier is not a roadtest.dossier/1 document: ") + e.what());
  } catch (const common::Error& e) {
    diffs.push_back(e.what());
  }
  return diffs;
}

}  // namespace roadtest::service
