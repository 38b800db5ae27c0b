# Ground truth of the simulated world, from vsr-world on rt/sim/truth (for tests and
# evaluation; never used by the controller). Units: m, rad, s, px.
std_msgs/Header header      # stamp: simulated time
float64 x                   # body origin in the world
float64 y
float64 z
float64 yaw
float64 pitch
float64 roll
float64 pan                 # actual head angles
float64 tilt
float64 v                   # actual base motion
float64 w
float64 odometer
float64 range               # from the midpoint of the optical centres to the designated point
float64 ground_distance     # horizontal, from the body origin to the designated point
bool target_in_image        # the designated point projects into the left image
float64 target_u            # its pixel in the left image
float64 target_v
uint64 frame                # index of the last rendered stereo pair
