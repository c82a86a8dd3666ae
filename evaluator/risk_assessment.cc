#include "evaluator/risk_assessment.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"

namespace roadtest::evaluator {

AssessedRole AssessedRoleOf(Role r) {
  switch (r) {
    case Role::kNone:
      return AssessedRole::kNone;
    case Role::kHeadOn:
      return AssessedRole::kHeadOn;
    case Role::kOvertaking:
    case Role::kCrossingGiveWay:
    case Role::kGiveWay:
      return AssessedRole::kGiveWay;
    case Role::kOvertaken:
    case Role::kCrossingStandOn:
    case Role::kStandOn:
      return AssessedRole::kStandOn;
    case Role::kRestrictedVisibility:
      return AssessedRole::kRestrictedVisibility;
  }
  return AssessedRole::kNone;
}

std::optional<double> ScoreRiskAssessment(const EncounterResult& e,
                                          const std::vector<RiskReport>& reports,
                                          const EvalConfig& config, Penalties* penalties,
                                          double since_s) {
  if (e.role == Role::kNone) return std::nullopt;
  const RiskAssessmentConfig& c = config.risk_assessment;
  const double due = std::min(e.t_entry_s + c.lag_s, e.t_cpa_s);
  // In time: the assessment in force at rule entry (the latest report at or
  // before it, since the pair's previous meeting ended) says risk, or a
  // report from then to `due` does; the one that counts is the latest of
  // those, the vessel's view at `due`. Late: the first report that says
  // risk after `due`, up to the CPA.
  const RiskReport* at_entry = nullptr;
  const RiskReport* in_window = nullptr;
  const RiskReport* late = nullptr;
  for (const RiskReport& r : reports) {
    if (r.vessel != e.vessel || r.contact != e.contact || r.t_s < since_s) continue;
    if (r.t_s <= e.t_entry_s) {
      at_entry = &r;
    } else if (r.t_s <= due) {
      if (r.risk) in_window = &r;
    } else if (r.t_s <= e.t_cpa_s && r.risk && !late) {
      late = &r;
    }
  }
  const RiskReport* in_time =
      in_window ? in_window : (at_entry && at_entry->risk ? at_entry : nullptr);
  RunningScore score(penalties);
  const std::string entry =
      Sentence("rule entry t=%.1f s + lag %.0f s = %.1f s", e.t_entry_s, c.lag_s, due);
  const RiskReport* counts = nullptr;
  if (in_time) {
    counts = in_time;
  } else if (late) {
    counts = late;
    const double span = e.t_cpa_s - due;
    const double frac = span > 0.0 ? std::clamp((late->t_s - due) / span, 0.0, 1.0) : 1.0;
    score.Factor("late-risk-7", frac * c.late_penalty_pct / 100.0,
                 Sentence("risk of collision with %s reported at t=%.1f s, %.1f s after the %s "
                          "(CPA at t=%.1f s)",
                          e.contact.c_str(), late->t_s, late->t_s - due, entry.c_str(), e.t_cpa_s));
  } else {
    score.Factor("missed-risk-7", c.missed_penalty_pct / 100.0,
                 Sentence("no risk of collision with %s reported by CPA (t=%.1f s); due at %s",
                          e.contact.c_str(), e.t_cpa_s, entry.c_str()));
  }
  if (counts) {
    const AssessedRole want = AssessedRoleOf(e.role);
    if (counts->role != want)
      score.Factor("role-7", c.role_penalty_pct / 100.0,
                   Sentence("reported role %s toward %s at t=%.1f s; the evaluator's is %s (%s)",
                            AssessedRoleName(counts->role), e.contact.c_str(), counts->t_s,
                            AssessedRoleName(want), RoleName(e.role)));
  }
  return score.value();
}

namespace {

// `s` with control bytes as \xNN, for messages.
std::string Printable(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += Sentence("\\x%02x", u);
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string RiskReportCsvRow(const RiskReport& r) {
  return Sentence("%.17g", r.t_s) + "," + r.vessel + "," + r.contact + "," +
         (r.risk ? "true" : "false") + "," + AssessedRoleName(r.role) + "\n";
}

std::vector<RiskReport> LoadRiskReportsCsv(const std::string& path) {
  std::vector<RiskReport> out;
  if (!std::filesystem::exists(path)) return out;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw common::Error("input.236", path + ": cannot read the risk assessments");
  std::string line;
  std::size_t n = 0;
  auto fail = [&](const std::string& what) {
    throw common::Error("input.236", path + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF
    if (line.size() > 4096) fail("line is longer than 4096 bytes; expected a risk assessment row");
    if (n == 1) {
      if (line != kRiskReportsCsvHeader)
        fail("header '" + Printable(line) + "' is not '" + kRiskReportsCsvHeader + "'");
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    if (f.size() != 5)
      fail(std::to_string(f.size()) + " fields; expected 5 (" + kRiskReportsCsvHeader + ")");
    RiskReport r;
    const char* end = f[0].data() + f[0].size();
    const auto [ptr, ec] = std::from_chars(f[0].data(), end, r.t_s);
    if (ec != std::errc() || ptr != end || !std::isfinite(r.t_s) || r.t_s < 0.0)
      fail("field 't_s' = '" + Printable(f[0]) + "' is not a finite number >= 0");
    for (int i : {1, 2}) {
      const bool bad = f[i].empty() || std::any_of(f[i].begin(), f[i].end(), [](char c) {
                         return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
                       });
      if (bad)
        fail(std::string("field '") + (i == 1 ? "vessel" : "contact") + "' = '" + Printable(f[i]) +
             "' is not an id");
    }
    r.vessel = f[1];
    r.contact = f[2];
    if (f[3] != "true" && f[3] != "false")
      fail("field 'risk' = '" + Printable(f[3]) + "' is not true or false");
    r.risk = f[3] == "true";
    const auto role = AssessedRoleFromName(f[4]);
    if (!role)
      fail("field 'role' = '" + Printable(f[4]) +
           "' is not a role (none, give-way, stand-on, head-on, restricted-visibility)");
    r.role = *role;
    out.push_back(std::move(r));
  }
  if (n == 0)
    throw common::Error("input.236", path + ": empty or unreadable; expected the header '" +
                                         kRiskReportsCsvHeader + "'");
  return out;
}

void ApplyRiskAssessments(const std::vector<RiskReport>& reports, const std::string& vessel,
                          const EvalConfig& config, std::vector<EncounterResult>* results) {
  std::vector<RiskReport> mine;
  for (const RiskReport& r : reports)
    if (r.vessel == vessel) mine.push_back(r);
  std::stable_sort(mine.begin(), mine.end(),
                   [](const RiskReport& a, const RiskReport& b) { return a.t_s < b.t_s; });
  for (EncounterResult& e : *results) {
    if (e.vessel != vessel) continue;
    // A report of an earlier meeting of the same pair is no assessment of this one.
    double since = -std::numeric_limits<double>::infinity();
    for (const EncounterResult& o : *results)
      if (o.vessel == e.vessel && o.contact == e.contact && o.meeting < e.meeting)
        since = std::max(since, o.t_end_s);
    e.assessment_penalties.clear();
    e.assessment_pct = ScoreRiskAssessment(e, mine, config, &e.assessment_penalties, since);
  }
}

}  // namespace roadtest::evaluator
