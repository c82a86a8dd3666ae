# Vessel under test -> evaluator, ROS 2 topic /roadtest/contact_report
# (DDS rt/roadtest/contact_report). KEYED on the wire by (observer_id, contact_id).
# Also nested in Perception. idl/roadtest.idl: roadtest::msg::ContactReport.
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
