# The scale the evaluator judges a scenario at, metres
# (idl/roadtest.idl: roadtest::msg::EvaluationRanges).
string preset        # "usv" | "ship"
float64 detect_m     # R_detect: encounters are judged from this range
float64 preferred_m  # R_pref: pass at least this far apart for full safety
float64 minimum_m    # R_min: the minimum acceptable range at CPA
float64 near_miss_m  # R_nm: a pass closer than this is a near miss
float64 collision_m  # R_col: a pass closer than this is a collision
float64 visibility_m # a contact beyond it is not in sight (Rule 19); 0 = not restricted
