# Evaluator -> all, ROS 2 topic /roadtest/encounter_result (DDS rt/roadtest/encounter_result).
# Unkeyed. idl/roadtest.idl: roadtest::msg::EncounterResult.
string session_id
string scenario_id
string vessel_id
string contact_id
string rule             # COLREGS rule applied, e.g. "15", "18(a)(iii)"; empty for none
float64 t_cpa_s         # simulated time of the actual CPA
float64 r_cpa_m         # range at the actual CPA, >= 0
float64 safety_pct      # [0, 100]
float64 compliance_pct  # [0, 100]
string summary
