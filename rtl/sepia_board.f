// The board's Verilog sources, one file a line, relative to rtl/ ("//" starts a comment).
// One list for every tool: rtl/CMakeLists.txt (verilate(), via file(STRINGS)),
// scripts/lint_rtl.sh (verilator --lint-only and yosys read_verilog) and
// scripts/synth_report.sh (yosys synth_xilinx). The headers (sepia_defs.vh,
// sepia_assert.vh) are found by -I / the includer's folder, not listed here.
// sepia_stream_check.v holds assertions only: without SEPIA_ASSERT nothing instantiates
// it and synthesis (hierarchy -top) drops it.
sepia_board_top.v
sepia_csr.v
sepia_net_rx.v
sepia_net_tx.v
sepia_crc32.v
sepia_tile_align.v
sepia_blend_core.v
sepia_depth_split.v
sepia_stream_check.v
