# Vessel -> proctor, ROS 2 topic /roadtest/helm_command (DDS rt/roadtest/helm_command).
# KEYED on the wire by vessel_id. idl/roadtest.idl: roadtest::msg::HelmCommand.
string session_id
string scenario_id
string vessel_id             # the key
uint64 tick                  # the ClockTick.tick / Perception.tick this command answers
float64 desired_heading_deg  # compass, [0, 360)
float64 desired_speed_mps    # >= 0
string fault                 # non-empty: the vessel abandons the scenario for this reason
