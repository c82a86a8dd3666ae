#include "tools/proctor_command.h"

#include <csignal>
#include <cstdio>
#include <ostream>

#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"
#include "common/number_format.h"
#include "evaluator/evaluation.h"
#include "evaluator/explanation.h"
#include "evaluator/responsibility.h"
#include "proctor/scenario.h"
#include "proctor/scenario_check.h"
#include "proctor/traffic_situation.h"

namespace roadtest::tools {
namespace {
proctor::Proctor* g_running = nullptr;
void OnSignal(int) {
  if (g_running) g_running->Stop();
}
}  // namespace

int RunProctor(const ProctorCommandOptions& o, std::ostream& out, std::ostream& err) {
  try {
    common::SetUpLogging(
        o.log.For("proctor", o.proctor.session, o.proctor.out_dir + "/proctor.log"));
    const proctor::Suite suite = proctor::LoadSuiteFile(o.suite_path);
    proctor::ProctorOptions po = o.proctor;
    po.lockstep = !o.realtime;
    proctor::Proctor p(po);
    g_running = &p;
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    out << "roadtest proctor: suite " << suite.name << " (" << suite.scenarios.size()
        << " scenarios), session " << po.session << ", "
        << (po.lockstep            ? std::string("lock-step")
            : po.clock_rate == 1.0 ? std::string("real-time")
                                   : "real-time paced x" + common::FormatNumber(po.clock_rate))
        << std::endl;
    std::size_t n = 0;
    const proctor::SuiteOutcome outcome = p.Run(
        suite,
        [&](const proctor::ScenarioOutcome& s) {
          ++n;
          std::string roles;
          for (const auto& c : s.role_checks) {
            roles += " " + c.contact + ":" +
                     (c.produced ? evaluator::RoleName(*c.produced) : "never-met");
            if (!c.ok())
              roles += std::string("(intended ") + evaluator::RoleName(*c.intended) + ")";
          }
          out << evaluator::Sentence("[%zu/%zu] %-28s %-12s %6.0f s sim in %5.2f s wall (%s)", n,
                                     suite.scenarios.size(), s.id.c_str(), s.status.c_str(),
                                     s.sim_time_s, s.wall_time_s, s.reason.c_str())
              << roles << std::endl;
        },
        [&](const proctor::TickProgress& t) {
          // The scenario's pace so far, extrapolated to its time limit: an upper
          // bound, since most scenarios end when every meeting is past CPA.
          const double eta = t.t_s > 0.0 ? (t.time_limit_s - t.t_s) * t.wall_s / t.t_s : 0.0;
          out << evaluator::Sentence(
                     "[%zu/%zu] %-28s %-12s %6.0f s sim in %5.1f s wall, tick %llu "
                     "of at most %.0f s; ETA at most %.0f s",
                     t.index + 1, t.count, t.scenario_id.c_str(), "running", t.t_s, t.wall_s,
                     static_cast<unsigned long long>(t.tick), t.time_limit_s, eta)
              << std::endl;
        });
    g_running = nullptr;
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    bool inconclusive = outcome.scenarios.size() < suite.scenarios.size();
    for (const auto& s : outcome.scenarios) inconclusive |= s.status != "completed";
    out << "outcome: " << po.out_dir << "/outcome.json" << std::endl;
    return inconclusive ? 3 : 0;
  } catch (const common::Error& e) {
    g_running = nullptr;
    err << e.what() << "\n";
    return 2;
  }
}

int RunScenarioExpand(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const proctor::Suite s = proctor::LoadSuiteFile(path);
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& sc : s.scenarios) arr.push_back(proctor::ScenarioToJson(sc));
    out << nlohmann::json{{"name", s.name}, {"scenarios", arr}}.dump(2) << "\n";
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

int RunScenarioImport(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const proctor::ImportedSuite imported = proctor::ImportTrafficSituations(path);
    (void)proctor::ParseSuite(imported.suite, path);  // what runs, checked as `run` will
    for (const auto& f : imported.skipped)
      err << "roadtest scenario import: " << f
          << ": not a traffic situation (no ownShip), skipped\n";
    out << imported.suite.dump(2) << "\n";
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

int RunScenarioList(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const proctor::Suite s = proctor::LoadSuiteFile(path);
    out << s.name << ": " << s.scenarios.size() << " scenarios\n";
    for (const auto& sc : s.scenarios) {
      out << "  " << sc.id;
      for (const auto& c : sc.contacts)
        if (c.intended_role) out << "  " << c.id << "=" << evaluator::RoleName(*c.intended_role);
      out << "\n";
    }
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

int RunScenarioCheck(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const proctor::Suite s = proctor::LoadSuiteFile(path);
    out << s.name << ": " << s.scenarios.size() << " scenarios; straight courses from the start, "
        << "judged at R_detect " << common::FormatNumber(s.config.ranges_m.detect) << " m\n";
    int bad = 0;
    for (const auto& sc : s.scenarios) {
      out << "  " << sc.id << "\n";
      for (const proctor::ContactCheck& c : proctor::CheckScenario(sc, s.config)) {
        const std::string intended =
            c.intended ? std::string(evaluator::RoleName(*c.intended)) : std::string();
        if (!c.t_detect_s) {
          out << "    " << c.contact << ": never within R_detect before the time limit ("
              << common::FormatNumber(sc.time_limit_s) << " s)";
        } else {
          out << evaluator::Sentence(
              "    %s: detected at t=%.1f s, %.0f m; predicted CPA %.1f m in %.1f s; role %s",
              c.contact.c_str(), *c.t_detect_s, c.range_m, c.cpa_m, c.tcpa_s,
              evaluator::RoleName(c.role));
          // Not in sight: Rule 19, with the visibility. Toward a vessel of
          // another kind, the rule that gives the role.
          if (c.role == evaluator::Role::kRestrictedVisibility)
            out << " (Rule 19: not in sight, visibility "
                << common::FormatNumber(
                       proctor::ScenarioConfig(s.config, sc).restricted_visibility.visibility_m)
                << " m)";
          else if (c.kind != evaluator::VesselKind::kPowerDriven &&
                   c.role != evaluator::Role::kNone)
            out << " toward " << evaluator::VesselKindWords(c.kind) << ", "
                << evaluator::RuleOfRole(c.role, {.contact = c.kind});
        }
        if (c.intended) out << (c.ok() ? " (as intended)" : "");
        out << "\n";
        if (!c.ok()) {
          ++bad;
          err << path << ": scenario " << sc.id << ", contact " << c.contact << ": intended_role "
              << intended << " but the geometry gives "
              << (c.t_detect_s ? std::string(evaluator::RoleName(c.role))
                               : std::string("no encounter (never within R_detect)"))
              << "\n";
        }
      }
    }
    if (bad > 0) {
      err << path << ": " << bad << " contact" << (bad == 1 ? "" : "s")
          << " not in their intended role (exit 2)\n";
      return 2;
    }
    return 0;
  } catch (const common::Error& e) {
    err << e.what() << "\n";
    return 2;
  }
}

}  // namespace roadtest::tools
