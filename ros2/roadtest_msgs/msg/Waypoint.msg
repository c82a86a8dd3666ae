# A point of a mission route (idl/roadtest.idl: roadtest::msg::Waypoint).
float64 x_m  # metres east of the scenario's local origin
float64 y_m  # metres north of the scenario's local origin
