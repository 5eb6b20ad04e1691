# rtl/: the Sepia-2 board's Verilog, verilated to C++ (no SYSTEMC keyword: a SystemC
# module in systemc/ owns and clocks the model in batches of cycles).
add_library(sepia_rtl STATIC)
# Every model is built with the RTL's assertions on (rtl/sepia_assert.vh: -DSEPIA_ASSERT
# and --assert); a failing one runs $stop, which the C++ drivers turn into an exception.
set(SEPIA_VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast --assert -DSEPIA_ASSERT
    -I${CMAKE_CURRENT_SOURCE_DIR})

# The board's sources: rtl/sepia_board.f, the one file list that the lint and synthesis
# scripts read as well. sepia_rtl_source(VAR name.v) sets VAR to that file's path, so that
# a module verilated alone is one named in the list.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sepia_board.f SEPIA_BOARD_F)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/sepia_board.f)
set(SEPIA_BOARD_SOURCES)
foreach(line ${SEPIA_BOARD_F})
  string(REGEX REPLACE "//.*$" "" line "${line}")
  string(STRIP "${line}" line)
  if(line)
    list(APPEND SEPIA_BOARD_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${line})
  endif()
endforeach()
function(sepia_rtl_source var name)
  set(path ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  if(NOT path IN_LIST SEPIA_BOARD_SOURCES)
    message(FATAL_ERROR "rtl/CMakeLists.txt: ${name} is not in rtl/sepia_board.f")
  endif()
  set(${var} ${path} PARENT_SCOPE)
endfunction()
sepia_rtl_source(SEPIA_CHECK_SOURCE sepia_stream_check.v)
sepia_rtl_source(SEPIA_BLEND_SOURCE sepia_blend_core.v)
sepia_rtl_source(SEPIA_TX_SOURCE sepia_net_tx.v)
sepia_rtl_source(SEPIA_RX_SOURCE sepia_net_rx.v)
sepia_rtl_source(SEPIA_CRC_SOURCE sepia_crc32.v)
sepia_rtl_source(SEPIA_ALIGN_SOURCE sepia_tile_align.v)
sepia_rtl_source(SEPIA_CSR_SOURCE sepia_csr.v)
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
    SOURCES ${SEPIA_BLEND_SOURCE} ${SEPIA_CHECK_SOURCE}
    TOP_MODULE sepia_blend_core
    PREFIX Vsepia_blend_core${width}
    VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=${width})
endforeach()

# Pruned cores at 8 bits, for tests/test_rtl_blend_core.cpp: the over build's (OpMask 10,
# src and over: no operator reads the operands past the products, so its stages carry
# only the depth) and one with max and add (17'h5000: the operands carried, no divider).
verilate(sepia_rtl
  SOURCES ${SEPIA_BLEND_SOURCE} ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_blend_core
  PREFIX Vsepia_blend_core8_over
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 "-GOpMask=17'h0000a")
verilate(sepia_rtl
  SOURCES ${SEPIA_BLEND_SOURCE} ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_blend_core
  PREFIX Vsepia_blend_core8_maxadd
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 "-GOpMask=17'h5000")

# The board top at 8-bit channels, three times: plain, with FST tracing (so that tracing
# can be switched on at run time for chosen boards only), and built with only the
# operators "over" compositing uses, src (pass-through tiles) and over: OpMask bits 1 and 3,
# 10. The blend core then has no saturate divider and simulates several times faster;
# drivers/board_driver.h picks the build (BoardBuild) at run time. The traced one keeps the
# next-state blocks combinational (SEPIA_COMB_NEXT_STATE, rtl/sepia_edge.vh), as the
# hardware has them, for its waveforms; the others evaluate them at the clock edge.
verilate(sepia_rtl
  SOURCES ${SEPIA_BOARD_SOURCES}
  TOP_MODULE sepia_board_top
  PREFIX Vsepia_board_top
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
verilate(sepia_rtl
  SOURCES ${SEPIA_BOARD_SOURCES}
  TOP_MODULE sepia_board_top
  PREFIX Vsepia_board_top_over
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 "-GOpMask=17'd10")
verilate(sepia_rtl
  SOURCES ${SEPIA_BOARD_SOURCES}
  TOP_MODULE sepia_board_top
  PREFIX Vsepia_board_top_traced
  TRACE_FST
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 -DSEPIA_COMB_NEXT_STATE)
# The board top at 12 and 16-bit channels (--channel-bits 12|16): untraced, every
# operator, one build a width (BoardDriver picks it by the width, drivers/board_driver.h).
# Their link and DMA words are 48 and 64 bits (4 x the width), Verilator's 64-bit ports.
foreach(width 12 16)
  verilate(sepia_rtl
    SOURCES ${SEPIA_BOARD_SOURCES}
    TOP_MODULE sepia_board_top
    PREFIX Vsepia_board_top_w${width}
    VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=${width})
endforeach()
# The link's two ends alone, for tests/test_rtl_net.cpp (a transmitter talking to a
# receiver over a delayed link).
verilate(sepia_rtl
  SOURCES ${SEPIA_TX_SOURCE} ${SEPIA_CRC_SOURCE} ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_net_tx
  PREFIX Vsepia_net_tx8
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
verilate(sepia_rtl
  SOURCES ${SEPIA_RX_SOURCE} ${SEPIA_CRC_SOURCE} ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_net_rx
  PREFIX Vsepia_net_rx8
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8 -GSlotWords=64)
# The board's other units alone, each for its own test: the tile aligner
# (tests/test_rtl_tile_align.cpp), the CSRs (tests/test_rtl_csr.cpp), and the CRC step at
# every word width its parameter allows (tests/test_rtl_crc32.cpp; the link uses 32, 48 and
# 64 bits, 4 x the channel width).
verilate(sepia_rtl
  SOURCES ${SEPIA_ALIGN_SOURCE} ${SEPIA_CHECK_SOURCE}
  TOP_MODULE sepia_tile_align
  PREFIX Vsepia_tile_align8
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GWidth=8)
verilate(sepia_rtl
  SOURCES ${SEPIA_CSR_SOURCE}
  TOP_MODULE sepia_csr
  PREFIX Vsepia_csr
  VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS})
foreach(bits 8 16 24 32 40 48 56 64)
  verilate(sepia_rtl
    SOURCES ${SEPIA_CRC_SOURCE}
    TOP_MODULE sepia_crc32
    PREFIX Vsepia_crc32_w${bits}
    VERILATOR_ARGS ${SEPIA_VERILATOR_ARGS} -GDataWidth=${bits})
endforeach()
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
# Verilator's headers and the C++ it generates are included as a system's: their warnings
# under our -Wextra (verilated_types.h's unused parameter 'copied') are not ours to fix.
get_target_property(SEPIA_RTL_INCLUDES sepia_rtl INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET sepia_rtl APPEND PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES
             ${SEPIA_RTL_INCLUDES})
