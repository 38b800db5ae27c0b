# Status and limits of the pan-tilt head, published by vsr-pantilt on rt/head/status
# (transient-local: a late joiner gets the latest at once). The angles themselves are in
# sensor_msgs/JointState on rt/head/joint_states. Units: rad, rad/s, s.
uint8 MODE_HOLD=0           # holding position (no command yet, or rate commands stopped)
uint8 MODE_POSITION=1       # moving to / holding commanded angles
uint8 MODE_RATE=2           # moving at commanded rates
std_msgs/Header header
uint8 mode
float64 target_pan          # angles being moved to (MODE_POSITION)
float64 target_tilt
float64 pan_rate_command    # rates in force (MODE_RATE)
float64 tilt_rate_command
float64 pan_min             # limits in force
float64 pan_max
float64 tilt_min
float64 tilt_max
float64 max_rate
float64 rate_timeout        # rate commands older than this stop the head (it holds position)
uint32 commands_accepted
uint32 commands_rejected
uint32 commands_dropped
string last_rejection
