# Runs one command-line program and checks its exit status and output.
#   cmake -DCOMMAND="prog|arg|..." -DEXPECT_RC=<n> [-DEXPECT_STDOUT=<regex>] [-DEXPECT_STDERR=<regex>]
#         [-DEXPECT_FILE=<path>] [-DHALF_OF="source|copy"] -P run_cli.cmake
# HALF_OF: first writes the first half of source's bytes to copy (CMake cannot write binary
# bytes itself, so head(1) does).
if(DEFINED HALF_OF)
  string(REPLACE "|" ";" half "${HALF_OF}")
  list(GET half 0 source)
  list(GET half 1 copy)
  file(SIZE "${source}" bytes)
  math(EXPR bytes "${bytes} / 2")
  execute_process(COMMAND head -c ${bytes} "${source}" OUTPUT_FILE "${copy}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot write the first ${bytes} bytes of ${source} to ${copy}")
  endif()
endif()
if(DEFINED EXPECT_FILE)
  file(REMOVE "${EXPECT_FILE}")
endif()
string(REPLACE "|" ";" argv "${COMMAND}")
execute_process(COMMAND ${argv} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit status ${rc}, expected ${EXPECT_RC}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(DEFINED EXPECT_FILE AND NOT EXISTS "${EXPECT_FILE}")
  message(FATAL_ERROR "expected output file ${EXPECT_FILE} was not written")
endif()
