# A parameter set for one vsrover process, on rt/vsrover/<node>/parameters
# (transient-local: a process that starts or restarts gets the latest set).
std_msgs/Header header
uint32 revision             # increases with each new set; the answer carries it
string yaml                 # YAML mapping onto the node's options; unknown keys are errors
