# The operator's designation of a feature, to vsr-servo on rt/vsrover/designation
# (transient-local: a restarted servo sees the latest; it checks the stamp and id).
uint8 FIXATE=0              # centre the feature in the left image and track it (head only)
uint8 APPROACH=1            # fixate and drive to within the stopping distance
uint8 CANCEL=2              # stop tracking; stop the base
std_msgs/Header header      # stamp: capture time of the left image clicked in
uint32 id                   # operator's designation number (increases)
uint8 action
float64 u                   # clicked pixel, left image, full resolution (column)
float64 v                   # (row)
float64 stopping_distance   # m; 0 keeps the servo's parameter
