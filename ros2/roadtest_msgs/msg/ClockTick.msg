# Proctor -> all, ROS 2 topic /roadtest/clock_tick (DDS rt/roadtest/clock_tick).
# Unkeyed. idl/roadtest.idl: roadtest::msg::ClockTick.
string session_id
string scenario_id
uint64 tick  # 0, 1, 2, ... within the scenario
float64 t_s  # simulated time of this tick, = tick * tick_period_s
