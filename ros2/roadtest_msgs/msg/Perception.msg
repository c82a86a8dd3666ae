# Proctor -> vessel under test, ROS 2 topic /roadtest/perception (DDS rt/roadtest/perception).
# KEYED on the wire by observer_id. Lock-step: answer this sample's tick with a HelmCommand.
# idl/roadtest.idl: roadtest::msg::Perception.
string session_id
string scenario_id
string observer_id          # the key: the vessel under test
uint64 tick
float64 t_s
VesselState own             # its own state
ContactReport[] contacts    # what it perceives (within R_detect, seeded noise)
