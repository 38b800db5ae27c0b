# What the vision-based controller is doing, from vsr-servo on rt/vsrover/servo/status.
std_msgs/Header header
uint32 designation_id       # designation being served (0: none)
string state                # supervisor state (idle, fixating, approaching, searching, arrived, stopped)
bool tracking               # the feature was found in the last frame
float64 u                   # feature in the left image (px)
float64 v
float64 score               # correlation score of the last match (0..1)
float64 range               # range to the feature (m; 0: unknown)
float64 range_sigma         # its standard deviation (m)
float64 pan                 # head angles of the last frame (rad)
float64 tilt
float64 v_command           # last base command (m/s, rad/s)
float64 w_command
uint32 parameters_revision  # revision of the parameter set in force
string message              # last notable event (loss, arrival, refused input)
