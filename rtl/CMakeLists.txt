# rtl/: the Sepia-2 board's Verilog, verilated to C++ (no SYSTEMC keyword: a SystemC
# module in systemc/ owns and clocks the model in batches of cycles).
add_library(sepia_rtl STATIC)
# Every model is built with the RTL's assertions on (rtl/sepia_assert.vh: -DSEPIA_ASSERT
# and --assert); a failing one runs $stop, which the C++ drivers turn into an exception.
set(SEPIA_VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast --assert -DSEPIA_ASSERT
    -I${CMAKE_CURRENT_SOURCE_DIR})
set(SEPIA_CHECK_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/sepia_stream_check.v)
# Line and toggle coverage (scripts/rtl_coverage.sh, a build dir of its own): each model
# writes its counts when destroyed (drivers/rtl_coverage.h). Here, not at the end of the
# file, because it must come before the verilate() calls that take the arguments.
option(SEPIA_RTL_COVERAGE "Verilate the RTL with line and toggle coverage" OFF)
if(SEPIA_RTL_COVERAGE)
  list(APPEND SEPIA_VERILATOR_ARGS --coverage-line --coverage-toggle)
  target_compile_definitions(sepia_rtl PUBLIC SEPIA_RTL_COVERAGE)
endif()

# The full blend core (every operator, depth compare) at each channel width.
foreach(width 8 12 16)
  verilate(sepia_rtl
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sepia_blend_core.v ${SEPIA_CHECK_SOURCE}
    TOP_MODULE sepia_blend_core
    PREFIX Vsepia_blend_core${width}
    VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=${width})
endforeach()

# The board top at 8-bit channels, twice: plain (fastest) and with FST tracing, so that
# tracing can be switched on at run time for chosen boards only (systemc/board_driver.h).
set(SEPIA_BOARD_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_board_top.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_csr.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_net_rx.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_net_tx.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_crc32.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_tile_align.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sepia_blend_core.v
  ${SEPIA_CHECK_SOURCE})
verilate(sepia_rtl
  SOURCES ${SEPIA_BOARD_SOURCES}
  TOP_MODULE sepia_board_top
  PREFIX Vsepia_board_top
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
verilate(sepia_rtl
  SOURCES ${SEPIA_BOARD_SOURCES}
  TOP_MODULE sepia_board_top
  PREFIX Vsepia_board_top_traced
  TRACE_FST
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
# The link's two ends alone, for tests/test_rtl_net.cpp (a transmitter talking to a
# receiver over a delayed link).
verilate(sepia_rtl
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sepia_net_tx.v ${CMAKE_CURRENT_SOURCE_DIR}/sepia_crc32.v
          ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_net_tx
  PREFIX Vsepia_net_tx8
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
verilate(sepia_rtl
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sepia_net_rx.v ${CMAKE_CURRENT_SOURCE_DIR}/sepia_crc32.v
          ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_net_rx
  PREFIX Vsepia_net_rx8
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 -GSlotWords=64)
target_include_directories(sepia_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# `cmake --build build --target lint` runs verilator -Wall over every module.
file(GLOB SEPIA_RTL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.v)
add_custom_target(lint
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/lint_rtl.sh
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..
  COMMENT "verilator --lint-only -Wall on rtl/")

# ctest: yosys synthesizes the board top (8-bit channels) for a Xilinx 7-series part and
# rtl/synth/check_synth.cmake holds the counts to rtl/README.md's table (DSP and BRAM
# exactly, LUT and FF within 10%). It takes 45 s alone and over 2 minutes on a busy
# machine, so it is labelled slow as well as synth (ctest -L synth runs it).
add_test(NAME rtl.synth_board_top_xc7
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/../scripts/synth_report.sh
          -DCSV=${CMAKE_CURRENT_BINARY_DIR}/synth_board_top_w8.csv -DWIDTH=8 -DTOLERANCE=10
          -DREADME=${CMAKE_CURRENT_SOURCE_DIR}/README.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/synth/check_synth.cmake)
set_tests_properties(rtl.synth_board_top_xc7 PROPERTIES LABELS "synth;slow" TIMEOUT 900)
