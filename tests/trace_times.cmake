# Helpers of the trace checks (check_trace_time, check_waveforms, check_mismatch).

# trace_times(FST PREFIX) sets PREFIX_first and PREFIX_last (the first and last timestamp
# of the trace, in ps) and PREFIX_count (how many timestamps it has), through fst2vcd
# (Debian's gtkwave package). Stops the test unless the trace's time unit is 1 ps.
function(trace_times fst prefix)
  # Only the timescale line (indented) and the timestamps: a trace's VCD text is tens of MB.
  execute_process(COMMAND fst2vcd ${fst} COMMAND grep -E "^#[0-9]+$|^[[:space:]]+[0-9]+[munpf]?s$"
                  OUTPUT_VARIABLE lines RESULT_VARIABLE rc TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fst2vcd could not read ${fst}")
  endif()
  if(NOT lines MATCHES "^[ \t]+1ps\n")
    message(FATAL_ERROR "${fst}: the time unit is not 1 ps")
  endif()
  string(REGEX MATCHALL "#[0-9]+" stamps "${lines}")
  list(LENGTH stamps count)
  if(count EQUAL 0)
    message(FATAL_ERROR "${fst} has no timestamps: nothing was traced")
  endif()
  list(GET stamps 0 first)
  list(GET stamps -1 last)
  string(SUBSTRING ${first} 1 -1 first)
  string(SUBSTRING ${last} 1 -1 last)
  set(${prefix}_first ${first} PARENT_SCOPE)
  set(${prefix}_last ${last} PARENT_SCOPE)
  set(${prefix}_count ${count} PARENT_SCOPE)
endfunction()

# ms_to_ps(TEXT VAR): a decimal number of ms (as report.json writes it) in whole ps,
# rounded up (CMake's math is integer only).
function(ms_to_ps text var)
  if(NOT text MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "'${text}' is not a plain decimal number of ms")
  endif()
  set(whole ${CMAKE_MATCH_1})
  set(frac "${CMAKE_MATCH_3}000000000")
  string(SUBSTRING ${frac} 0 9 frac)
  string(REGEX REPLACE "^0+([0-9])" "\\1" frac ${frac})  # not octal to math()
  math(EXPR ps "${whole} * 1000000000 + ${frac} + 1")
  set(${var} ${ps} PARENT_SCOPE)
endfunction()

# per_run_save(SAVE FST PRINTED VAR): a per-run GTKWave save file sepia-sim wrote exists,
# the run printed the gtkwave command that opens it, and it names FST as its dump file;
# sets VAR to its text.
function(per_run_save save fst printed var)
  if(NOT EXISTS ${save})
    message(FATAL_ERROR "no per-run save file ${save}")
  endif()
  string(FIND "${printed}" "    gtkwave ${save}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "sepia-sim did not print the command to open ${save}")
  endif()
  file(READ ${save} text)
  string(FIND "${text}" "\n[dumpfile] \"${fst}\"\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${save} does not name ${fst} as its dump file")
  endif()
  set(${var} "${text}" PARENT_SCOPE)
endfunction()
