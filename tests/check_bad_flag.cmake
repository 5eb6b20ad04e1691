# Runs SIM with ARGS (a ;-list); passes if it exits non-zero with exactly one stderr line
# that matches REGEX and starts with "sepia-sim: error:". MKDIR, if set, is a directory
# made first (e.g. where the run must write a file, so that the write fails).
if(MKDIR)
  file(MAKE_DIRECTORY ${MKDIR})
endif()
execute_process(COMMAND ${SIM} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 30)
if(rc EQUAL 0)
  message(FATAL_ERROR "sepia-sim ${ARGS} exited 0; expected an error")
endif()
string(STRIP "${err}" err)
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines n)
if(NOT n EQUAL 0)
  message(FATAL_ERROR "expected one stderr line, got:\n${err}")
endif()
if(NOT err MATCHES "^sepia-sim: error: " OR NOT err MATCHES "${REGEX}")
  message(FATAL_ERROR "stderr does not name the problem (${REGEX}):\n${err}")
endif()
message(STATUS "rejected as expected: ${err}")
