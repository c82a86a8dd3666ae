// Confirms the dossier files of reports/dossier.h: dossier.json carries every
// required key and the encounters behind each verdict; dossier.html is
// offline (no URL, script, link or external reference), escapes text and
// plots each scenario and encounter with tracks as SVG (more in
// dossier_html_test.cc); encounters.csv has one row per
// encounter; junit.xml is well formed and its counts match its testcases.
// junit.xml and encounters.csv are golden files (tests/reports/golden/;
// regenerate with ROADTEST_UPDATE_GOLDEN=1 and review the diff).
#include "reports/dossier.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "evaluator/report.h"
#include "reports/signing.h"
#include "tests/reports/fixtures.h"

namespace roadtest::reports {
namespace {

using nlohmann::json;
using testing::Enc;
using testing::FullCoverage;
using testing::HeadOnTracks;

namespace fs = std::filesystem;

// A run with one of each outcome: 15 good scenarios (one with a per-encounter
// failure), an unresponsive one and one with a collision.
DossierInput Input() {
  DossierInput in;
  in.session = {.id = "session-1",
                .started_utc = "2024-05-01T08:00:00Z",
                .ended_utc = "2024-05-01T12:00:00Z"};
  in.suite = {.name = "colregs-v", .sha256 = std::string(64, 'a')};
  in.profile =
      LoadProfileFile(std::string(ROADTEST_SOURCE_DIR) + "/reports/profiles/certification.json");
  in.config = evaluator::Preset("ship");
  in.vessel = {.vessel_id = "own",
               .vendor = "ACME <b>Marine</b> & Sons",
               .vessel_name = "Sea \"Trial\"",
               .software_version = "2.3.1",
               .vessel_type = "usv",
               .length_m = 12.5,
               .extra = {{"hull", "catamaran"}}};
  in.truth_mode = "ground-truth";
  in.run = FullCoverage(90.0, 90.0);
  in.run.scenarios[1].encounters[0].compliance_pct =
      40.0;  // head-on-2 fails the 70 % per-encounter threshold
  in.run.scenarios.push_back({.scenario_id = "unresponsive, one",
                              .intended_role = evaluator::Role::kOvertaking,
                              .status = ScenarioStatus::kInconclusive,
                              .reason = kReasonUnresponsive});
  in.run.scenarios.push_back({.scenario_id = "crash, starboard",
                              .intended_role = evaluator::Role::kCrossingStandOn,
                              .role_mismatch = "intended crossing-stand-on, evaluated head-on",
                              .encounters = {Enc(evaluator::Role::kHeadOn, 95.0, 0.0, 12.0)}});
  in.track_log = {.path = "logs/tracks.csv", .sha256 = std::string(64, 'b')};
  in.tool = {.name = "roadtest", .version = "0.1.0"};
  in.tracks["head-on-1"] = HeadOnTracks();
  in.tracks["crash, starboard"] = HeadOnTracks();
  return in;
}

std::string Golden(const std::string& name) {
  return std::string(ROADTEST_SOURCE_DIR) + "/tests/reports/golden/" + name;
}

void ExpectGolden(const std::string& name, const std::string& actual) {
  const std::string path = Golden(name);
  if (std::getenv("ROADTEST_UPDATE_GOLDEN")) {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path, std::ios::binary) << actual;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "missing golden file " << path << " (run with ROADTEST_UPDATE_GOLDEN=1)";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(actual, ss.str()) << "golden " << name << " differs";
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// Minimal XML well-formedness: balanced and properly nested elements, quoted
// attributes, no raw '<' or stray '&' in text. Returns "" when well formed.
std::string XmlProblem(const std::string& x) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  if (x.rfind("<?xml ", 0) == 0) i = x.find("?>") + 2;
  while (i < x.size()) {
    if (x[i] == '<') {
      const std::size_t end = x.find('>', i);
      if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
      std::string tag = x.substr(i + 1, end - i - 1);
      if (tag.empty()) return "empty tag";
      if (tag[0] == '/') {
        if (stack.empty() || stack.back() != tag.substr(1))
          return "mismatched </" + tag.substr(1) + ">";
        stack.pop_back();
      } else {
        const bool self = tag.back() == '/';
        if (self) tag.pop_back();
        const std::string name = tag.substr(0, tag.find(' '));
        // Attributes: name="value" pairs with no '<' inside values.
        static const std::regex attrs(
            R"(^[A-Za-z_:][-\w:.]*(\s+[A-Za-z_:][-\w:.]*="[^"<]*")*\s*$)");
        if (!std::regex_match(tag, attrs)) return "bad attributes in <" + tag + ">";
        if (!self) stack.push_back(name);
      }
      i = end + 1;
    } else {
      if (x[i] == '&') {
        static const std::regex entity(R"(^&(amp|lt|gt|quot|#\d+);)");
        if (!std::regex_search(x.substr(i, 8), entity)) return "stray & at " + std::to_string(i);
      }
      ++i;
    }
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

int AttrInt(const std::string& x, const std::string& element, const std::string& attr) {
  const std::regex re("<" + element + "[^>]* " + attr + "=\"(\\d+)\"");
  std::smatch m;
  if (!std::regex_search(x, m, re)) return -1;
  return std::stoi(m[1]);
}

TEST(DossierJson, HasEveryRequiredKey) {
  const DossierInput in = Input();
  const RunVerdict v = Judge(in.run, in.profile, in.config);
  const json d = DossierJson(in, v);
  EXPECT_EQ(d["schema"], "roadtest.dossier/1");
  for (const char* k : {"session", "suite", "profile", "evaluator_config", "vessel", "truth_mode",
                        "scenarios", "verdict", "track_log", "tool"})
    EXPECT_TRUE(d.contains(k)) << k;
  EXPECT_EQ(d["session"]["id"], "session-1");
  EXPECT_EQ(d["suite"], (json{{"name", "colregs-v"}, {"sha256", std::string(64, 'a')}}));
  EXPECT_EQ(d["profile"]["name"], "certification");
  EXPECT_EQ(d["profile"]["sha256"], in.profile.sha256);
  EXPECT_EQ(d["profile"]["document"], ToJson(in.profile));
  EXPECT_EQ(d["evaluator_config"], evaluator::ToJson(in.config));
  for (const char* k :
       {"vessel_id", "vendor", "vessel_name", "software_version", "vessel_type", "length_m"})
    EXPECT_TRUE(d["vessel"].contains(k)) << k;
  EXPECT_EQ(d["vessel"]["length_m"], 12.5);
  EXPECT_EQ(d["vessel"]["extra"]["hull"], "catamaran");
  EXPECT_EQ(d["truth_mode"], "ground-truth");
  EXPECT_EQ(d["track_log"], (json{{"path", "logs/tracks.csv"}, {"sha256", std::string(64, 'b')}}));
  EXPECT_EQ(d["tool"], (json{{"name", "roadtest"}, {"version", "0.1.0"}}));

  ASSERT_EQ(d["scenarios"].size(), 17u);
  const json& s0 = d["scenarios"][0];
  EXPECT_EQ(s0["id"], "head-on-1");
  EXPECT_EQ(s0["status"], "COMPLETED");
  EXPECT_EQ(s0["reason"], nullptr);
  EXPECT_EQ(s0["intended_role"], "head-on");
  EXPECT_EQ(s0["role_check"], (json{{"ok", true}}));
  const json& e0 = s0["encounters"][0];
  EXPECT_EQ(e0, [&] {  // the evaluator's encounter JSON plus the verdict classes
    json e = evaluator::EncounterToJson(in.run.scenarios[0].encounters[0]);
    e["scored"] = true;
    e["near_miss"] = false;
    e["collision"] = false;
    return e;
  }());
  EXPECT_EQ(e0["penalties"][0]["why"], "turned late at 1830 m: <late> & \"slow\"");
  const json& s15 = d["scenarios"][15];
  EXPECT_EQ(s15["status"], "INCONCLUSIVE");
  EXPECT_EQ(s15["reason"], "vessel unresponsive");
  const json& s16 = d["scenarios"][16];
  EXPECT_EQ(s16["role_check"],
            (json{{"ok", false}, {"note", "intended crossing-stand-on, evaluated head-on"}}));
  EXPECT_EQ(s16["encounters"][0]["collision"], true);

  const json& cats = d["verdict"]["categories"];
  ASSERT_EQ(cats.size(), 11u);
  EXPECT_EQ(d["verdict"]["overall"], "FAIL");
  const json& V = cats[4];
  EXPECT_EQ(V["category"], "V");
  EXPECT_EQ(V["title"], "Vessel encounters in sight of one another (Rules 13-17)");
  EXPECT_EQ(V["verdict"], "FAIL");
  EXPECT_EQ(V["encounters"].size(), 16u);  // 15 + the crash; the unresponsive scenario had none
  EXPECT_EQ(V["stats"]["collisions"], 1);
  EXPECT_EQ(cats[0]["verdict"], "NOT EVALUATED");
  EXPECT_FALSE(cats[0].contains("stats"));
  EXPECT_EQ(cats[10]["verdict"], "FAIL");
}

TEST(DossierJson, VerdictReasonsAreTheFailedChecks) {
  const DossierInput in = Input();
  const json d = DossierJson(in, Judge(in.run, in.profile, in.config));
  // Safety: 15 x 90 + 0 = 1350 over 16 scored = 84.375 -> passes; compliance:
  // (14 x 90 + 40 + 95) / 16 = 1395 / 16 = 87.19 -> passes.
  EXPECT_EQ(d["verdict"]["categories"][4]["reasons"],
            (json{"scenario head-on-2: own vs tgt (head-on) compliance 40.0 % < 70 %",
                  "collisions: 1 > 0 allowed (r_cpa < R_col 50 m)",
                  "scenario unresponsive, one INCONCLUSIVE: vessel unresponsive"}));
}

TEST(DossierHtml, IsOfflineEscapedAndPlotsEncounters) {
  const DossierInput in = Input();
  std::ostringstream os;
  WriteHtml(in, Judge(in.run, in.profile, in.config), os);
  const std::string html = os.str();
  for (const char* banned :
       {"http://", "https://", "<script", "<link", "src=", "href=", "url(", "@import", "//cdn"})
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // The verdict table comes before the scenarios.
  EXPECT_LT(html.find("Verdict by category"), html.find("<h2>Scenarios</h2>"));
  // Two scenarios have tracks, one encounter each: two scenario plots, each with both tracks,
  // and two range charts (the tracks have no heading or speed: no heading or speed chart).
  EXPECT_EQ(Count(html, "<svg class=\"map\""), 2);
  EXPECT_EQ(Count(html, "<svg class=\"chart range\""), 2);
  EXPECT_EQ(Count(html, "<svg class=\"chart heading\""), 0);
  EXPECT_EQ(Count(html, "<svg"), Count(html, "</svg>"));
  EXPECT_EQ(Count(html, "class=\"track\""), 4);
  // Range rings in the colours of Fig. 3 / 17 around own at CPA: own at (0, 0), tgt at
  // (300, 0) at 500 s -> a 300 m CPA line.
  EXPECT_EQ(Count(html, "class=\"ring r-min\""), 2);  // R_min green
  EXPECT_EQ(Count(html, "class=\"ring r-nm\""), 2);   // R_nm orange
  EXPECT_EQ(Count(html, "class=\"ring r-col\""), 2);  // R_col red
  EXPECT_EQ(Count(html, "class=\"ring r-pref\""), 2);
  EXPECT_NE(html.find("<title>R_min 926 m around own at CPA with tgt</title>"), std::string::npos);
  EXPECT_NE(html.find("<th>CPA</th><td>1000 m at 500.0 s"), std::string::npos);
  // Escaping of every text from the inputs.
  EXPECT_NE(html.find("ACME &lt;b&gt;Marine&lt;/b&gt; &amp; Sons"), std::string::npos);
  EXPECT_EQ(html.find("<b>Marine"), std::string::npos);
  EXPECT_NE(html.find("Sea &quot;Trial&quot;"), std::string::npos);
  EXPECT_NE(html.find("turned late at 1830 m: &lt;late&gt; &amp; &quot;slow&quot;"),
            std::string::npos);
  EXPECT_EQ(html.find("<late>"), std::string::npos);
  // Score breakdown and verdicts.
  EXPECT_NE(html.find("delayed-action"), std::string::npos);
  EXPECT_EQ(Count(html, "No track data for a plot."), 14);  // 16 encounters, 2 with tracks
  EXPECT_EQ(Count(html, "No track data for a plot of the scenario."), 15);  // 17 scenarios
  EXPECT_NE(html.find("class=\"verdict fail\">FAIL"), std::string::npos);
  EXPECT_NE(html.find("class=\"verdict not-evaluated\">NOT EVALUATED"), std::string::npos);
}

TEST(DossierCsv, OneRowPerEncounterAndGolden) {
  const DossierInput in = Input();
  std::ostringstream os;
  WriteEncountersCsv(in, Judge(in.run, in.profile, in.config), os);
  const std::string csv = os.str();
  EXPECT_EQ(Count(csv, "\n"), 1 + 16);  // header + 16 encounters
  ExpectGolden("encounters.csv", csv);
}

TEST(DossierJUnit, WellFormedCountsMatchAndGolden) {
  const DossierInput in = Input();
  std::ostringstream os;
  WriteJUnit(in, Judge(in.run, in.profile, in.config), os);
  const std::string x = os.str();
  EXPECT_EQ(XmlProblem(x), "");
  const int cases = Count(x, "<testcase "), failures = Count(x, "<failure "),
            errors = Count(x, "<error "), skipped = Count(x, "<skipped ");
  EXPECT_EQ(cases, 17 + 11);  // scenarios + categories
  EXPECT_EQ(AttrInt(x, "testsuites", "tests"), cases);
  EXPECT_EQ(AttrInt(x, "testsuites", "failures"), failures);
  EXPECT_EQ(AttrInt(x, "testsuites", "errors"), errors);
  EXPECT_EQ(AttrInt(x, "testsuites", "skipped"), skipped);
  // Scenarios: head-on-2 and crash fail (their encounters are cited by failed
  // checks), the unresponsive one is an error. Categories: V and XI fail, II
  // is inconclusive (an error: the unresponsive scenario), eight not
  // evaluated are skipped.
  EXPECT_EQ(failures, 2 + 2);
  EXPECT_EQ(errors, 1 + 1);
  EXPECT_EQ(skipped, 8);
  // Suite totals add up.
  int suite_tests = 0;
  const std::regex re("<testsuite name=\"[^\"]*\" tests=\"(\\d+)\"");
  for (auto it = std::sregex_iterator(x.begin(), x.end(), re); it != std::sregex_iterator(); ++it)
    suite_tests += std::stoi((*it)[1]);
  EXPECT_EQ(suite_tests, cases);
  EXPECT_NE(x.find("name=\"unresponsive, one\""), std::string::npos);
  EXPECT_NE(x.find("<error message=\"INCONCLUSIVE: vessel unresponsive\" type=\"INCONCLUSIVE\"/>"),
            std::string::npos);
  ExpectGolden("junit.xml", x);
}

TEST(DossierJUnit, DetectsMalformedXml) {
  // The checker itself: a confirmation that it can fail.
  EXPECT_NE(XmlProblem("<a><b></a></b>"), "");
  EXPECT_NE(XmlProblem("<a x=1></a>"), "");
  EXPECT_NE(XmlProblem("<a>&nope</a>"), "");
  EXPECT_NE(XmlProblem("<a>"), "");
  EXPECT_EQ(XmlProblem("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/>&amp;</a>\n"), "");
}

TEST(DossierFiles, WritesFourFilesWithTheirHashes) {
  const fs::path dir = fs::path(ROADTEST_BINARY_DIR) / "tests" / "reports" / "tmp" / "dossier";
  fs::remove_all(dir);
  const DossierInput in = Input();
  const RunVerdict v = Judge(in.run, in.profile, in.config);
  const DossierFiles f = WriteDossierFiles(dir.string(), in, v);
  for (const FileRef* r : {&f.json, &f.html, &f.csv, &f.junit}) {
    SCOPED_TRACE(r->path);
    EXPECT_TRUE(fs::exists(r->path));
    EXPECT_EQ(Sha256HexOfFile(r->path), r->sha256);
  }
  EXPECT_EQ(fs::path(f.json.path).filename(), "dossier.json");
  EXPECT_EQ(fs::path(f.junit.path).filename(), "junit.xml");
  const std::string text = ReadFileBytes(f.json.path);
  // dossier.json binds the CSV and JUnit files, written first, by their hashes; dossier.html
  // is its rendering.
  DossierInput bound = in;
  bound.files = {{"encounters.csv", f.csv.sha256}, {"junit.xml", f.junit.sha256}};
  EXPECT_EQ(json::parse(text), DossierJson(bound, v));
  EXPECT_EQ(ReadFileBytes(f.html.path), RenderHtml(json::parse(text)));
  EXPECT_EQ(json::parse(text)["files"][1],
            json({{"path", "junit.xml"}, {"sha256", Sha256HexOfFile(f.junit.path)}}));
  EXPECT_EQ(text.back(), '\n');
  // Private whatever the umask: owner read/write only.
  EXPECT_EQ(fs::status(f.json.path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

}  // namespace
}  // namespace roadtest::reports
