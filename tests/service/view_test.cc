// Confirms the browser view's server and replay documents
// (service/view_server.h, service/view_replay.h): the page and its data are
// served, only to this host or with the token; events reach late clients in
// order and frames are decimated to the latest; the replay's alerts are the
// first instants the range fell into each band (computed by hand below);
// the errors name the file and the field.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "common/error.h"
#include "evaluator/config.h"
#include "service/view_replay.h"
#include "service/view_server.h"
#include "tests/common/scratch.h"

// Last: <resolv.h>, which cpp-httplib includes, defines _res, a parameter
// name in Eigen's headers.
#include <httplib.h>

namespace roadtest::service {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path d = roadtest_test::Scratch(::testing::TempDir() + "view-" + name + "-" +
                                      std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Reads /events for `for_ms` and returns what arrived.
std::string ReadEvents(int port, int for_ms, const std::string& query = "") {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(1, 0);
  std::string got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(for_ms);
  c.Get(("/events" + query).c_str(), [&](const char* data, size_t n) {
    got.append(data, n);
    return std::chrono::steady_clock::now() < until;
  });
  return got;
}

std::size_t Count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewServer, ServesThePageAndItsModeOnLoopback) {
  ViewServer v({.port = 0, .mode = "replay", .title = "t1"});
  ASSERT_GT(v.port(), 0);
  EXPECT_EQ(v.url(), "http://127.0.0.1:" + std::to_string(v.port()) + "/");
  httplib::Client c("127.0.0.1", v.port());
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script src=\"view.js\">"), std::string::npos);
  // Nothing from elsewhere: no absolute URL in the page or its script.
  for (const char* path : {"/", "/view.js", "/view.css"}) {
    auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
    // The SVG namespace is a name, not an address to fetch.
    std::string body = r->body;
    for (auto at = body.find("http://www.w3.org/2000/svg"); at != std::string::npos;
         at = body.find("http://www.w3.org/2000/svg"))
      body.erase(at, 26);
    EXPECT_EQ(body.find("https://"), std::string::npos) << path;
    EXPECT_EQ(body.find("http://"), std::string::npos) << path;
  }
  auto cfg = c.Get("/config.json");
  ASSERT_TRUE(cfg);
  EXPECT_EQ(json::parse(cfg->body), (json{{"mode", "replay"}, {"title", "t1"}}));
  v.SetReplay({{"mode", "replay"}, {"scenarios", json::array()}});
  auto replay = c.Get("/replay.json");
  ASSERT_TRUE(replay);
  EXPECT_EQ(json::parse(replay->body)["mode"], "replay");
  EXPECT_EQ(c.Get("/nothing-here")->status, 404);
}

TEST(ViewServer, RefusesAForeignHostHeaderOnLoopback) {
  // A page elsewhere that rebinds its own name to 127.0.0.1 sends its Host.
  ViewServer v({.port = 0});
  httplib::Client c("127.0.0.1", v.port());
  auto r = c.Get("/config.json", {{"Host", "attacker.example:80"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(c.Get("/config.json", {{"Host", "localhost:1234"}})->status, 200);
}

TEST(ViewServer, AnyOtherAddressNeedsTheToken) {
  ViewServer v({.bind = "0.0.0.0", .port = 0});
  const std::string url = v.url();
  const auto at = url.find("?token=");
  ASSERT_NE(at, std::string::npos) << url;
  const std::string token = url.substr(at + 7);
  EXPECT_EQ(token.size(), 32u);  // 16 random bytes in hex
  httplib::Client c("127.0.0.1", v.port());
  EXPECT_EQ(c.Get("/")->status, 403);
  EXPECT_EQ(c.Get("/events")->status, 403);
  EXPECT_EQ(c.Get("/?token=" + std::string(32, '0'))->status, 403);
  EXPECT_EQ(c.Get(("/?token=" + token).c_str())->status, 200);
  EXPECT_EQ(c.Get(("/config.json?token=" + token).c_str())->status, 200);
  // A given token is used as it is.
  ViewServer w({.bind = "0.0.0.0", .port = 0, .token = "secret"});
  EXPECT_NE(w.url().find("?token=secret"), std::string::npos);
}

TEST(ViewServer, LateClientsGetEveryEventInOrderThenNewOnes) {
  ViewServer v({.port = 0});
  v.Event("scenario", {{"id", "s1"}});
  v.Event("alert", {{"kind", "near-miss"}, {"message", "line one\nline two"}});
  EXPECT_EQ(v.events(), 2u);
  std::thread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    v.Event("verdict", {{"overall", "PASS"}});
  });
  const std::string got = ReadEvents(v.port(), 900);
  later.join();
  const auto a = got.find("event: scenario\ndata: {\"id\":\"s1\"}\n\n");
  const auto b = got.find("event: alert\n");
  const auto c = got.find("event: verdict\ndata: {\"overall\":\"PASS\"}\n\n");
  ASSERT_NE(a, std::string::npos) << got;
  ASSERT_NE(b, std::string::npos) << got;
  ASSERT_NE(c, std::string::npos) << got;
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  // A newline inside a value stays escaped: one data line per event.
  EXPECT_NE(got.find("line one\\nline two"), std::string::npos);
}

TEST(ViewServer, FramesAreDecimatedToTheLatest) {
  ViewServer v({.port = 0, .max_frame_hz = 10.0});
  std::string got;
  std::thread reader([&] { got = ReadEvents(v.port(), 1200); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // 500 frames in well under a second of wall time: at 10 Hz a client gets
  // a handful, and the last one it gets is the last one published.
  for (int i = 0; i < 500; ++i) v.Frame({{"i", i}});
  reader.join();
  const std::size_t frames = Count(got, "event: frame\n");
  EXPECT_GE(frames, 1u) << got;
  EXPECT_LE(frames, 12u) << got;  // 1.2 s at 10 Hz, plus one
  EXPECT_NE(got.rfind("data: {\"i\":499}"), std::string::npos) << got;
}

TEST(ViewServer, BadOptionsAndABusyPortAreErrors) {
  try {
    ViewServer v({.port = 70000});
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.view.802");
    EXPECT_NE(std::string(e.what()).find("70000 must be within [0, 65535]"), std::string::npos);
  }
  EXPECT_THROW(ViewServer({.port = 0, .max_frame_hz = 5.0}), common::Error);
  ViewServer first({.port = 0});
  try {
    ViewServer second({.port = first.port()});
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.view.801");
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())),
              std::string::npos);
  }
}

TEST(ViewServer, LoopbackAddresses) {
  EXPECT_TRUE(IsLoopbackAddress("127.0.0.1"));
  EXPECT_TRUE(IsLoopbackAddress("127.1.2.3"));
  EXPECT_TRUE(IsLoopbackAddress("::1"));
  EXPECT_TRUE(IsLoopbackAddress("localhost"));
  EXPECT_FALSE(IsLoopbackAddress("0.0.0.0"));
  EXPECT_FALSE(IsLoopbackAddress("192.168.1.10"));
  EXPECT_FALSE(IsLoopbackAddress("localhost.example"));
}

// Own ship still at the origin; the contact runs west along y = 0 from
// x = 1000 m at 20 m/s, sampled every 5 s: range(t) = |1000 - 20 t|.
std::pair<evaluator::Track, evaluator::Track> Approach() {
  evaluator::Track own({.id = "own"}), other({.id = "other"});
  for (int k = 0; k <= 20; ++k) {
    const double t = 5.0 * k;
    own.Append({.t_s = t, .pos_m = {0.0, 0.0}, .heading_deg = 0.0, .speed_mps = 0.0});
    other.Append(
        {.t_s = t, .pos_m = {1000.0 - 20.0 * t, 0.0}, .heading_deg = 270.0, .speed_mps = 20.0});
  }
  return {std::move(own), std::move(other)};
}

TEST(ViewReplay, AlertsAreTheFirstSamplesInEachBand) {
  const evaluator::EvalConfig cfg = evaluator::Preset("ship");  // R_min 926, R_nm 185, R_col 50
  auto [own, other] = Approach();
  const json e = {{"vessel", "own"}, {"contact", "other"}, {"t_detect", 0.0},   {"t_end", 100.0},
                  {"t_cpa", 50.0},   {"safety", 10.0},     {"compliance", 80.0}};
  const json a = EncounterAlerts(e, own, other, cfg);
  // t = 5: 900 m < 926 (green); t = 45: 100 m < 185 (yellow); t = 50: 0 m
  // < 50 (red); safety 10 % < 50 % at the CPA (blue); compliance 80 % is not
  // below 50 %: no second blue. Bands never repeat as the range opens again.
  ASSERT_EQ(a.size(), 4u) << a.dump(1);
  EXPECT_EQ(a[0]["t"], 5.0);
  EXPECT_EQ(a[0]["colour"], "green");
  EXPECT_EQ(a[0]["message"], "own and other at 900.0 m (< 926 m)");
  EXPECT_EQ(a[1]["t"], 45.0);
  EXPECT_EQ(a[1]["colour"], "yellow");
  EXPECT_EQ(a[2]["t"], 50.0);
  EXPECT_EQ(a[2]["kind"], "collision");
  EXPECT_EQ(a[3]["t"], 50.0);
  EXPECT_EQ(a[3]["kind"], "safety-low");
  EXPECT_EQ(a[3]["colour"], "blue");
}

TEST(ViewReplay, TracksKeepASampleASecondAndTheEnds) {
  evaluator::Track t({.id = "a"});
  for (int k = 0; k <= 21; ++k)  // every 0.5 s from 0 to 10.5 s
    t.Append({.t_s = 0.5 * k, .pos_m = {1.0 * k, 0.0}, .heading_deg = 90.0, .speed_mps = 2.0});
  const json j = TrackJson(t);
  // 0, 1, ..., 10 s (11 samples a second apart) and the last one, 10.5 s.
  ASSERT_EQ(j.size(), 12u) << j.dump();
  EXPECT_EQ(j[1], (json{1.0, 2.0, 0.0, 90.0, 2.0}));
  EXPECT_EQ(j.back()[0], 10.5);
  EXPECT_EQ(
      RingsJson(evaluator::Preset("ship")),
      (json{{"detect", 5556.0}, {"pref", 1852.0}, {"min", 926.0}, {"nm", 185.0}, {"col", 50.0}}));
}

// A run folder as `roadtest run` leaves it, reduced to what the replay reads.
fs::path RunDir() {
  fs::path d = TempDir("run");
  // c1 engaged in fishing (the observed log's kind column); own power-driven.
  std::string csv = "time,id,x,y,heading,speed,kind\n";
  for (int k = 0; k <= 20; ++k) {
    const double t = 5.0 * k;
    csv += std::to_string(t) + ",own,0,0,0,0,\n";
    csv += std::to_string(t) + ",c1," + std::to_string(1000.0 - 20.0 * t) + ",0,270,20,fishing\n";
  }
  Write(d / "observed" / "s1.csv", csv);
  json cfg = evaluator::ToJson(evaluator::Preset("ship"));
  cfg["ranges_m"]["preferred"] = 1500.0;  // a profile's override shows in the rings
  const json contact = {{"id", "c1"}, {"name", "MV Test"}, {"intended_role", "crossing-stand-on"}};
  const json encounter = {{"vessel", "own"}, {"contact", "c1"}, {"rule", "crossing-stand-on"},
                          {"meeting", 1},    {"t_detect", 0.0}, {"t_cpa", 50.0},
                          {"t_end", 100.0},  {"safety", 90.0},  {"compliance", 100.0}};
  json scenario = {{"id", "s1"}, {"status", "completed"}};
  scenario["proctor"]["contacts"] = json::array({contact});
  scenario["encounters"] = json::array({encounter});
  json dossier = {{"schema", "roadtest.dossier/1"},
                  {"evaluator_config", cfg},
                  {"scenarios", json::array({scenario})}};
  dossier["session"]["id"] = "sess";
  dossier["vessel"]["vessel_id"] = "own";
  dossier["verdict"] = {{"overall", "PASS"}, {"categories", json::array()}};
  Write(d / "dossier.json", dossier.dump());
  return d;
}

TEST(ViewReplay, ARunFolderBecomesOneScenarioPerDossierScenario) {
  const json r = RunReplay(RunDir().string());
  EXPECT_EQ(r["mode"], "replay");
  EXPECT_EQ(r["title"], "road test sess");
  EXPECT_EQ(r["verdicts"]["overall"], "PASS");
  ASSERT_EQ(r["scenarios"].size(), 1u);
  const json& s = r["scenarios"][0];
  EXPECT_EQ(s["vut"], "own");
  EXPECT_EQ(s["rings"]["pref"], 1500.0);
  EXPECT_EQ(s["names"]["c1"], "MV Test");
  EXPECT_EQ(s["intended"]["c1"], "crossing-stand-on");
  EXPECT_EQ(s["kinds"], (json{{"c1", "fishing"}}));  // the page shows "c1 (MV Test) [fishing]"
  EXPECT_EQ(s["t0"], 0.0);
  EXPECT_EQ(s["t1"], 100.0);
  EXPECT_EQ(s["tracks"]["c1"].size(), 21u);  // samples 5 s apart are all kept
  ASSERT_EQ(s["encounters"].size(), 1u);
  EXPECT_EQ(s["encounters"][0]["alerts"].size(), 3u);  // green, yellow, red; scores fine
}

TEST(ViewReplay, ErrorsNameTheFileAndTheField) {
  const fs::path empty = TempDir("empty");
  try {
    RunReplay(empty.string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.view.803");
    EXPECT_NE(std::string(e.what()).find((empty / "dossier.json").string() + ": cannot read"),
              std::string::npos)
        << e.what();
  }
  const fs::path bad = TempDir("bad");
  Write(bad / "dossier.json", R"({"evaluator_config": {}, "scenarios": {}})");
  try {
    RunReplay(bad.string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("$.scenarios must be an array, not {}"), std::string::npos)
        << e.what();
  }
  // Parsed strictly, as every input file: too deep a nesting names the place.
  const fs::path deep = TempDir("deep");
  Write(deep / "dossier.json", std::string(100, '[') + std::string(100, ']'));
  try {
    RunReplay(deep.string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.view.803");
    // The 65th '[' (1-based column 65) is one level deeper than the 64 allowed.
    EXPECT_NE(std::string(e.what()).find((deep / "dossier.json").string() + ":1:65: "),
              std::string::npos)
        << e.what();
  }
  // An evaluation of other tracks: its encounter names a vessel not in them.
  const fs::path d = RunDir();
  const json ev = {{"schema", "roadtest.evaluation/1"},
                   {"config", evaluator::ToJson(evaluator::Preset("ship"))},
                   {"encounters", {{{"vessel", "own"}, {"contact", "ghost"}}}}};
  Write(d / "ev.json", ev.dump());
  try {
    EvaluationReplay({(d / "observed" / "s1.csv").string()}, (d / "ev.json").string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_EQ(e.id(), "roadtest.view.804");
    EXPECT_NE(std::string(e.what()).find("encounters[0] is between own and ghost, but the "
                                         "tracks have no vessel ghost"),
              std::string::npos)
        << e.what();
  }
  Write(d / "not-ev.json", R"({"schema": "roadtest.dossier/1"})");
  EXPECT_THROW(
      EvaluationReplay({(d / "observed" / "s1.csv").string()}, (d / "not-ev.json").string()),
      common::Error);
}

}  // namespace
}  // namespace roadtest::service
