`default_nettype none
`include "sepia_assert.vh"
// sepia_stream_check: asserts the valid/ready rules on one stream (sepia_assert.vh's
// SEPIA_ASSERT_STREAM instantiates it, under SEPIA_ASSERT only): a word offered and not
// taken (valid && !ready at a rising edge) is offered again at the next edge (valid_held),
// with the same data (data_stable). It only watches: no outputs, no effect on the design.
// Reset: checks nothing while rst_ni is low, nor at the first edge after it.
module sepia_stream_check #(
  parameter integer Width = 1  // payload bits, >= 1
) (
  input wire             clk_i,
  input wire             rst_ni,
  input wire             valid_i,
  input wire             ready_i,
  input wire [Width-1:0] data_i
);
`ifdef SEPIA_ASSERT
  reg             held_q;  // the last edge saw valid && !ready
  reg [Width-1:0] data_q;  // the data at that edge

  // data_q is read only at an edge after a held one, so it is loaded only then, and the
  // checks are enabled only then: a Verilated model otherwise copied and compared every
  // stream's payload (up to 119 bits) on every cycle, 12 streams on the board, for
  // nothing (bench/README.md, "Profile of the board top"). What is checked is unchanged.
  // The test is written in the clocked block, not as a wire: Verilator evaluates a wire
  // that reads an input on every eval and again after every edge, the block once an edge.
  always @(posedge clk_i) begin
    held_q <= rst_ni && valid_i && !ready_i;
    if (rst_ni && valid_i && !ready_i) data_q <= data_i;
  end

  `SEPIA_ASSERT_AT(valid_held, valid_i, clk_i, rst_ni && held_q)
  `SEPIA_ASSERT_AT(data_stable, data_i == data_q, clk_i, rst_ni && held_q)
`else
  // Nothing instantiates it without SEPIA_ASSERT; lint reads it alone all the same.
  wire unused_ok = &{1'b0, clk_i, rst_ni, valid_i, ready_i, data_i};
`endif
endmodule
`default_nettype wire
