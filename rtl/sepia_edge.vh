// `SEPIA_NEXT_STATE(clk): the head of a next-state block, a combinational block (blocking
// assignments) whose every output is read by clocked logic only, never by a port or by
// another module's combinational logic. yosys (synthesis, the formal proofs) reads it as
// always @(*). A Verilated model (VERILATOR) evaluates it in a clocked block at the rising
// edge instead, before the flip-flops it feeds (Verilator orders a clocked block's blocking
// writes before the reads of other blocks of the same edge): the same values at the edge,
// but computed once a cycle. As always @(*), Verilator 5.006 ran such a block on every eval
// when it reads an input (the input region, _ico_) and again after every edge whose
// registers it reads (_nba_), whose result the next eval's inputs replace unread
// (bench/README.md, "Profile of the board top", 2026-12-22, 07:00 UTC). Its outputs are
// then not meaningful between edges (a waveform shows them changing at the edge).
// Wrap such a block in /* verilator lint_off BLKSEQ */ ... lint_on: blocking assignments in
// a clocked block are what Verilator's -Wall warns of.
// SEPIA_COMB_NEXT_STATE (a Verilator -D) keeps the always @(*) form in a Verilated model:
// the traced board's (rtl/CMakeLists.txt), whose waveforms then show the next state as the
// hardware has it, and which tests/test_rtl_board_top.cpp holds cycle for cycle to the
// untraced board ("the traced build's combinational next state ..."). SEPIA_EDGE_FORM is
// defined when the edge form is taken (the receiver and transmitter then call the CRC step
// from it, sepia_crc32_bytes.vh).
`ifndef SEPIA_EDGE_VH
`define SEPIA_EDGE_VH
`ifdef VERILATOR
`ifndef SEPIA_COMB_NEXT_STATE
`define SEPIA_EDGE_FORM
`endif
`endif
`ifdef SEPIA_EDGE_FORM
`define SEPIA_NEXT_STATE(clk) always @(posedge clk)
`else
`define SEPIA_NEXT_STATE(clk) always @(*)
`endif
`endif
