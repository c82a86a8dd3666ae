# Vessel -> proctor, ROS 2 topic /roadtest/join (DDS rt/roadtest/join).
# KEYED on the wire by vessel_id, which a .msg cannot say: see docs/dds.md, "ROS 2 interop".
# idl/roadtest.idl: roadtest::msg::Join.

# ControlMode (field control_mode)
uint32 CONTROL_MODE_HELM_COMMANDS=0
uint32 CONTROL_MODE_SELF_REPORTED=1

string session_id
string vessel_id          # the key
string vendor
string vessel_name
string software_version
string vessel_type        # e.g. "usv", "cargo"
float64 length_m          # overall length, > 0
float64 max_speed_mps     # > 0
float64 max_turn_rate_dps # deg/s, > 0
uint32 control_mode       # CONTROL_MODE_*
