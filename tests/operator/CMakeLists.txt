# The operator console; its unit tests (the link's delay lines, the view of the rover,
# the commands over DDS, the scripted operator's table) are in libvsrover/console, the on-board
# command sequences' parsing in libvsrover/control, their execution by the servo node on the
# simulated rover in libvsrover/simrover. operator.browser: the console in a real headless
# Chromium through chromedriver (Debian's chromium and chromium-driver, node for the WebDriver
# client), against the simulated rover that vsr-operator --launch starts; the test starts
# everything itself on 127.0.0.1 and ends it by pid (multiprocess).

find_program(VSR_NODE node)
if(NOT VSR_NODE)
  set(VSR_NODE node)  # the test then fails, saying node is missing
endif()
add_test(NAME operator.browser
  COMMAND ${VSR_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/console_test.mjs
          --operator $<TARGET_FILE:vsr-operator>
          --scenario ${PROJECT_SOURCE_DIR}/data/scenarios/operator_short.yaml)
set_tests_properties(operator.browser PROPERTIES LABELS multiprocess TIMEOUT 600 COST 100)
add_test(NAME operator.browser_delayed
  COMMAND ${VSR_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/console_test.mjs
          --operator $<TARGET_FILE:vsr-operator>
          --scenario ${PROJECT_SOURCE_DIR}/data/scenarios/operator_short.yaml --delay 20)
# The delayed runs spend most of their time waiting out the delay in simulated time (label slow:
# they start first).
set_tests_properties(operator.browser_delayed PROPERTIES LABELS "multiprocess;slow" TIMEOUT 900
  COST 150)

# The scripted operator of a delayed run (the Table 1 mode, short): one sequence uploaded through
# a 15 s delay each way; --check: the rover arrived and all three panorama frames came down.
add_test(NAME operator.sequence_delayed
  COMMAND vsr-operator --launch ${PROJECT_SOURCE_DIR}/data/scenarios/operator_short.yaml
          --launch-out ${CMAKE_CURRENT_BINARY_DIR}/sequence_delayed/rover --delay 15
          --script sequence --check --pan-deg -40 0 40 --row-every 10 --isolate
          --out ${CMAKE_CURRENT_BINARY_DIR}/sequence_delayed)
set_tests_properties(operator.sequence_delayed PROPERTIES LABELS "multiprocess;slow" TIMEOUT 600
  COST 100)
