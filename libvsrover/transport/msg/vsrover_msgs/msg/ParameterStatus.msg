# A process's answer to a parameter set, on rt/vsrover/<node>/parameter_status
# (transient-local). A refused set changes nothing.
std_msgs/Header header
uint32 revision             # revision of the set answered (0: the start-up parameters)
bool accepted
string message              # why the set was refused (field, value, allowed range); empty when accepted
string effective_yaml       # the parameters in force after this set
