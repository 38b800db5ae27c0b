# State of the skid-steer base, published by vsr-drive on rt/drive/state every
# state period and at once after each accepted command. Units: m, rad, s.
std_msgs/Header header      # stamp: when the base state was read (robot clock)
float64 v                   # forward speed being executed (m/s)
float64 w                   # turn rate being executed (rad/s, positive to the left)
float64 commanded_v         # command in force (m/s); 0 while stopped
float64 commanded_w         # command in force (rad/s); 0 while stopped
bool stopped                # not moving and not accepting motion until a fresh command
string stop_reason          # why it stopped (watchdog, writer gone, rejected, zero command); empty while moving
float64 odometer            # distance driven (m)
float64 command_latency     # last accepted command: its source timestamp to its application (s)
uint32 commands_accepted    # counters since the drive started
uint32 commands_rejected    # malformed or out of range (never applied)
uint32 commands_dropped     # duplicates and late samples (never applied)
string last_rejection       # why the last command or parameter set was refused
float64 max_speed           # limits in force: |v| (m/s)
float64 max_turn_rate       # |w| (rad/s)
float64 command_timeout     # watchdog: the base stops when no valid command came for this long (s)
