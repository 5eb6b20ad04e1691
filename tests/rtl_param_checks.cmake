# The RTL's parameter checks (an elaboration-time $error in each module, rtl/README.md)
# stop verilator, both at lint and when verilating a model with the build's own flags, and
# stop yosys; each bad value is named by its message, and a legal one still passes.
find_program(SEPIA_VERILATOR_EXE verilator REQUIRED)
find_program(SEPIA_YOSYS_EXE yosys)
set(SEPIA_RTL_DIR ${CMAKE_SOURCE_DIR}/rtl)
file(GLOB SEPIA_RTL_ALL ${SEPIA_RTL_DIR}/*.v)

# sepia_rtl_param(<test name> <top> <-Gname=value> <message regex>)
function(sepia_rtl_param name top param regex)
  add_test(NAME rtl.param_check.${name}
           COMMAND ${CMAKE_COMMAND} "-DREGEX=${regex}"
                   "-DCMD=${SEPIA_VERILATOR_EXE};--lint-only;-Wall;-I${SEPIA_RTL_DIR};--top-module;${top};${param};${SEPIA_RTL_ALL}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rtl_param.cmake)
endfunction()
sepia_rtl_param(blend_core_width_low sepia_blend_core -GWidth=3 "sepia_blend_core: Width must be in 4..16")
sepia_rtl_param(blend_core_width_high sepia_blend_core -GWidth=17 "sepia_blend_core: Width must be in 4..16")
sepia_rtl_param(blend_core_depth_width sepia_blend_core -GDepthWidth=33
                "sepia_blend_core: DepthWidth must be in 1..32")
sepia_rtl_param(crc32_data_width sepia_crc32 -GDataWidth=12
                "sepia_crc32: DataWidth must be a multiple of 8 in 8..64")
sepia_rtl_param(net_rx_width sepia_net_rx -GWidth=10 "sepia_net_rx: Width must be 8, 12 or 16")
sepia_rtl_param(net_rx_slot_words sepia_net_rx -GSlotWords=100
                "sepia_net_rx: SlotWords must be a power of 2 in 4..4096")
sepia_rtl_param(net_rx_slots sepia_net_rx -GSlots=3 "sepia_net_rx: Slots must be a power of 2 in 2..8")
sepia_rtl_param(net_tx_width sepia_net_tx -GWidth=10 "sepia_net_tx: Width must be 8, 12 or 16")
sepia_rtl_param(net_tx_credits sepia_net_tx -GCredits=16 "sepia_net_tx: Credits must be in 1..15")
sepia_rtl_param(tile_align_width sepia_tile_align -GWidth=10
                "sepia_tile_align: Width must be 8, 12 or 16")
sepia_rtl_param(tile_align_pairs sepia_tile_align -GPairs=2 "sepia_tile_align: Pairs must be 0 or 1")
# Through the hierarchy: the board top passes its Width down to every module.
sepia_rtl_param(board_top_width sepia_board_top -GWidth=10 "sepia_net_rx: Width must be 8, 12 or 16")

# A Verilated build, as rtl/CMakeLists.txt makes one (--cc, -Wall -O3), stops too.
set(SEPIA_PARAM_MDIR ${CMAKE_CURRENT_BINARY_DIR}/rtl_param_check)
add_test(NAME rtl.param_check.board_top_verilate
         COMMAND ${CMAKE_COMMAND} "-DREGEX=sepia_net_rx: SlotWords must be a power of 2 in 4..4096"
                 "-DCMD=${SEPIA_VERILATOR_EXE};--cc;-Wall;-O3;--Mdir;${SEPIA_PARAM_MDIR};-I${SEPIA_RTL_DIR};--top-module;sepia_board_top;-GWidth=8;-DSEPIA_ASSERT;-GSlotWords=300;${SEPIA_RTL_ALL}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rtl_param.cmake)

# The control: legal values at every width the tests verilate pass the same checks.
foreach(width 12 16)
  add_test(NAME rtl.param_check.board_top_width_${width}_accepted
           COMMAND ${CMAKE_COMMAND} -DGOOD=1
                   "-DCMD=${SEPIA_VERILATOR_EXE};--lint-only;-Wall;-I${SEPIA_RTL_DIR};--top-module;sepia_board_top;-GWidth=${width};${SEPIA_RTL_ALL}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rtl_param.cmake)
endforeach()

# yosys (read_verilog, then the board top re-elaborated with a bad Width, as
# rtl/synth/synth_board.ys.in does with a good one) stops with the same message.
if(SEPIA_YOSYS_EXE)
  set(sources "")
  foreach(m crc32 net_rx net_tx tile_align csr blend_core board_top)
    string(APPEND sources " ${SEPIA_RTL_DIR}/sepia_${m}.v")
  endforeach()
  add_test(NAME rtl.param_check.board_top_yosys
           COMMAND ${CMAKE_COMMAND} "-DREGEX=ERROR: sepia_net_rx: Width must be 8, 12 or 16"
                   "-DCMD=${SEPIA_YOSYS_EXE};-q;-p;read_verilog${sources}\; chparam -set Width 10 sepia_board_top\; hierarchy -top sepia_board_top"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_rtl_param.cmake)
endif()
