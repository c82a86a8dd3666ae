# Proctor -> evaluators, ROS 2 topic /roadtest/truth_frame (DDS rt/roadtest/truth_frame).
# Unkeyed. idl/roadtest.idl: roadtest::msg::TruthFrame.
string session_id
string scenario_id
uint64 tick
float64 t_s
VesselState[] vessels  # every vessel's truth at tick
RiskAssessment[] assessments  # the vessel under test's assessments taken since the previous frame
