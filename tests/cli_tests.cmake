# sepia-sim end to end, through its command line: runs, --help, and bad input.
set(SIM $<TARGET_FILE:sepia-sim>)
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

add_test(NAME cli.default_scene_runs_bitexact
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/default
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_default_run.cmake)

add_test(NAME cli.help_documents_every_flag
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_help.cmake)

# Each bad input: non-zero exit and one line naming what is wrong.
function(sepia_bad_flag name regex)
  add_test(NAME cli.rejects_${name} COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DREGEX=${regex}
           "-DARGS=${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_flag.cmake)
endfunction()
sepia_bad_flag(unknown_flag "--bogus" --bogus)
sepia_bad_flag(zero_nodes "--nodes" --nodes 0)
sepia_bad_flag(text_nodes "--nodes" --nodes many)
sepia_bad_flag(bad_image "--image" --image 256by256)
sepia_bad_flag(absurd_image "--image" --image 100000x4)
sepia_bad_flag(bad_fidelity "--fidelity" --fidelity quantum)
sepia_bad_flag(zero_frames "--frames" --frames 0)
sepia_bad_flag(missing_volume "no-such-file" --volume /no/such/dir/no-such-file.nii --nodes 1)
sepia_bad_flag(bad_partition "--partition" --partition cubes)
sepia_bad_flag(bad_scene "--scene" --scene teapot)
sepia_bad_flag(rtl_board_out_of_range "--rtl-boards" --nodes 2 --rtl-boards 5)
sepia_bad_flag(chain_with_bricks "daisy chain" --topology chain --partition bricks --nodes 8 --no-reference)

# verilator --lint-only -Wall is clean on every module in rtl/.
add_test(NAME rtl.lint_clean COMMAND ${CMAKE_SOURCE_DIR}/scripts/lint_rtl.sh)

# A trace of one frame of one board opens with every save file in waveforms/.
add_test(NAME waveforms.save_files_match_trace
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/trace
                 -DWAVES=${CMAKE_SOURCE_DIR}/waveforms
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_waveforms.cmake)
sepia_bad_flag(trace_frames_without_trace "--trace" --trace-frames 1:2)
sepia_bad_flag(bad_trace_frames "--trace-frames" --trace /tmp/x.fst --trace-frames 3:1)
sepia_bad_flag(trace_board_out_of_range "--trace-boards" --trace /tmp/x.fst --trace-boards 9)

# A bad RTL parameter stops verilator and yosys with the check's message.
include(${CMAKE_CURRENT_SOURCE_DIR}/rtl_param_checks.cmake)
