# Proctor -> all, ROS 2 topic /roadtest/session_announce (DDS rt/roadtest/session_announce).
# Unkeyed. idl/roadtest.idl: roadtest::msg::SessionAnnounce.
# Enums travel as 32-bit unsigned integers (XCDR1), hence uint32 (uint8 would change the wire).

# SessionState (field state)
uint32 SESSION_STATE_INITIAL=0
uint32 SESSION_STATE_READY=1
uint32 SESSION_STATE_RUNNING=2
uint32 SESSION_STATE_FINISHED=3
# ClockMode (field clock_mode)
uint32 CLOCK_MODE_LOCK_STEP=0
uint32 CLOCK_MODE_REAL_TIME=1

string session_id
string scenario_id
uint32 scenario_index    # 0-based position of scenario_id in the session
uint32 scenario_count    # number of scenarios in the session, >= 1
uint32 state             # SESSION_STATE_*
uint32 clock_mode        # CLOCK_MODE_*
float64 tick_period_s    # simulated seconds per tick, > 0
float64 time_limit_s     # scenario ends at t_s >= time_limit_s, > 0
string suite_name
string suite_sha256      # SHA-256 (hex) of the suite file
string vessel_id         # the vessel under test (empty before it joined)
string[] intended_roles  # "contact_id=role"
string outcome           # FINISHED only: "completed" | "inconclusive"
string outcome_reason    # FINISHED only
int64 last_tick          # FINISHED only: last tick whose TruthFrame was published, -1 none
float64 visibility_m     # the scenario's visibility (Rule 19 beyond it); 0 = not restricted
float64 clock_rate       # real time: simulated s per wall-clock s (1 real time, 10 paced); 0 in lock-step
