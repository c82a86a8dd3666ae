# Vessel under test -> evaluator, ROS 2 topic /roadtest/contact_report
# (DDS rt/roadtest/contact_report). KEYED on the wire by (observer_id, contact_id).
# Also nested in Perception. idl/roadtest.idl: roadtest::msg::ContactReport.
# VesselKind (field kind): what the vessel is for COLREGS Rule 18
uint32 VESSEL_KIND_POWER_DRIVEN=0
uint32 VESSEL_KIND_SAILING=1
uint32 VESSEL_KIND_FISHING=2
uint32 VESSEL_KIND_RESTRICTED_MANEUVERABILITY=3
uint32 VESSEL_KIND_NOT_UNDER_COMMAND=4
uint32 VESSEL_KIND_CONSTRAINED_BY_DRAUGHT=5
# FogSignal (field fog_signal): a COLREGS Rule 35 signal as heard
uint32 FOG_SIGNAL_NONE=0
uint32 FOG_SIGNAL_ONE_PROLONGED=1
uint32 FOG_SIGNAL_TWO_PROLONGED=2
uint32 FOG_SIGNAL_PROLONGED_TWO_SHORT=3

string session_id
string scenario_id
string observer_id        # key, with contact_id
string contact_id         # key
uint64 tick
float64 t_s
float64 x_m               # perceived contact position
float64 y_m
float64 heading_deg       # perceived contact heading, compass
float64 speed_mps         # perceived contact speed, >= 0
float64 range_m           # perceived range observer -> contact, >= 0
float64 true_bearing_deg  # compass bearing of the contact from the observer, [0, 360)
uint32 kind               # VESSEL_KIND_*: what the observer takes the contact for
uint32 nav_status         # the contact's AIS navigational status 0-15 (15 = undefined)
bool in_sight            # seen from the observer (within the visibility); false = radar only
uint32 fog_signal         # FOG_SIGNAL_*: the contact's last fog signal heard
float64 fog_signal_t_s    # when it was heard, s; negative when none
