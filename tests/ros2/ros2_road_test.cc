// The road test end to end with a vessel under test that speaks only the ROS 2
// wire types (ros2/interop/ros2_wire_vessel.cc, started through
// ros2/interop/ros2-node-env as a ROS 2 node would be configured: Fast DDS XML
// profile for the session partition, ROS_DOMAIN_ID, an SROS2 enclave made of
// the road test's vessel credentials, and rmw_fastrtps's ros_discovery_info
// endpoints). `roadtest run` runs the proctor and the
// evaluator with DDS Security on (the default); both lock-step scenarios
// (head-on, crossing give-way) must complete and category V must pass.
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/road_test_helpers.h"

namespace {

using namespace roadtest_it;  // NOLINT(google-build-using-namespace): test helpers

TEST(Ros2RoadTest, TheRos2WireVesselPassesWithSros2) {
  const std::string out = OutDir("ros2-wire");
  const std::string vessel =
      Src("ros2/interop/ros2-node-env") + " " + Bin() + "/roadtest-ros2-wire-vessel";
  const Result r =
      Sh(Bin() + "/roadtest run --suite " + Src("tests/data/ros2/ros2-wire.json") + " --vessel '" +
         vessel + "' --out " + out + " --profile " + Src("tests/data/ros2/ros2-wire-profile.json") +
         " --join-timeout-s 20 --tick-timeout-s 3");
  const json d = ReadJson(out + "/dossier.json");
  std::ifstream log(out + "/vessel.log");
  const std::string vessel_log((std::istreambuf_iterator<char>(log)),
                               std::istreambuf_iterator<char>());
  ASSERT_EQ(r.exit_code, 0) << r.output << "\nvessel.log:\n" << vessel_log.substr(0, 4000);
  EXPECT_EQ(Category(d, "V")["verdict"], "PASS") << Category(d, "V").dump(1);
  EXPECT_EQ(d["vessel"]["vendor"], "roadtest ros2 interop");
  ASSERT_EQ(d["scenarios"].size(), 2u);
  for (const auto& s : d["scenarios"]) {
    SCOPED_TRACE(s["id"].get<std::string>());
    EXPECT_EQ(s["status"], "COMPLETED");
    ASSERT_EQ(s["encounters"].size(), 1u);
    const json& e = s["encounters"][0];
    EXPECT_EQ(e["rule"], s["intended_role"]);
    EXPECT_GE(e["course_change_deg"].get<double>(), 30.0);  // the one readily apparent turn
  }
  // It really ran as a secured ROS 2 node: SROS2 enclave, session partition.
  EXPECT_NE(vessel_log.find("SROS2: enclave"), std::string::npos) << vessel_log.substr(0, 2000);
  EXPECT_NE(vessel_log.find("partition roadtest/"), std::string::npos)
      << vessel_log.substr(0, 2000);
}

}  // namespace
