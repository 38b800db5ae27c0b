# robot/: the interfaces between the controller and the hardware (camera pair, pan-tilt head,
# drive base, attitude, clock), implemented by sim/, transport/ and real-rover adapters.
vsr_add_layer(robot SOURCES src/state.cpp DEPENDS vsrover::core)
