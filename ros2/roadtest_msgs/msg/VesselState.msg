# Ground truth of one vessel at one tick, ROS 2 topic /roadtest/vessel_state
# (DDS rt/roadtest/vessel_state). KEYED on the wire by vessel_id.
# Also nested in Perception and TruthFrame. idl/roadtest.idl: roadtest::msg::VesselState.
# VesselKind (field kind): what the vessel is for COLREGS Rule 18
uint32 VESSEL_KIND_POWER_DRIVEN=0
uint32 VESSEL_KIND_SAILING=1
uint32 VESSEL_KIND_FISHING=2
uint32 VESSEL_KIND_RESTRICTED_MANEUVERABILITY=3
uint32 VESSEL_KIND_NOT_UNDER_COMMAND=4
uint32 VESSEL_KIND_CONSTRAINED_BY_DRAUGHT=5

string session_id
string scenario_id
string vessel_id     # the key
uint64 tick
float64 t_s
float64 x_m
float64 y_m
float64 heading_deg  # compass heading (bow direction), [0, 360)
float64 speed_mps    # speed through the water, >= 0
float64 cog_deg      # course over ground, compass, [0, 360)
float64 sog_mps      # speed over ground, >= 0
string vessel_type
float64 length_m
uint32 kind          # VESSEL_KIND_*
uint32 nav_status    # AIS navigational status 0-15 (15 = undefined)
