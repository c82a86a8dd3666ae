// A complete vessel under test: joins a road-test session and holds the
// course and speed it starts with. Usage: hold_course [SESSION [VESSEL_ID]];
// without SESSION the SDK takes ROADTEST_SESSION, as `roadtest run` sets it,
// so `roadtest run --vessel ./hold_course` needs no arguments.
#include <iostream>
#include <memory>
#include <optional>

#include <roadtest/vessel_sdk.h>

namespace sdk = roadtest::vessel_sdk;

class HoldCourse : public sdk::Handler {
 public:
  void OnAssignment(const sdk::Assignment& a) override { start_ = a.start; }
  std::optional<sdk::HelmOrder> OnTick(const sdk::TickInput&) override {
    return sdk::HelmOrder{start_.heading_deg, start_.speed_mps};
  }

 private:
  sdk::Pose start_;
};

int main(int argc, char** argv) {
  sdk::VesselIdentity id;              // who we are; units and rules in roadtest/vessel_sdk.h
  if (argc > 1) id.session = argv[1];  // else ROADTEST_SESSION
  id.vessel_id = argc > 2 ? argv[2] : "hold-course";
  id.vendor = "example";
  id.length_m = 4.0;
  id.max_speed_mps = 5.0;
  id.max_turn_rate_dps = 15.0;
  std::unique_ptr<sdk::VesselClient> client;
  sdk::Status st = sdk::VesselClient::Create(id, {}, &client);  // loopback, ROADTEST_DOMAIN
  HoldCourse vessel;
  if (st.ok()) st = client->Run(vessel);  // until the session's last scenario finishes
  if (!st.ok()) std::cerr << st.ToString() << "\n";
  return st.ok() ? 0 : 1;
}
