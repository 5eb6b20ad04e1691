# sepia-sim end to end, through its command line: runs, --help, and bad input.
set(SIM $<TARGET_FILE:sepia-sim>)
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

add_test(NAME cli.default_scene_runs_bitexact
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/default
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_default_run.cmake)

add_test(NAME cli.full_sbp_sends_every_tile
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/full_sbp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_full_sbp.cmake)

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
sepia_bad_flag(bad_blend "--blend" --scene layers --blend multiply)
sepia_bad_flag(blend_depth "--blend depth: the layers scene has no depth" --scene layers --blend depth)
sepia_bad_flag(blend_depth_wide_fixed "--channel-bits 12: base planes wider than 8 bits come from the float renderer" --blend depth --channel-bits 12 --render-mode fixed)
# --blend depth: isosurfaces z-composited on the boards, 7 bricks = 1 node bit for bit
add_test(NAME cli.depth_bricks_equal_one_node_model
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/depth_model -DFIDELITY=model
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_depth_bricks.cmake)
add_test(NAME cli.depth_bricks_equal_one_node_rtl
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/depth_rtl -DFIDELITY=rtl
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_depth_bricks.cmake)
# The same at 12 bits (model) and 16 bits (rtl): the iso planes' colour at the width.
add_test(NAME cli.depth_bricks_equal_one_node_model_w12
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/depth_model_w12 -DFIDELITY=model
                 -DBITS=12 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_depth_bricks.cmake)
add_test(NAME cli.depth_bricks_equal_one_node_rtl_w16
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/depth_rtl_w16 -DFIDELITY=rtl
                 -DBITS=16 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_depth_bricks.cmake)
sepia_bad_flag(blend_on_volume "--blend atop: a volume is rendered front to back with over, or with mip" --blend atop)
sepia_bad_flag(bad_link_ber "--link-ber" --link-ber 0.5)
sepia_bad_flag(bad_drop "--drop" --drop -1)
sepia_bad_flag(bad_fail_spec "--fail board:x@1: expected board:N@F" --fail board:x@1)
sepia_bad_flag(bad_stall_spec "--stall switch:L0.0@1: expected board:N@F" --stall switch:L0.0@1)
sepia_bad_flag(fail_board_out_of_range "--fail board:9@1: board 9 does not exist" --nodes 4 --fail board:9@1)
sepia_bad_flag(fail_board_on_chain "--fail board: a daisy chain" --topology chain --partition slabs --fail board:1@1)
sepia_bad_flag(faults_at_golden "need --fidelity model or rtl" --fidelity golden --link-ber 1e-6)
# MINIP of a volume the same way: each node's tiles padded with min's identity (white,
# opaque), every frame bit-exact with golden at rtl.
add_test(NAME cli.minip_volume_bitexact_rtl
         COMMAND ${SIM} --blend minip --nodes 7 --frames 2 --orbit-deg 40 --pitch 45
                 --volume-size 64 --image 128x128 --fidelity rtl --quiet --save-frames none
                 --out ${CLI_OUT}/minip)
# MIP of a volume through the cluster: 7 bricks at rtl, two orbiting frames, every frame
# bit-exact with golden (sepia-sim exits non-zero otherwise).
add_test(NAME cli.mip_volume_bitexact_rtl
         COMMAND ${SIM} --blend mip --nodes 7 --frames 2 --orbit-deg 40 --pitch 45
                 --volume-size 64 --image 128x128 --fidelity rtl --quiet --save-frames none
                 --out ${CLI_OUT}/mip)
sepia_bad_flag(chain_with_bricks "daisy chain" --topology chain --partition bricks --nodes 8 --no-reference)
# --channel-bits: the combinations that cannot work (tests/test_widths*.cpp prove the rest)
sepia_bad_flag(bad_channel_bits "--channel-bits" --channel-bits 10)
sepia_bad_flag(channel_bits_layers "--channel-bits 16: the layers scene is 8-bit" --scene layers --channel-bits 16)
sepia_bad_flag(channel_bits_fixed "--channel-bits 12: base planes wider than 8 bits come from the float renderer" --render-mode fixed --channel-bits 12)
sepia_bad_flag(channel_bits_trace "--channel-bits 16: only the 8-bit board top is built with tracing" --trace /tmp/x.fst --channel-bits 16)
# and at 12 bits (the board top verilated at 12, identity all ones at 12 bits)
add_test(NAME cli.minip_volume_bitexact_rtl_wide
         COMMAND ${SIM} --blend minip --channel-bits 12 --nodes 7 --frames 2 --orbit-deg 40
                 --pitch 45 --volume-size 64 --image 128x128 --fidelity rtl --quiet
                 --save-frames none --out ${CLI_OUT}/minip_wide)
# --channel-bits auto: report.json says which width and why (1024 stages: 16 bits)
add_test(NAME cli.channel_bits_auto_reports_choice
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/channel_bits_auto
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_channel_bits_auto.cmake)

# verilator --lint-only -Wall is clean on every module in rtl/.
add_test(NAME rtl.lint_clean COMMAND ${CMAKE_SOURCE_DIR}/scripts/lint_rtl.sh)

# A trace of one frame of one board opens with every save file in waveforms/, and with the
# per-run save files sepia-sim writes beside it, zoomed on that frame.
add_test(NAME waveforms.save_files_match_trace
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/trace
                 -DWAVES=${CMAKE_SOURCE_DIR}/waveforms
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_waveforms.cmake)
sepia_bad_flag(trace_frames_without_trace "--trace" --trace-frames 1:2)
sepia_bad_flag(bad_trace_frames "--trace-frames" --trace /tmp/x.fst --trace-frames 3:1)
sepia_bad_flag(trace_on_mismatch_golden "--trace-on-mismatch" --fidelity golden --trace-on-mismatch)
sepia_bad_flag(trace_board_out_of_range "--trace-boards" --trace /tmp/x.fst --trace-boards 9)

# A bad SEPIA_SIMD (the renderer's vector-code cap) is an error naming it, not ignored.
add_test(NAME cli.rejects_bad_simd_cap
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DREGEX=SEPIA_SIMD
                 "-DARGS=--fidelity;golden;--nodes;1;--volume-size;32;--image;32x32;--no-reference;--quiet;--out;${CLI_OUT}/bad_simd_cap"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_flag.cmake)
set_tests_properties(cli.rejects_bad_simd_cap PROPERTIES ENVIRONMENT SEPIA_SIMD=avx1024)

# A write that fails ends the run: report.json cannot be written over a directory.
add_test(NAME cli.rejects_unwritable_report
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DREGEX=report.json
                 -DMKDIR=${CLI_OUT}/unwritable/report.json
                 "-DARGS=--fidelity;golden;--nodes;1;--volume-size;32;--image;32x32;--no-reference;--quiet;--out;${CLI_OUT}/unwritable"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_flag.cmake)

# The tests can fail: every mutation in tests/mutations.json, applied to a scratch copy,
# makes its test fail (scripts/mutation_check.py; a full scratch build, so not in the
# default run: ctest -L mutation).
add_test(NAME mutation.check
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/mutation_check.py
                 --scratch ${CMAKE_BINARY_DIR}/mutation)
set_tests_properties(mutation.check PROPERTIES LABELS "mutation;slow" TIMEOUT 7200)
# ... and every one of them still applies to the tree (no build: the default run).
add_test(NAME mutation.list_applies
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/mutation_check.py --validate)
# Trace time is simulated time, and --trace-frames traces only the frames it names.
add_test(NAME waveforms.trace_time_and_frames
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/trace_time
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_trace_time.cmake)

# Any run can be repeated from its report (--config reads report.json's 'config').
add_test(NAME cli.config_from_report_repeats_the_run
         COMMAND ${CMAKE_COMMAND} -DSIM=${SIM} -DOUT=${CLI_OUT}/config
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_config_roundtrip.cmake)
sepia_bad_flag(missing_config "config" --config /no/such/dir/run.toml)
# A bad RTL parameter stops verilator and yosys with the check's message.
include(${CMAKE_CURRENT_SOURCE_DIR}/rtl_param_checks.cmake)

# Frames stream: 10^5 frames peak within 10% of 10^3 frames' resident memory. Two to three
# minutes on 2 cores, so labelled slow: ctest -R streaming -L slow.
add_test(NAME cli.streaming_memory_bounded
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_streaming_memory.py ${SIM}
                 ${CLI_OUT}/streaming)
set_tests_properties(cli.streaming_memory_bounded PROPERTIES LABELS slow TIMEOUT 1800)
# Its quick form in the default run: 500 and 5000 frames, at most 200 bytes a frame of growth
# (the slow form above once caught 1557 bytes a frame that the default run did not). Not in
# a sanitizer build: AddressSanitizer's quarantine holds freed memory back, so the resident
# size there is the sanitizer's, not the program's (measured 1072 bytes a frame).
if(NOT SEPIA_SANITIZE)
  add_test(NAME cli.streaming_memory_per_frame
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_streaming_memory.py ${SIM}
                   ${CLI_OUT}/streaming_quick 500 5000 200)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/formal_tests.cmake)  # formal proofs (label formal)
# A NaN, an infinity or an out-of-range number on any flag: one line naming the flag (a
# NaN passes a plain range check, and once ended in "cannot create std::vector larger
# than max_size()").
foreach(flag yaw pitch orbit-deg frame-hz)
  sepia_bad_flag(nan_${flag} "--${flag}: 'nan' is not a finite number" --${flag} nan)
  sepia_bad_flag(inf_${flag} "--${flag}: 'inf' is not a finite number" --${flag} inf)
  sepia_bad_flag(minus_inf_${flag} "--${flag}: '-inf' is not a finite number" --${flag} -inf)
  sepia_bad_flag(huge_${flag} "--${flag}: '1e999' is not a finite number" --${flag} 1e999)
endforeach()
sepia_bad_flag(out_of_range_yaw "--yaw: 400 is out of range" --yaw 400)
sepia_bad_flag(out_of_range_pitch "--pitch: -1000 is out of range" --pitch -1000)
sepia_bad_flag(out_of_range_orbit "--orbit-deg: 1e6 is out of range" --orbit-deg 1e6)
sepia_bad_flag(out_of_range_frame_hz "--frame-hz: 0 is out of range" --frame-hz 0)
sepia_bad_flag(int_overflow_nodes "--nodes" --nodes 99999999999)
sepia_bad_flag(int_overflow_frames "--frames" --frames 4294967297)
sepia_bad_flag(out_of_range_frames "--frames" --frames 100001)
sepia_bad_flag(out_of_range_volume_size "--volume-size" --volume-size 2)
sepia_bad_flag(out_of_range_tile "--tile" --tile 0)
sepia_bad_flag(out_of_range_quantum "--quantum" --quantum 0)
sepia_bad_flag(negative_quantum "--quantum" --quantum -1)
sepia_bad_flag(int_overflow_quantum "--quantum" --quantum 99999999999999999999)
sepia_bad_flag(negative_threads "--threads" --threads -1)
sepia_bad_flag(out_of_range_threads "--threads" --threads 257)
sepia_bad_flag(negative_rtl_board "--rtl-boards" --rtl-boards -1)
sepia_bad_flag(int_overflow_trace_board "--trace-boards" --trace /tmp/x.fst --trace-boards 99999999999)
sepia_bad_flag(int_overflow_trace_frames "--trace-frames" --trace /tmp/x.fst --trace-frames 0:99999999999)
sepia_bad_flag(int_overflow_image "--image" --image 99999999999x4)
sepia_bad_flag(nan_nodes "--nodes" --nodes nan)

# --timeline: a Chrome trace-event file whose spans agree with report.json, at rtl and model.
foreach(level rtl model)
  add_test(NAME cli.timeline_matches_report_${level}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_timeline.py ${SIM}
                   ${CLI_OUT}/timeline_${level} ${level})
endforeach()
sepia_bad_flag(timeline_golden "--timeline" --timeline t.json --fidelity golden)
sepia_bad_flag(nan_early_termination "--early-termination" --early-termination nan)
sepia_bad_flag(zero_supersample "--supersample" --supersample 0)
sepia_bad_flag(bad_shading "--shading" --shading maybe)
# A mutated board for --trace-on-mismatch: sepia-sim compiled again around another board
# model. Not in the sanitizer build (scripts/sanitize.sh): its code is sepia-sim's, which
# that build checks, and its second compile would cost CI minutes for nothing new.
if(NOT SEPIA_SANITIZE)
  include(${CMAKE_CURRENT_SOURCE_DIR}/mismatch_tests.cmake)
endif()

# Chart 5's runs past the bound (link BER 1e-4, 3e-4 and 1e-3, its spot point's command): rtl and
# model agree on every delivery count, total and per frame, and every frame's status, reason
# and missing bricks (check_fault_counts.py); sepia-sim exits 1 if any rtl sepia_net_rx
# answer differs from golden's. A resend fed to an rtl board before an earlier intact
# attempt of the same packet once made two such mismatches at 1e-4; a damaged packet held
# for a receive slot past its sender's timeout (before flow control: network.h) one timeout
# more at rtl; at 3e-4 an rtl board held sending outlived the 64 batch bases its packets'
# times were read from (BoardRtl::forget_batches), and the run stopped.
foreach(ber 1e-4 3e-4 1e-3)
  add_test(NAME cli.rtl_equals_model_past_the_bound_ber_${ber}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_fault_counts.py --sim ${SIM}
                   --out ${CLI_OUT}/faults_rtl_model_${ber} -- --nodes 8 --frames 8
                   --orbit-deg 10 --image 128x128 --no-reference --quiet --save-frames none
                   --link-ber ${ber} --seed 1)
endforeach()
# Across MPI ranks (systemc/window_sync.h): `mpirun -np 2` equals one process, report.json
# (less wall-clock keys) and every frame, byte for byte. Registered where CMake found MPI
# and mpirun; each about a minute or less on 2 busy cores.
if(MPI_C_FOUND AND SEPIA_MPIRUN)
  function(sepia_mpi_test name)
    add_test(NAME cli.mpi_${name}
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_ranks.py --sim ${SIM}
                     --mpirun ${SEPIA_MPIRUN} --ranks 2 --out ${CLI_OUT}/mpi_${name} -- ${ARGN})
    set_tests_properties(cli.mpi_${name} PROPERTIES TIMEOUT 300 PROCESSORS 2)
  endfunction()
  sepia_mpi_test(default_scene_2_ranks_equal_one)  # rtl, 4 bricks, switched
  sepia_mpi_test(64_nodes_model_2_ranks_equal_one --nodes 64 --fidelity model --image 128x128
                 --frames 2 --orbit-deg 30)
  # 32x32 tiles: a packet to the other rank (8 KB of pixels) overflows the exchange's slot
  # (rank_exchange.h), so its windows take the second collective.
  add_test(NAME cli.mpi_model_32px_tiles_2_ranks_equal_one
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_ranks.py --sim ${SIM}
                   --mpirun ${SEPIA_MPIRUN} --ranks 2 --out ${CLI_OUT}/mpi_model_32px_tiles
                   --expect-long-records -- --nodes 6 --fidelity model --tile 32
                   --image 128x128 --frames 2 --orbit-deg 30)
  set_tests_properties(cli.mpi_model_32px_tiles_2_ranks_equal_one PROPERTIES TIMEOUT 300
                       PROCESSORS 2)
  sepia_mpi_test(rtl_5_slabs_chain_2_ranks_equal_one --nodes 5 --partition slabs --topology chain
                 --image 96x96 --frames 2 --orbit-deg 20)
  # A board and a link dead from frame 1 (--fail, known to every rank from the start):
  # frames degraded and failed over alike.
  sepia_mpi_test(rtl_7_bricks_switched_fail_2_ranks_equal_one --nodes 7 --image 96x96 --frames 3
                 --orbit-deg 25 --fail board:3@1 --fail link:5@1)
  # What is decided during the run on one rank (the RTL's NACK, a board declared dead) does
  # not cross ranks yet: refused with one line (app/sepia_sim_main.cpp).
  add_test(NAME cli.mpi_refuses_runtime_faults
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_ranks.py --sim ${SIM}
                   --mpirun ${SEPIA_MPIRUN} --ranks 2 --out ${CLI_OUT}/mpi_refuses
                   --expect-error "--link-ber, --drop and --stall are not supported across ranks"
                   -- --nodes 4 --link-ber 1e-5)
endif()
