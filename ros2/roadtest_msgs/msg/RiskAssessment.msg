# Vessel under test -> proctor, ROS 2 topic /roadtest/risk_assessment
# (DDS rt/roadtest/risk_assessment). KEYED on the wire by (observer_id, contact_id).
# Also nested in TruthFrame. idl/roadtest.idl: roadtest::msg::RiskAssessment.
# AssessedRole (field role): the role the vessel takes toward the contact (Rule 7)
uint32 ASSESSED_ROLE_NONE=0
uint32 ASSESSED_ROLE_GIVE_WAY=1
uint32 ASSESSED_ROLE_STAND_ON=2
uint32 ASSESSED_ROLE_HEAD_ON=3
uint32 ASSESSED_ROLE_RESTRICTED_VISIBILITY=4

string session_id
string scenario_id
string observer_id        # key, with contact_id: the vessel under test
string contact_id         # key: the contact assessed
uint64 tick               # vessel: the Perception.tick it answers; proctor: the tick credited
float64 t_s               # set by the proctor: simulated time of the credited tick
bool risk_of_collision    # the vessel deems a risk of collision to exist (Rule 7(a))
uint32 role               # ASSESSED_ROLE_*: the role it takes; NONE when no risk
