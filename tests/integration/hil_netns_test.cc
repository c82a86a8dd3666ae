// Hardware-in-the-loop on one machine (issue 14, section 6): the proctor and
// the evaluator in one network namespace, the reference vessel in another,
// joined by a veth pair (10.77.0.1/24 <-> 10.77.0.2/24, addresses only
// inside the namespaces), over UDP with DDS Security on. The vessel's
// namespace has nothing but `lo` and its end of the veth, so every sample it
// exchanges crossed the link. Confirms:
//   * `roadtest run --network udp` hands ROADTEST_NETWORK (and the session,
//     domain and credentials) to a vessel command that starts it "remotely"
//     (`ip netns exec`, as `ssh` would), and the suite passes over multicast
//     discovery;
//   * with multicast switched off on the link, a vessel started on its own
//     with credentials from `roadtest ca issue` finds the proctor through
//     unicast peers (ROADTEST_PEERS / --peer), and the suite passes;
//   * with multicast off, a vessel finds the proctor through the Discovery
//     Server that `roadtest run --discovery-server-listen` hosts in the
//     proctor, and the suite passes. That one runs --insecure: Fast DDS 2.9
//     aborts when a Discovery Server meets DDS Security, so a secure run
//     with a discovery server is refused before it starts (dds.105).
// Needs root (CAP_NET_ADMIN) for `ip netns`; without it the test exits 77,
// which ctest reports as SKIPPED (SKIP_RETURN_CODE), never as passed.
// Namespaces are named rthil<pid>a/b; they are removed at the end, on a
// failed assertion, on SIGINT/SIGTERM, and (if a run was killed) by the
// next run, which deletes those of dead processes.
#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "road_test_helpers.h"

namespace {

using namespace roadtest_it;

const std::string kPid = std::to_string(::getpid());
const std::string kNsProctor = "rthil" + kPid + "a";
const std::string kNsVessel = "rthil" + kPid + "b";
const std::string kProctorIp = "10.77.0.1";
const std::string kVesselIp = "10.77.0.2";

int Quiet(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

void DeleteNamespaces() {
  // Deleting a namespace removes the veth end inside it, and so the pair.
  Quiet("ip netns del " + kNsProctor);
  Quiet("ip netns del " + kNsVessel);
}

void OnSignal(int sig) {
  DeleteNamespaces();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Namespaces left by a test process that no longer exists (killed by a
// timeout before it could clean up).
void DeleteStaleNamespaces() {
  const Result list = Sh("ip netns list");
  std::istringstream lines(list.output);
  for (std::string line; std::getline(lines, line);) {
    const std::string name = line.substr(0, line.find(' '));
    if (name.rfind("rthil", 0) != 0 || name.size() < 7) continue;
    const std::string pid = name.substr(5, name.size() - 6);
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.empty()) continue;
    if (::kill(std::stoi(pid), 0) != 0 && errno == ESRCH) Quiet("ip netns del " + name);
  }
}

// Creates the two namespaces and the link; false (with the reason) when
// this machine does not allow it.
bool MakeNamespaces(std::string* why) {
  const std::string va = "rh" + kPid + "a", vb = "rh" + kPid + "b";
  const std::string steps[] = {
      "ip netns add " + kNsProctor,
      "ip netns add " + kNsVessel,
      // Made inside the namespaces: the pair never appears in the host's.
      "ip -n " + kNsProctor + " link add " + va + " type veth peer name " + vb + " netns " +
          kNsVessel,
      "ip -n " + kNsProctor + " addr add " + kProctorIp + "/24 dev " + va,
      "ip -n " + kNsVessel + " addr add " + kVesselIp + "/24 dev " + vb,
      "ip -n " + kNsProctor + " link set lo up",
      "ip -n " + kNsVessel + " link set lo up",
      "ip -n " + kNsProctor + " link set " + va + " up",
      "ip -n " + kNsVessel + " link set " + vb + " up",
      // Multicast discovery (SPDP to 239.255.0.1) leaves through the link.
      "ip -n " + kNsProctor + " route add 224.0.0.0/4 dev " + va,
      "ip -n " + kNsVessel + " route add 224.0.0.0/4 dev " + vb,
  };
  for (const std::string& s : steps) {
    const Result r = Sh(s);
    if (r.exit_code != 0) {
      *why = "`" + s + "` failed: " + r.output;
      DeleteNamespaces();
      return false;
    }
  }
  return true;
}

// Switches multicast off on both ends of the link: discovery must then go
// through the Discovery Server.
void NoMulticast() {
  for (const auto& [ns, dev] :
       {std::pair{kNsProctor, "rh" + kPid + "a"}, std::pair{kNsVessel, "rh" + kPid + "b"}}) {
    Quiet("ip -n " + ns + " route del 224.0.0.0/4");  // gone already after the first call
    ASSERT_EQ(Quiet("ip -n " + ns + " link set " + dev + " multicast off"), 0);
    EXPECT_EQ(Sh("ip -n " + ns + " link show " + dev).output.find("MULTICAST"), std::string::npos);
  }
}

std::string InNs(const std::string& ns, const std::string& cmd) {
  return "ip netns exec " + ns + " " + cmd;
}

// Two scenarios (head-on, crossing give-way), judged under the development
// profile with coverage of those two roles only, so a good vessel PASSes.
std::string Suite() {
  return Src("tests/data/integration/two-scenarios.json") + " --profile " +
         Src("tests/data/integration/two-roles-profile.json");
}

// The dossier of a passing run of two-scenarios.json by vessel `vessel_id`.
void ExpectPassingDossier(const std::string& out, const std::string& vessel_id, bool secure) {
  const json d = ReadJson(out + "/dossier.json");
  EXPECT_EQ(Category(d, "V")["verdict"], "PASS");
  EXPECT_EQ(Category(d, "XI")["verdict"], "PASS");
  EXPECT_EQ(d["conditions"]["dds_security"], secure);
  EXPECT_EQ(d["vessel"]["vessel_id"], vessel_id);
  ASSERT_EQ(d["scenarios"].size(), 2u);
  for (const auto& s : d["scenarios"]) {
    SCOPED_TRACE(s["id"].get<std::string>());
    EXPECT_EQ(s["status"], "COMPLETED");
    ASSERT_EQ(s["encounters"].size(), 1u);
    EXPECT_EQ(s["encounters"][0]["rule"], s["intended_role"]);
  }
}

TEST(Hil, SecureUdpAcrossTwoNamespacesWithMulticastDiscovery) {
  const std::string out = OutDir("hil-udp");
  // The vessel command runs in the other namespace: it sees ROADTEST_NETWORK=udp
  // from run (no --network of its own), as a vessel reached by ssh would.
  const std::string vessel =
      InNs(kNsVessel, Bin() + "/roadtest-reference-vessel --vessel-id hil-udp");
  const Result r = Sh(InNs(kNsProctor, Bin() + "/roadtest run --suite " + Suite() +
                                           " --network udp --vessel '" + vessel + "' --out " + out +
                                           " --join-timeout-s 20 --tick-timeout-s 3"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ExpectPassingDossier(out, "hil-udp", /*secure=*/true);
  const Result v = Sh("cat " + out + "/vessel.log");
  EXPECT_NE(v.output.find("(udp)"), std::string::npos) << v.output;  // it took ROADTEST_NETWORK
}

// The vessel host, started on its own (as on another computer): configured
// by the environment only, in the vessel's namespace, in the background.
// Returns the file holding its pid; its console goes to `log`.
std::string StartVessel(const std::string& env, const std::string& vessel_id,
                        const std::string& log) {
  roadtest_test::Scratch(log);
  std::string pid_file = roadtest_test::Scratch(log + ".pid");
  const int rc = std::system(
      (InNs(kNsVessel, "env " + env + " " + Bin() + "/roadtest-reference-vessel --vessel-id " +
                           vessel_id + " --join-timeout 60") +
       " > " + log + " 2>&1 & echo $! > " + pid_file)
          .c_str());
  EXPECT_EQ(rc, 0);
  return pid_file;
}

// Waits up to 10 s for the vessel to exit (it ends with the session); true
// when it did, otherwise it is killed.
bool VesselExited(const std::string& pid_file) {
  return Sh("p=$(cat " + pid_file +
            "); for i in $(seq 100); do kill -0 $p 2>/dev/null || exit 0; sleep 0.1; done; kill "
            "$p; exit 1")
             .exit_code == 0;
}

// The proctor host's `roadtest run` for a vessel started on its own
// (`--vessel true`: nothing to start; the proctor waits for its Join).
Result RunForRemoteVessel(const std::string& session, const std::string& domain,
                          const std::string& out, const std::string& options) {
  return Sh(InNs(kNsProctor, Bin() + "/roadtest run --suite " + Suite() + " --session " + session +
                                 " --domain " + domain + " --network udp " + options +
                                 " --vessel true --out " + out +
                                 " --join-timeout-s 30 --tick-timeout-s 3"));
}

TEST(Hil, SecureUnicastPeersWithoutMulticastAndAVesselStartedOnItsOwn) {
  NoMulticast();
  const std::string out = OutDir("hil-peers");
  const std::string creds = OutDir("hil-peers-creds");
  const std::string session = "hil-peers-" + kPid;
  const std::string domain = std::to_string(1 + ::getpid() % 100);
  // The certifier issues the session's credentials ahead of the run; the
  // vessel's folder is what would be copied to the vessel's computer.
  Sh(Bin() + "/roadtest ca init");  // exit 2 when the CA exists: fine
  const Result issue = Sh(Bin() + "/roadtest ca issue --session " + session + " --out " + creds);
  ASSERT_EQ(issue.exit_code, 0) << issue.output;
  const std::string vlog = out + "-vessel.log";
  const std::string pid_file = StartVessel(
      "ROADTEST_NETWORK=udp ROADTEST_PEERS=" + kProctorIp + " ROADTEST_SESSION=" + session +
          " ROADTEST_DOMAIN=" + domain + " ROADTEST_SECURITY=" + creds + "/vessel",
      "hil-peers", vlog);
  const Result r = RunForRemoteVessel(session, domain, out, "--peer " + kVesselIp);
  EXPECT_TRUE(VesselExited(pid_file)) << "the vessel did not finish with the session";
  const Result v = Sh("cat " + vlog);
  EXPECT_EQ(r.exit_code, 0) << r.output << "\nvessel:\n" << v.output;
  EXPECT_NE(v.output.find("(udp, peers " + kProctorIp + ")"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("session finished"), std::string::npos) << v.output;
  ExpectPassingDossier(out, "hil-peers", /*secure=*/true);
}

TEST(Hil, DiscoveryServerInTheProctorWithoutMulticastInsecure) {
  NoMulticast();
  const std::string out = OutDir("hil-ds");
  const std::string session = "hil-ds-" + kPid;
  const std::string domain = std::to_string(1 + ::getpid() % 100);
  const std::string server = kProctorIp + ":11811";
  const std::string vlog = out + "-vessel.log";
  const std::string pid_file =
      StartVessel("ROADTEST_NETWORK=udp ROADTEST_DISCOVERY_SERVER=" + server +
                      " ROADTEST_SESSION=" + session + " ROADTEST_DOMAIN=" + domain,
                  "hil-ds", vlog);
  const Result r =
      RunForRemoteVessel(session, domain, out, "--insecure --discovery-server-listen " + server);
  EXPECT_TRUE(VesselExited(pid_file)) << "the vessel did not finish with the session";
  const Result v = Sh("cat " + vlog);
  EXPECT_EQ(r.exit_code, 0) << r.output << "\nvessel:\n" << v.output;
  EXPECT_NE(v.output.find("(udp, discovery server " + server + ")"), std::string::npos) << v.output;
  ExpectPassingDossier(out, "hil-ds", /*secure=*/false);
  // With security the same run is refused before anything starts (dds.105).
  const Result secure = RunForRemoteVessel(session + "-s", domain, OutDir("hil-ds-secure"),
                                           "--discovery-server-listen " + server);
  EXPECT_EQ(secure.exit_code, 2) << secure.output;
  EXPECT_NE(secure.output.find("[roadtest.dds.105] serving discovery on " + server +
                               ": Fast DDS 2.9 cannot combine a Discovery Server with DDS "
                               "Security"),
            std::string::npos)
      << secure.output;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::geteuid() != 0 || Quiet("ip -V") != 0) {
    std::printf(
        "SKIPPED: hil_netns_test needs root (CAP_NET_ADMIN) and iproute2 for "
        "`ip netns`; this process has euid %d\n",
        static_cast<int>(::geteuid()));
    return 77;
  }
  DeleteStaleNamespaces();
  std::string why;
  if (!MakeNamespaces(&why)) {
    std::printf("SKIPPED: hil_netns_test cannot build its network namespaces here: %s\n",
                why.c_str());
    return 77;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const int rc = RUN_ALL_TESTS();
  DeleteNamespaces();
  return rc;
}
