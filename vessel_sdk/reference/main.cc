// roadtest-reference-vessel: a vessel under test for demos and for testing
// the proctor and the certifier. Parses options, builds one VesselClient and
// one ReferenceVessel, runs the session, maps the outcome to an exit code:
//   0    the session finished
//   1    the session failed (the Status is printed on stderr)
//   2    usage error or invalid option
//   128+N stopped by signal N (SIGINT, SIGTERM)
#include <signal.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "common/error.h"
#include "common/log.h"
#include "roadtest/vessel_sdk.h"
#include "vessel_sdk/program/vessel_program.h"
#include "vessel_sdk/reference/autonomy.h"
#include "vessel_sdk/reference/reference_vessel.h"

namespace {

namespace sdk = roadtest::vessel_sdk;
namespace ref = roadtest::vessel_sdk::reference;
namespace program = roadtest::vessel_sdk::program;

// Vessel particulars sent in the Join, per preset.
struct Particulars {
  const char* vessel_type;
  double length_m;
  double max_speed_mps;
  double max_turn_rate_dps;
};
Particulars ParticularsFor(const std::string& preset) {
  if (preset == "ship") return {"cargo", 150.0, 12.0, 2.0};
  return {"usv", 5.0, 5.0, 20.0};
}

using program::kExitFailed;
using program::kExitOk;
using program::kExitUsage;

// The command-line options, with their defaults.
struct Options {
  program::CommonFlags common;  // --session, --domain, --network, --join-timeout, --log-*
  std::string vessel_id = "reference-vessel";
  std::string behavior_name = "normal";
  std::string preset = "usv";
};

// Declares every option of `app`, each parsed into its field of `o`.
void DeclareOptions(CLI::App* app, Options* o) {
  app->set_version_flag("--version", std::string(ROADTEST_VERSION));
  program::DeclareCommonFlags(app, &o->common);
  app->add_option("--vessel-id", o->vessel_id, "This vessel's id in the session")
      ->capture_default_str();
  app->add_option("--behavior", o->behavior_name,
                  "normal | ignore | port | late | standon-maneuver | silent | ignore-rule-18 | "
                  "ignore-rule-19 | resume-early | misreport-risk | no-risk-report")
      ->capture_default_str()
      ->check(CLI::IsMember({"normal", "ignore", "port", "late", "standon-maneuver", "silent",
                             "ignore-rule-18", "ignore-rule-19", "resume-early", "misreport-risk",
                             "no-risk-report"}));
  app->add_option("--preset", o->preset, "Ranges to act on: usv | ship (as the evaluator presets)")
      ->capture_default_str()
      ->check(CLI::IsMember({"usv", "ship"}));
}

// The identity sent in the Join: the options' ids, the behaviour in the name, and the
// particulars of the preset.
sdk::VesselIdentity IdentityFor(const Options& o, ref::Behavior behavior) {
  const Particulars particulars = ParticularsFor(o.preset);
  sdk::VesselIdentity identity;
  identity.session = o.common.session;
  identity.vessel_id = o.vessel_id;
  identity.vendor = "roadtest";
  identity.vessel_name = std::string("reference vessel (") + ref::BehaviorName(behavior) + ")";
  identity.software_version = ROADTEST_VERSION;
  identity.vessel_type = particulars.vessel_type;
  identity.length_m = particulars.length_m;
  identity.max_speed_mps = particulars.max_speed_mps;
  identity.max_turn_rate_dps = particulars.max_turn_rate_dps;
  return identity;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "roadtest-reference-vessel: a simple COLREGS-aware vessel under test (and faulty variants) "
      "speaking the road-test protocol through the vessel SDK"};
  Options o;
  DeclareOptions(&app, &o);
  if (auto code = program::Parse(app, argc, argv)) return *code;
  if (int code = program::SetUpLogging("roadtest-reference-vessel", "reference-vessel", o.common);
      code != kExitOk)
    return code;

  const ref::Behavior behavior = *ref::BehaviorFromName(o.behavior_name);
  ref::AutonomyParams params;
  try {
    params = ref::ParamsForPreset(o.preset);
  } catch (const roadtest::common::Error& e) {
    spdlog::error("{}", e.what());
    return kExitUsage;
  }
  const sdk::VesselIdentity identity = IdentityFor(o, behavior);

  sdk::ClientOptions options;
  if (int code = program::ClientOptionsFrom(o.common, &options); code != kExitOk) return code;
  const sigset_t signals = program::BlockStopSignals();
  std::unique_ptr<sdk::VesselClient> client;
  if (int code = program::CreateClient(identity, options, &client); code != kExitOk) return code;
  spdlog::info("vessel {} joining on domain {} ({}), behaviour {}, preset {}", o.vessel_id,
               client->domain_id(), client->network(), ref::BehaviorName(behavior), o.preset);
  ref::ReferenceVessel vessel(params, behavior);
  return program::RunUntilDone(client.get(), vessel, signals);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {  // a bug or exhausted memory: say so, never abort
    std::cerr << "roadtest-reference-vessel: internal error: " << e.what() << "\n";
    return kExitFailed;
  }
}
