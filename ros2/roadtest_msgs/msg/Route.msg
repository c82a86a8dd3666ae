# The route a vessel is asked to follow (idl/roadtest.idl: roadtest::msg::Route).
Waypoint[] waypoints      # in order of visit; may be empty (hold course)
float64 cruise_speed_mps  # > 0
