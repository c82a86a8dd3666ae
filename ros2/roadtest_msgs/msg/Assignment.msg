# Proctor -> vessel, ROS 2 topic /roadtest/assignment (DDS rt/roadtest/assignment).
# KEYED on the wire by vessel_id. idl/roadtest.idl: roadtest::msg::Assignment.

# TruthMode (field truth_mode)
uint32 TRUTH_MODE_PROCTOR_SIMULATED=0
uint32 TRUTH_MODE_SELF_REPORTED=1

string session_id
string scenario_id
string vessel_id             # the key
Pose start_pose
Route mission
uint32 truth_mode            # TRUTH_MODE_*
EvaluationRanges evaluation  # how the vessel is judged in this scenario
bool has_origin              # the scenario's local frame lies on the earth (a traffic situation)
float64 origin_lat_deg       # has_origin: WGS84 latitude of x_m = y_m = 0 (the tangent plane's point)
float64 origin_lon_deg       # has_origin: WGS84 longitude of it
