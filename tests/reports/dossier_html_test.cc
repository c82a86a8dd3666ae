// Confirms what dossier.html shows an auditor (reports/dossier_html.cc), on a
// hand-made 3-vessel scenario whose plot geometry is computed by hand: one
// scenario plot with every vessel, time ticks, maneuver and CPA markers, a
// legend and the R_pref ring at the right radius; range, heading and speed
// charts per encounter with the threshold lines and instants; the effective
// thresholds with the profile's override; the predicted CPA at rule entry;
// the intended and scored role of every contact; every failing finding. And
// that dossier.html is a pure function of dossier.json: `roadtest render`
// (RunRender) rebuilds the written file byte for byte.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "common/sha256.h"
#include "reports/commands.h"
#include "reports/dossier.h"
#include "reports/signing.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

using evaluator::Role;
using nlohmann::json;
namespace fs = std::filesystem;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// own north from (0, -200), a east from (-200, 40), b south from (100, 200), all at 2 m/s,
// sampled every 10 s over [0, 200] s. CPA own-a: difference (-200 + 2t, 240 - 2t), shortest
// at t = 110 s, (20, 20) -> 28.3 m; own-b: (100, 400 - 4t) -> 100 m at t = 100 s.
TrackSet ThreeVessels() {
  TrackSet t;
  for (int i = 0; i <= 20; ++i) {
    const double s = 10.0 * i;
    t["own"].push_back({s, 0.0, -200.0 + 2.0 * s, 0.0, 2.0});
    t["a"].push_back({s, -200.0 + 2.0 * s, 40.0, 90.0, 2.0});
    t["b"].push_back({s, 100.0, 200.0 - 2.0 * s, 180.0, 2.0});
  }
  return t;
}

evaluator::EncounterResult Meeting(const std::string& contact, Role role, double compliance_pct,
                                   double t_cpa_s, double r_cpa_m) {
  evaluator::EncounterResult r = testing::Enc(role, compliance_pct, 90.0, r_cpa_m);
  r.contact = contact;
  r.t_detect_s = r.t_entry_s = 10.0;
  r.r_detect_m = r.r_entry_m = 284.0;
  r.t_cpa_s = t_cpa_s;
  r.t_end_s = 200.0;
  return r;
}

// The usv preset with a profile that overrides R_pref 50 -> 80 m; one scenario "crossing-3"
// of own with contacts a (intended and scored crossing-give-way, compliance 40 %) and b
// (intended head-on, scored crossing-stand-on, compliance 50 %).
DossierInput ThreeVesselInput() {
  DossierInput in;
  in.session.id = "s3";
  in.profile =
      LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/development.json");
  in.profile.evaluation = {{"ranges_m", {{"preferred", 80}}}};
  in.profile.sha256 = std::string(64, 'c');  // the golden page does not follow the file's bytes
  in.base_config = evaluator::Preset("usv");
  in.config = EffectiveConfig(in.profile, *in.base_config);
  in.vessel = {.vessel_id = "own", .vendor = "ACME", .vessel_name = "Trial"};
  in.tool.version = "0.1.0";
  ScenarioOutcome s{.scenario_id = "crossing-3", .intended_role = Role::kCrossingGiveWay};
  s.intended_roles = {{"a", Role::kCrossingGiveWay}, {"b", Role::kHeadOn}};
  s.role_mismatch = "intended head-on toward b, evaluated crossing-stand-on";
  evaluator::EncounterResult a = Meeting("a", Role::kCrossingGiveWay, 40.0, 110.0, 28.3);
  a.predicted_r_cpa0_m = 35.0;
  a.maneuver.t_maneuver_s = 60.0;
  a.maneuver.r_maneuver_m = 150.0;
  s.encounters = {a, Meeting("b", Role::kCrossingStandOn, 50.0, 100.0, 100.0)};
  in.run.scenarios = {s};
  in.tracks["crossing-3"] = ThreeVessels();
  return in;
}

std::string Html(const DossierInput& in) {
  std::ostringstream os;
  WriteHtml(in, Judge(in.run, in.profile, in.config), os);
  return os.str();
}

TEST(DossierHtml, OneScenarioPlotWithEveryVesselTicksMarkersAndLegend) {
  const std::string html = Html(ThreeVesselInput());
  EXPECT_EQ(Count(html, "<svg class=\"map\""), 1);
  EXPECT_EQ(Count(html, "class=\"track\""), 3);
  for (const char* v : {"own", "a", "b"})
    EXPECT_EQ(Count(html, std::string("class=\"track\" data-vessel=\"") + v + "\""), 1) << v;
  EXPECT_EQ(Count(html, "class=\"legend-vessel\""), 3);
  EXPECT_NE(html.find(">own (vessel under test)</text>"), std::string::npos);
  EXPECT_NE(html.find(">a</text>"), std::string::npos);
  EXPECT_NE(html.find(">b</text>"), std::string::npos);
  // 200 s of tracks: the first step of 1, 2, 5, 10, 15, 20 s giving at most 10 intervals is
  // 20 s (200 / 20 = 10): ticks at 0, 20, ..., 200 s, 11 per track.
  EXPECT_NE(html.find("time tick every 20 s"), std::string::npos);
  EXPECT_EQ(Count(html, "class=\"tick\""), 3 * 11);
  EXPECT_EQ(Count(html, "class=\"maneuver\""), 1);  // own's maneuver toward a at 60 s
  EXPECT_EQ(Count(html, "class=\"cpa\""), 2);
  EXPECT_NE(html.find("CPA a 28 m, 110 s"), std::string::npos);
  EXPECT_NE(html.find("CPA b 100 m, 100 s"), std::string::npos);
  // Scale: the tracks span x, y in [-200, 200]; the R_pref ring (80 m) around own at the CPA
  // with a, (0, 20) at 110 s, lies inside, so span = 400 m and scale = (640 - 2 x 30) / 400
  // = 1.45 SVG units per metre. Centre (0, 0) -> (320, 320); own at CPA: x 320, y 320 - 20 x
  // 1.45 = 291. R_pref radius 80 x 1.45 = 116.
  EXPECT_NE(html.find("<circle class=\"ring r-pref\" cx=\"320.0\" cy=\"291.0\" r=\"116.0\""),
            std::string::npos);
  // R_detect (300 m) around own at detection of a (10 s): (0, -180) -> y 320 + 180 x 1.45 =
  // 581, radius 300 x 1.45 = 435.
  EXPECT_NE(html.find("<circle class=\"ring r-detect\" cx=\"320.0\" cy=\"581.0\" r=\"435.0\""),
            std::string::npos);
  EXPECT_EQ(Count(html, "class=\"ring r-min\""), 2);  // at each CPA
  EXPECT_EQ(Count(html, "class=\"ring r-nm\""), 2);
  EXPECT_EQ(Count(html, "class=\"ring r-col\""), 2);
}

TEST(DossierHtml, RangeHeadingAndSpeedChartsWithThresholdsAndInstants) {
  const std::string html = Html(ThreeVesselInput());
  EXPECT_EQ(Count(html, "<svg class=\"chart range\""), 2);
  EXPECT_EQ(Count(html, "<svg class=\"chart heading\""), 2);
  EXPECT_EQ(Count(html, "<svg class=\"chart speed\""), 2);
  // Instants in each of the three charts: a has detection = rule entry, maneuver and CPA; b
  // detection = rule entry and CPA: (3 + 2) x 3.
  EXPECT_EQ(Count(html, "class=\"instant\""), 15);
  EXPECT_EQ(Count(html, ">maneuver 60 s</text>"), 3);
  EXPECT_EQ(Count(html, ">CPA 110 s</text>"), 3);
  EXPECT_EQ(Count(html, ">detection = rule entry 10 s</text>"), 6);
  for (const char* level :
       {"R_col 3 m", "R_nm 10 m", "R_min 25 m", "R_pref 80 m", "R_detect 300 m"})
    EXPECT_EQ(Count(html, std::string(">") + level + "</text>"), 2) << level;
  // Range chart of own vs a: the range is largest at detection, |(-180, 220)| = 284.3 m, below
  // R_detect, so the axis goes to 300 x 1.05 = 315 m; plot 280 - 50 - 38 = 192 high from y
  // 50: R_pref 80 m at 50 + 192 - 80 / 315 x 192 = 193.24.
  EXPECT_NE(html.find("<line class=\"level\" x1=\"62.0\" y1=\"193.2\""), std::string::npos);
}

TEST(DossierHtml, ThresholdsRolesPredictedCpaAndEveryFinding) {
  const DossierInput in = ThreeVesselInput();
  const std::string html = Html(in);
  EXPECT_NE(html.find("<tr class=\"overridden\"><td>R_pref</td><td class=\"mono\">ranges_m."
                      "preferred</td><td>50 m</td><td>80 m</td><td>overridden</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>R_min</td><td class=\"mono\">ranges_m.minimum</td><td>25 m</td>"
                      "<td>25 m</td><td></td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><th>predicted CPA at rule entry</th><td>35 m"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>a</td><td>crossing-give-way</td><td>crossing-give-way</td>"
                      "<td>yes</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>b</td><td>head-on</td><td>crossing-stand-on</td><td><b>no</b>"
                      "</td></tr>"),
            std::string::npos);
  // Every reason of every category appears (escaped), and the scenario lists both of its
  // failed per-encounter checks.
  const RunVerdict v = Judge(in.run, in.profile, in.config);
  int reasons = 0;
  for (const CategoryVerdict& c : v.categories)
    for (const std::string& r : c.reasons) {
      ++reasons;
      std::string escaped = std::regex_replace(r, std::regex("<"), "&lt;");
      EXPECT_NE(html.find(escaped), std::string::npos) << r;
    }
  EXPECT_GE(reasons, 3);
  const std::size_t scenario = html.find("<h3 id=\"scenario-0\">");
  const std::size_t first_encounter = html.find("<div class=\"encounter\">");
  ASSERT_NE(scenario, std::string::npos);
  const std::string head = html.substr(scenario, first_encounter - scenario);
  EXPECT_NE(head.find("<li>V: FAIL: scenario crossing-3: own vs a (crossing-give-way) compliance "
                      "40.0 % &lt; 70 %</li>"),
            std::string::npos);
  EXPECT_NE(head.find("<li>V: FAIL: scenario crossing-3: own vs b (crossing-stand-on) compliance "
                      "50.0 % &lt; 70 %</li>"),
            std::string::npos);
}

TEST(DossierJson, CarriesTracksThresholdsAndEveryIntendedRole) {
  const DossierInput in = ThreeVesselInput();
  const json d = DossierJson(in, Judge(in.run, in.profile, in.config));
  EXPECT_EQ(d["html_renderer"], kDossierHtmlRenderer);
  const json& s = d["scenarios"][0];
  EXPECT_EQ(s["intended_role"], "crossing-give-way");  // the first contact's, as before
  EXPECT_EQ(s["intended_roles"], (json{{"a", "crossing-give-way"}, {"b", "head-on"}}));
  EXPECT_EQ(s["tracks"]["b"]["t_s"].size(), 21u);
  EXPECT_EQ(s["tracks"]["b"]["y_m"][1], 180.0);  // 200 - 2 x 10
  EXPECT_EQ(s["tracks"]["a"]["heading_deg"][0], 90.0);
  EXPECT_EQ(d["thresholds"][3], (json{{"key", "ranges_m.preferred"},
                                      {"name", "R_pref"},
                                      {"base", 50.0},
                                      {"effective", 80.0},
                                      {"overridden", true}}));
}

TEST(DossierJson, DecimatesLongTracksDeterministically) {
  // 1201 samples (0 ... 1200 s): stride ceil(1200 / (300 - 2)) = ceil(4.03) = 5 -> samples 0,
  // 5, ..., 1200, 241 of them, the last one included.
  DossierInput in = ThreeVesselInput();
  TrackSet t;
  for (int i = 0; i <= 1200; ++i) t["own"].push_back({1.0 * i, 0.0, 1.0 * i});
  in.tracks["crossing-3"] = t;
  const json d = DossierJson(in, Judge(in.run, in.profile, in.config));
  const json& ts = d["scenarios"][0]["tracks"]["own"]["t_s"];
  ASSERT_EQ(ts.size(), 241u);
  EXPECT_EQ(ts[1], 5.0);
  EXPECT_EQ(ts.back(), 1200.0);
  EXPECT_EQ(d["scenarios"][0]["tracks"]["own"]["heading_deg"][0], nullptr);  // not known
}

TEST(DossierRender, RebuildsTheWrittenHtmlByteForByte) {
  const fs::path dir = testing::TempDir("render");
  const DossierInput in = ThreeVesselInput();
  const DossierFiles f = WriteDossierFiles(dir.string(), in, Judge(in.run, in.profile, in.config));
  const std::string written = ReadFileBytes(f.html.path);
  EXPECT_EQ(RenderHtml(json::parse(ReadFileBytes(f.json.path))), written);
  std::ostringstream out, err;
  const std::string again = (dir / "again.html").string();
  ASSERT_EQ(RunRender(f.json.path, again, out, err), 0) << err.str();
  EXPECT_EQ(ReadFileBytes(again), written);
  // dossier.json does not bind dossier.html by hash (it is its rendering): only the CSV and
  // the JUnit file.
  const json d = json::parse(ReadFileBytes(f.json.path));
  ASSERT_EQ(d["files"].size(), 2u);
  EXPECT_EQ(d["files"][0]["path"], "encounters.csv");
  EXPECT_EQ(d["files"][1]["path"], "junit.xml");
}

// dossier.html of the 3-vessel input is a golden file (tests/reports/golden/dossier.html;
// regenerate with ROADTEST_UPDATE_GOLDEN=1 and review the diff), and the rendering is pinned to
// its name: golden/dossier.html.renderer holds "kDossierHtmlRenderer sha256-of-the-golden".
// A change to the rendering under the same name fails even when the golden is regenerated, so
// that `roadtest verify` never compares a page against a different rendering of one name.
TEST(DossierRender, GoldenPageAndItsRendererName) {
  const std::string html = Html(ThreeVesselInput());
  const std::string dir = std::string(ROADTEST_SOURCE_DIR) + "/tests/reports/golden/";
  const std::string pin = std::string(kDossierHtmlRenderer) + " " + common::Sha256Hex(html) + "\n";
  std::string pinned;
  if (fs::exists(dir + "dossier.html.renderer"))
    pinned = ReadFileBytes(dir + "dossier.html.renderer");
  const bool same_name = pinned.rfind(std::string(kDossierHtmlRenderer) + " ", 0) == 0;
  if (std::getenv("ROADTEST_UPDATE_GOLDEN") && (!same_name || pinned == pin)) {
    std::ofstream(dir + "dossier.html", std::ios::binary) << html;
    std::ofstream(dir + "dossier.html.renderer", std::ios::binary) << pin;
    pinned = pin;
  }
  EXPECT_EQ(pinned, pin)
      << "dossier.html changed: if the rendering did, bump kDossierHtmlRenderer in "
         "reports/dossier.h; if only this test's input did (development.json), delete "
         "golden/dossier.html.renderer; then regenerate with ROADTEST_UPDATE_GOLDEN=1";
  ASSERT_TRUE(fs::exists(dir + "dossier.html"));
  EXPECT_EQ(ReadFileBytes(dir + "dossier.html"), html) << "golden dossier.html differs";
}

TEST(DossierRender, RefusesWhatIsNotADossier) {
  const fs::path dir = testing::TempDir("render-bad");
  const std::string p = (dir / "x.json").string();
  std::ofstream(p) << "{\"schema\": \"roadtest.profile/1\"}";
  std::ostringstream out, err;
  EXPECT_EQ(RunRender(p, "", out, err), 2);
  EXPECT_EQ(err.str(), "roadtest render: " + p +
                           ": [roadtest.dossier.543] not a roadtest.dossier/1 document (schema "
                           "\"roadtest.profile/1\")\n");
  std::ofstream(p) << "{";
  std::ostringstream out2, err2;
  EXPECT_EQ(RunRender(p, "", out2, err2), 2);
  EXPECT_EQ(err2.str(), "roadtest render: [roadtest.dossier.543] " + p + ": not JSON\n");
}

}  // namespace
}  // namespace roadtest::reports
