# Runs CMD (a ;-list: verilator or yosys on rtl/ with one parameter overridden); passes if
# it exits non-zero and its output carries the parameter check's message, REGEX. With
# GOOD=1 it must instead exit 0 (the same command with a legal value: the check is not
# simply always on).
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
set(all "${out}${err}")
if(GOOD)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a legal parameter was rejected (exit ${rc}):\n${all}")
  endif()
  message(STATUS "accepted as expected")
  return()
endif()
if(rc EQUAL 0)
  message(FATAL_ERROR "a bad parameter was accepted (exit 0); expected \"${REGEX}\":\n${all}")
endif()
if(NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "exit ${rc}, but the output does not carry \"${REGEX}\":\n${all}")
endif()
string(REGEX MATCH "[^\n]*${REGEX}[^\n]*" line "${all}")
message(STATUS "rejected as expected: ${line}")
