# Initial kinematic state of a vessel (idl/roadtest.idl: roadtest::msg::Pose).
float64 x_m          # metres east of the local origin
float64 y_m          # metres north of the local origin
float64 heading_deg  # compass, [0, 360)
float64 speed_mps    # >= 0
