# README command 1's run: sepia-sim with no arguments but --out exits 0 and writes a PNG
# and a report.json with the issue's keys and bitexact_vs_golden true.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SIM} --out ${OUT} RESULT_VARIABLE rc TIMEOUT 300)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sepia-sim exited ${rc}")
endif()
if(NOT EXISTS ${OUT}/frame_0000.png)
  message(FATAL_ERROR "no frame_0000.png in ${OUT}")
endif()
file(READ ${OUT}/report.json report)
foreach(key frames nodes pixels board_cycles wall_seconds bitexact_vs_golden fidelity
            image_paths psnr_vs_reference_db simulated_fps frame_latency_ms
            link_utilization_max sim_board_cycles_per_second
            retries crc_errors timeouts failovers nacks duplicates acks_lost nacks_lost
            answer_mismatches retries_per_frame nacks_per_frame duplicates_per_frame
            acks_lost_per_frame nacks_lost_per_frame)
  string(JSON value ERROR_VARIABLE missing GET "${report}" ${key})
  if(missing)
    message(FATAL_ERROR "report.json has no '${key}'")
  endif()
endforeach()
string(JSON exact GET "${report}" bitexact_vs_golden)
if(NOT exact)
  message(FATAL_ERROR "bitexact_vs_golden is ${exact}")
endif()
string(JSON cycles GET "${report}" board_cycles)
if(cycles LESS 1)
  message(FATAL_ERROR "board_cycles is ${cycles}")
endif()
