# A trace carries simulated time and only the frames --trace-frames names. Two 3-frame runs
# trace board 1: one frame 1 alone, one every frame. At 30 Hz frame f's tick is f / 30 s,
# 33333333333 ps for frame 1 and 66666666667 ps for frame 2, in the trace's 1 ps units.
include(${CMAKE_CURRENT_LIST_DIR}/trace_times.cmake)
file(REMOVE_RECURSE ${OUT})
foreach(run one all)
  set(frames "")
  if(run STREQUAL "one")
    set(frames --trace-frames 1:1)
  endif()
  execute_process(COMMAND ${SIM} --nodes 2 --frames 3 --no-reference --quiet --out ${OUT}/${run}
                          --trace ${OUT}/${run}/board.fst --trace-boards 1 ${frames}
                  RESULT_VARIABLE rc OUTPUT_QUIET TIMEOUT 300)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sepia-sim (${run}) exited ${rc}")
  endif()
  trace_times(${OUT}/${run}/board.fst ${run})
  message(STATUS "${run}: ${${run}_count} timestamps, ${${run}_first} to ${${run}_last} ps")
endforeach()
set(tick1 33333333333)
set(tick2 66666666667)
set(period 15152)  # one 66 MHz clock, ps

# Frame 1 alone: its first cycle comes at its tick, after the host's CSR write (0.5 us)...
if(one_first LESS tick1)
  message(FATAL_ERROR "frame 1 alone traced, yet the trace starts at ${one_first} ps, before "
                      "frame 1's tick (${tick1} ps)")
endif()
math(EXPR late "${one_first} - ${tick1}")
if(late GREATER 10000000)
  message(FATAL_ERROR "frame 1's first traced cycle is ${late} ps after its tick (over 10 us)")
endif()
# ...and its last before the display holds the whole frame (report.json's latency).
file(READ ${OUT}/one/report.json report)
string(JSON latency1 GET "${report}" frame_latency_ms 1)
ms_to_ps(${latency1} latency1_ps)
math(EXPR frame1_end "${tick1} + ${latency1_ps}")
if(one_last GREATER frame1_end)
  message(FATAL_ERROR "frame 1 alone traced, yet the trace goes on to ${one_last} ps, after "
                      "frame 1 ended (${frame1_end} ps: a later frame was traced)")
endif()
# Gated stretches are gaps: two timestamps a cycle, yet the trace spans far more time than
# the cycles it holds (measured: about 7 times).
math(EXPR span "${one_last} - ${one_first}")
math(EXPR clocked "${one_count} / 2 * ${period}")
math(EXPR twice "${clocked} * 2")
if(span LESS twice)
  message(FATAL_ERROR "frame 1's trace spans ${span} ps for ${clocked} ps of cycles: "
                      "no gaps where the clock is gated")
endif()

# Every frame: frame 0 is in it (before frame 1's tick), and frame 2 (after its tick).
if(NOT all_first LESS tick1 OR all_last LESS tick2)
  message(FATAL_ERROR "every frame traced, yet the trace runs only from ${all_first} to "
                      "${all_last} ps")
endif()
# One frame of three makes a much smaller file (measured: about a third).
file(SIZE ${OUT}/one/board.fst one_size)
file(SIZE ${OUT}/all/board.fst all_size)
math(EXPR half "${all_size} / 2")
if(NOT one_size LESS half)
  message(FATAL_ERROR "a trace of frame 1 alone is ${one_size} bytes, of all 3 frames "
                      "${all_size}: --trace-frames did not narrow it")
endif()
message(STATUS "frame 1 alone: ${one_size} bytes, starts ${late} ps after its tick; "
               "all frames: ${all_size} bytes")
