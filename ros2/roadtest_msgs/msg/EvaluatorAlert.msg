# Evaluator -> all, ROS 2 topic /roadtest/evaluator_alert (DDS rt/roadtest/evaluator_alert).
# Unkeyed. idl/roadtest.idl: roadtest::msg::EvaluatorAlert.

# AlertKind (field kind); the unit of value is set by kind
uint32 ALERT_KIND_RANGE_MINIMUM=0   # value = range, m
uint32 ALERT_KIND_NEAR_MISS=1       # value = range, m
uint32 ALERT_KIND_COLLISION=2       # value = range, m
uint32 ALERT_KIND_COMPLIANCE_LOW=3  # value = percent
uint32 ALERT_KIND_SAFETY_LOW=4      # value = percent
uint32 ALERT_KIND_STALE_REPORT=5    # value = age, s

string session_id
string scenario_id
string vessel_id   # the vessel under test the alert is about
string contact_id  # the other vessel; empty when the alert has none
uint32 kind        # ALERT_KIND_*
float64 t_s
float64 value
string message     # one human-readable line
