// The road test's verdict against a forger (issue "no one can hijack or
// forge"), end to end with `roadtest run` over DDS on loopback:
//   * a FAIL dossier edited to PASS and re-signed with the very key that
//     signed it passes the signature check but not `verify --rescore`, which
//     recomputes the verdict from the logs and the signed profile;
//   * every file the run ships is bound by the signature: an edit to
//     encounters.csv, dossier.html (the rendering of the signed dossier.json),
//     junit.xml or the proctor's files fails
//     plain `verify`;
//   * the certification profile needs the certifier's key (given with --key,
//     held outside the run folder, private) and DDS Security: without them
//     the run is refused before it starts, or its summary is INCONCLUSIVE;
//   * everything the run writes is private whatever the umask.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "reports/signing.h"
#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
void Spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

Result Verify(const std::string& out, bool rescore) {
  return Sh(Bin() + "/roadtest verify " + out + "/dossier.json.dsse --key " + out +
            "/signing-key.pub" + (rescore ? " --rescore" : ""));
}

// A certifier's key outside every run folder.
std::string CertifierKey() {
  static const std::string key = [] {
    const std::string dir = OutDir("certifier");
    fs::create_directories(dir);
    const std::string k = dir + "/certifier.pem";
    EXPECT_EQ(Sh(Bin() + "/roadtest keygen --out " + k).exit_code, 0);
    return k;
  }();
  return key;
}

TEST(Trust, ForgedPassReSignedWithTheRunsKeyFailsRescore) {
  const std::string out = OutDir("forged");
  const Result r = RunRoadTest("scenarios/canonical.json", "port", out);
  ASSERT_EQ(r.exit_code, 1) << r.output;  // FAIL: port turns

  // The forger holds the signing key (here the development key) and edits
  // the verdict, then re-signs: the signature is valid again.
  json d = ReadJson(out + "/dossier.json");
  d["verdict"]["overall"] = "PASS";
  for (auto& c : d["verdict"]["categories"])
    if (c["verdict"] == "FAIL") {
      c["verdict"] = "PASS";
      c["reasons"] = json::array();
    }
  const std::string body = d.dump(2) + "\n";
  Spit(out + "/dossier.json", body);
  const auto key =
      roadtest::reports::LoadPrivateKey(ConfigHome() + "/roadtest/development-key.pem");
  Spit(out + "/dossier.json.dsse", roadtest::reports::Sign(body, key) + "\n");
  // dossier.html still shows the FAIL: plain verify sees it is not the
  // rendering of the signed dossier.
  const Result stale = Verify(out, false);
  EXPECT_EQ(stale.exit_code, 1) << stale.output;
  EXPECT_NE(stale.output.find("dossier.html is not the rendering of the signed dossier.json"),
            std::string::npos)
      << stale.output;
  // The forger renders it anew: the signature and every file check out.
  ASSERT_EQ(
      Sh(Bin() + "/roadtest render " + out + "/dossier.json -o " + out + "/dossier.html").exit_code,
      0);
  const Result plain = Verify(out, false);
  EXPECT_EQ(plain.exit_code, 0) << plain.output;

  const Result rescore = Verify(out, true);
  EXPECT_EQ(rescore.exit_code, 1) << rescore.output;
  EXPECT_NE(rescore.output.find("overall verdict is \"PASS\" in the dossier, \"FAIL\" when "
                                "recomputed"),
            std::string::npos)
      << rescore.output;
  EXPECT_NE(rescore.output.find("category V: the dossier's \"PASS\" verdict"), std::string::npos)
      << rescore.output;
}

TEST(Trust, EveryShippedFileIsBoundBySignature) {
  const std::string out = OutDir("bound");
  const Result r = RunRoadTest("tests/data/integration/two-scenarios.json", "", out);
  ASSERT_NE(r.exit_code, 2) << r.output;
  const Result ok = Verify(out, false);
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  // 2 proctor track logs + 2 event logs + outcome.json, encounters.csv,
  // junit.xml, the manifest, 2 observed logs and their 2 Rule 7 assessment
  // logs = 12; dossier.html is checked as the rendering of the signed
  // dossier.json.
  EXPECT_NE(ok.output.find("12 shipped files match the signed SHA-256"), std::string::npos)
      << ok.output;
  EXPECT_NE(ok.output.find(out + "/dossier.html is the rendering of the signed dossier"),
            std::string::npos)
      << ok.output;

  for (const char* rel : {"encounters.csv", "dossier.html", "junit.xml", "proctor/outcome.json",
                          "proctor/tracks/head-on.csv", "proctor/events-crossing.jsonl"}) {
    SCOPED_TRACE(rel);
    const std::string path = out + "/" + rel;
    const std::string original = Slurp(path);
    ASSERT_FALSE(original.empty());
    std::string edited = original;
    edited[edited.size() / 2] = edited[edited.size() / 2] == '1' ? '2' : '1';
    Spit(path, edited);
    const Result bad = Verify(out, false);
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_NE(bad.output.find(rel == std::string("dossier.html")
                                  ? path + " is not the rendering of the signed dossier.json"
                                  : path + " differs from the SHA-256 the signed dossier binds"),
              std::string::npos)
        << bad.output;
    Spit(path, original);
  }
  // A file not shipped is listed, not an error.
  fs::remove(out + "/junit.xml");
  const Result partial = Verify(out, false);
  EXPECT_EQ(partial.exit_code, 0) << partial.output;
  EXPECT_NE(partial.output.find("not present, not checked: junit.xml"), std::string::npos)
      << partial.output;
}

// A vessel that joins under a scripted contact's id would share that
// contact's track in the truth frames (and so its Rule 18 kind): the proctor
// refuses the Join, and the scenario ends INCONCLUSIVE naming why.
TEST(Trust, AVesselCannotJoinUnderAContactsId) {
  const std::string dir = OutDir("contact-id");
  fs::create_directories(dir);
  Spit(dir + "/suite.json", R"({"schema": "roadtest.suite/1", "name": "one",
    "evaluation": {"preset": "usv"},
    "scenarios": [{"id": "fishing", "time_limit_s": 60,
      "vessel": {"start": {"speed_mps": 2}},
      "contacts": [{"id": "c1", "kind": "fishing",
        "placement": {"cpa_m": 0, "tcpa_s": 200, "relative_course_deg": 90}}]}]})");
  const std::string out = OutDir("contact-id-run");
  const std::string vessel = Bin() +
                             "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain "
                             "$ROADTEST_DOMAIN --vessel-id c1";
  const Result r = Sh(Bin() + "/roadtest run --suite " + dir + "/suite.json --vessel '" + vessel +
                      "' --out " + out + " --profile " + Src("reports/profiles/development.json") +
                      " --join-timeout-s 5 --tick-timeout-s 3");
  EXPECT_EQ(r.exit_code, 3) << r.output;  // inconclusive
  const json d = ReadJson(out + "/dossier.json");
  ASSERT_EQ(d["scenarios"].size(), 1u);
  EXPECT_EQ(d["scenarios"][0]["status"], "INCONCLUSIVE");
  EXPECT_NE(d["scenarios"][0]["reason"].get<std::string>().find(
                "vessel id c1 is a contact's id in the suite"),
            std::string::npos)
      << d["scenarios"][0].dump();
}

TEST(Trust, CertificationProfileRefusesToStartWithoutTheCertifiersKey) {
  const std::string out = OutDir("no-key");
  const Result r = Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") +
                      " --vessel true --out " + out + " --profile " +
                      Src("reports/profiles/certification.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[roadtest.usage.410] profile certification requires the certifier's "
                          "signing key: give --key KEY"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/dossier.json"));
  EXPECT_FALSE(fs::exists(out + "/proctor"));  // nothing ran
}

TEST(Trust, ABadProfileStopsTheRunBeforeAnythingStarts) {
  const std::string dir = OutDir("bad-profile");
  fs::create_directories(dir);
  Spit(dir + "/p.json",
       "{\"schema\": \"roadtest.profile/1\", \"name\": \"x\",\n  \"name\": \"y\"}");
  const std::string out = OutDir("bad-profile-run");
  const Result r = Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") +
                      " --vessel true --out " + out + " --profile " + dir + "/p.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[roadtest.profile.510]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/proctor"));  // nothing ran
}

TEST(Trust, KeysReadableByOthersOrInsideTheRunFolderAreRefused) {
  const std::string dir = OutDir("loose-key");
  fs::create_directories(dir);
  ASSERT_EQ(Sh(Bin() + "/roadtest keygen --out " + dir + "/k.pem").exit_code, 0);
  fs::permissions(dir + "/k.pem", fs::perms::group_read, fs::perm_options::add);
  const std::string out = OutDir("loose-key-run");
  const Result r = Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") +
                      " --vessel true --out " + out + " --key " + dir + "/k.pem");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(
      r.output.find("[roadtest.signing.525] private key file '" + dir + "/k.pem' has mode 0640"),
      std::string::npos)
      << r.output;

  // The run folder holds the evidence; the key that signs it may not be there.
  const std::string inside = OutDir("key-inside");
  fs::create_directories(inside);
  ASSERT_EQ(Sh(Bin() + "/roadtest keygen --out " + inside + "/k.pem").exit_code, 0);
  const Result r2 = Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") +
                       " --vessel true --out " + inside + " --key " + inside + "/k.pem");
  EXPECT_EQ(r2.exit_code, 2) << r2.output;
  EXPECT_NE(r2.output.find("[roadtest.usage.411] --key " + inside +
                           "/k.pem is inside the output "
                           "folder"),
            std::string::npos)
      << r2.output;
}

TEST(Trust, CertificationPassesOnlyWithDdsSecurityAndTheCertifiersKey) {
  const std::string key = CertifierKey();
  const std::string secure = OutDir("cert-secure");
  // umask 022 would leave files world-readable; the run's are private anyway.
  const std::string vessel =
      Bin() + "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain $ROADTEST_DOMAIN";
  auto run = [&](const std::string& out, const std::string& extra) {
    return Sh("umask 022 && " + Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") +
              " --vessel '" + vessel + "' --out " + out + " --profile " +
              Src("reports/profiles/certification.json") + " --key " + key +
              " --join-timeout-s 20 --tick-timeout-s 3 " + extra);
  };
  const Result r = run(secure, "");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json d = ReadJson(secure + "/dossier.json");
  EXPECT_EQ(d["conditions"]["dds_security"], true);
  EXPECT_EQ(d["conditions"]["signing_key"], "certifier");
  EXPECT_EQ(d["conditions"]["signing_key_id"].get<std::string>().size(), 64u);
  EXPECT_EQ(Category(d, "XI")["verdict"], "PASS");
  struct stat st {};
  for (const char* f : {"", "/dossier.json", "/dossier.json.dsse", "/observed",
                        "/proctor/outcome.json", "/security/vessel/key.pem"}) {
    ASSERT_EQ(::stat((secure + f).c_str(), &st), 0) << f;
    EXPECT_EQ(st.st_mode & 077, 0u) << f << " mode " << std::oct << (st.st_mode & 0777);
  }
  const Result v = Verify(secure, true);
  EXPECT_EQ(v.exit_code, 0) << v.output;

  // Open DDS: the vessel's conduct is the same, the evidence is not.
  const std::string open = OutDir("cert-insecure");
  const Result ri = run(open, "--insecure");
  EXPECT_EQ(ri.exit_code, 3) << ri.output;
  const json di = ReadJson(open + "/dossier.json");
  EXPECT_EQ(di["conditions"]["dds_security"], false);
  EXPECT_EQ(Category(di, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(di, "XI")["verdict"], "INCONCLUSIVE");
  EXPECT_EQ(Category(di, "XI")["reasons"][0],
            "profile certification requires DDS Security; the road test ran without it "
            "(--insecure)");
  EXPECT_EQ(Verify(open, true).exit_code, 0);  // an honest INCONCLUSIVE verifies
}

// The vessel command of `roadtest run` starting two reference vessels at
// once with the session's (vessel) credentials from the environment.
std::string TwoVessels(const std::string& id_a, const std::string& id_b) {
  const std::string ref = Bin() +
                          "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain "
                          "$ROADTEST_DOMAIN --vessel-id ";
  return ref + id_a + " & " + ref + id_b + "; wait";
}

TEST(OneVesselPerSession, SecondVesselMakesTheRunInconclusiveAndBothNameTheFirst) {
  const std::string out = OutDir("two-vessels");
  const Result r =
      Sh(Bin() + "/roadtest run --suite " + Src("tests/data/integration/two-scenarios.json") +
         " --vessel '" + TwoVessels("alpha", "bravo") + "' --out " + out +
         " --join-timeout-s 20 --tick-timeout-s 3");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  const json o = ReadJson(out + "/proctor/outcome.json");
  // Whichever joined first sailed; proctor and evaluator name that one.
  const std::string bound = o["vessel"]["vessel_id"];
  const std::string other = bound == "alpha" ? "bravo" : "alpha";
  EXPECT_EQ(d["vessel"]["vessel_id"], bound);
  ASSERT_EQ(d["scenarios"].size(), 2u);
  const std::string why = "a second vessel joined the session: '" + other + "'";
  EXPECT_EQ(d["scenarios"][0]["status"], "INCONCLUSIVE");
  EXPECT_EQ(d["scenarios"][0]["reason"].get<std::string>().rfind(why, 0), 0u) << d["scenarios"];
  EXPECT_EQ(d["scenarios"][1]["status"], "INCONCLUSIVE");
  EXPECT_EQ(d["scenarios"][1]["reason"].get<std::string>().rfind("session compromised: " + why, 0),
            0u)
      << d["scenarios"];
  EXPECT_EQ(Category(d, "XI")["verdict"], "INCONCLUSIVE");
}

TEST(OneVesselPerSession, TwoProcessesWithTheSameVesselIdAreNoticed) {
  const std::string out = OutDir("twins");
  const Result r =
      Sh(Bin() + "/roadtest run --suite " + Src("tests/data/integration/two-scenarios.json") +
         " --vessel '" + TwoVessels("twin", "twin") + "' --out " + out +
         " --join-timeout-s 20 --tick-timeout-s 3");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(d["scenarios"][0]["status"], "INCONCLUSIVE");
  // Whichever the proctor sees first: the twin's Join or its helm commands.
  const std::string reason = d["scenarios"][0]["reason"];
  EXPECT_TRUE(reason ==
                  "a second vessel joined the session: 'twin' (vendor 'roadtest') from another "
                  "writer, while the session is bound to 'twin'" ||
              reason ==
                  "a second writer of helm commands for vessel 'twin' (two processes claim to be "
                  "the vessel under test)")
      << reason;
}

TEST(OneSessionPerId, ASessionInUseOnTheDomainIsRefusedAtStart) {
  const std::string a = OutDir("in-use-a"), b = OutDir("in-use-b");
  const std::string session = "in-use-" + std::to_string(::getpid());
  const std::string domain = std::to_string(150 + ::getpid() % 50);
  const std::string proctor = Bin() + "/roadtest proctor --suite " +
                              Src("tests/data/integration/two-scenarios.json") + " --session " +
                              session + " --domain " + domain + " --join-timeout-s 8 --out ";
  // The first proctor waits for a vessel that never comes (8 s per scenario).
  // The second starts once the first announces: its first scenario's event
  // log exists (a fixed delay raced a loaded machine's start-up), plus 1 s
  // for discovery.
  ASSERT_EQ(std::system((proctor + a + " > /dev/null 2>&1 &").c_str()), 0);
  const Result second =
      Sh("for i in $(seq 100); do [ -e " + a +
         "/events-head-on.jsonl ] && break; sleep 0.1; done; sleep 1 && " + proctor + b);
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("[roadtest.dds.103] session " + session +
                               " is already in use on DDS domain " + domain +
                               " (another proctor announces it); choose another --session"),
            std::string::npos)
      << second.output;
  EXPECT_FALSE(fs::exists(b + "/outcome.json"));
  Sh("pkill -f 'session " + session + "' ; true");
}

// Faults end in stated verdicts, fast. The canonical suite in real time
// would take over an hour; each fault stops it within seconds.
Result RunWithFault(const std::string& out, const std::string& fault) {
  const std::string ref = Bin() +
                          "/roadtest-reference-vessel --session $ROADTEST_SESSION --domain "
                          "$ROADTEST_DOMAIN";
  return Sh(Bin() + "/roadtest run --suite " + Src("scenarios/canonical.json") + " --vessel '" +
            ref + " & sleep 2; " + fault + "; wait $!' --out " + out +
            " --realtime --join-timeout-s 20 --tick-timeout-s 3");
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(Faults, AFullDiskStopsTheProctorWithTheFileNamed) {
  // The event log of the first scenario is /dev/full: every write fails
  // with ENOSPC, as on a full disk.
  const std::string out = OutDir("full-disk");
  fs::create_directories(out);
  fs::create_symlink("/dev/full", out + "/events-head-on.jsonl");
  const Result r =
      Sh(Bin() + "/roadtest proctor --suite " + Src("tests/data/integration/two-scenarios.json") +
         " --session full-" + std::to_string(::getpid()) + " --domain " +
         std::to_string(1 + ::getpid() % 100) + " --out " + out + " --join-timeout-s 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("[roadtest.output.303] " + out +
                          "/events-head-on.jsonl: writing the event log failed (No space left on "
                          "device); the log is incomplete"),
            std::string::npos)
      << r.output;
}

TEST(Faults, KilledEvaluatorStopsTheRunWithinSeconds) {
  const std::string out = OutDir("kill-evaluator");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r =
      RunWithFault(out, "pkill -KILL -f \"roadtest evaluator --session $ROADTEST_SESSION\"");
  EXPECT_LT(Seconds(t0), 2.0 + 5.0 + 3.0);  // the fault at 2 s, noticed within 5 s, set-up
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("INCONCLUSIVE: the evaluator exited (status 137) before the suite "
                          "ended"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/dossier.json.dsse"));  // nothing signed for an unjudged run
}

TEST(Faults, KilledProctorLeavesEveryScenarioNotRunInconclusive) {
  const std::string out = OutDir("kill-proctor");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = RunWithFault(
      out, "pkill -KILL -f \"roadtest proctor --suite .* --session $ROADTEST_SESSION\"");
  EXPECT_LT(Seconds(t0), 2.0 + 5.0 + 5.0);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("INCONCLUSIVE: the proctor died (signal 9)"), std::string::npos)
      << r.output;
  const json d = ReadJson(out + "/dossier.json");
  ASSERT_EQ(d["scenarios"].size(), 15u);  // all of the suite, run or not
  EXPECT_EQ(d["scenarios"][0]["status"], "INCONCLUSIVE");
  EXPECT_EQ(d["scenarios"][14]["reason"],
            "not run: the session ended before this scenario started");
  EXPECT_EQ(Category(d, "XI")["verdict"], "INCONCLUSIVE");
  EXPECT_EQ(Verify(out, true).exit_code, 0);  // signed, and it says what happened
}

TEST(Faults, VesselThatDiesMidSuiteLeavesTheRestInconclusive) {
  const std::string out = OutDir("kill-vessel");
  const Result r = RunWithFault(out, "kill -KILL $!");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const json d = ReadJson(out + "/dossier.json");
  ASSERT_EQ(d["scenarios"].size(), 15u);
  for (std::size_t i = 1; i < 15; ++i)
    EXPECT_EQ(d["scenarios"][i]["reason"],
              "not run: the session ended before this scenario started")
        << i;
}

}  // namespace
