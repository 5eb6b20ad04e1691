`default_nettype none
`include "sepia_assert.vh"
// sepia_depth_split: between the blend core and sepia_net_tx, turns a depth frame's
// blended pixel (colour and depth at once, in_pair_i high) back into the two words the
// packets carry: the colour word, then the depth word (the depth in bits [23:0], every
// other bit zero). Every other pixel (in_pair_i low: any other frame's, and a depth
// frame's tiles passed through word by word) goes straight through, combinationally, so
// a board in a frame without depth is cycle for cycle what it is without this module.
// Latency: none (the colour word is the input pixel itself; the depth word follows the
// next cycle it can). Throughput: one word a clock; a paired pixel takes two, so it
// holds the input for one clock (in_ready_o low while its depth word waits), which the
// aligner's one pixel every two clocks in a depth frame never meets. Reset (rst_ni low,
// synchronous) drops a waiting depth word.
module sepia_depth_split #(
  parameter integer Width = 8  // channel width in bits: 8, 12 or 16 (4*Width >= 24)
) (
  input  wire               clk_i,
  input  wire               rst_ni,
  input  wire               in_valid_i,
  output wire               in_ready_o,
  input  wire [4*Width-1:0] in_data_i,
  input  wire               in_pair_i,   // a depth pixel: in_depth_i goes out as a word after
  input  wire [23:0]        in_depth_i,
  output wire               out_valid_o,
  input  wire               out_ready_i,
  output wire [4*Width-1:0] out_data_o
);
  localparam integer PixW = 4 * Width;

  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (Width != 8 && Width != 12 && Width != 16) begin : g_check_width
    $error("sepia_depth_split: Width must be 8, 12 or 16");
  end

  reg        pend_q;  // the depth word of the pixel just sent is due
  reg [23:0] depth_q;

  assign out_valid_o = pend_q || in_valid_i;
  assign out_data_o  = pend_q ? {{(PixW - 24){1'b0}}, depth_q} : in_data_i;
  assign in_ready_o  = !pend_q && out_ready_i;

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      pend_q <= 1'b0;
    end else if (pend_q) begin
      if (out_ready_i) pend_q <= 1'b0;
    end else if (in_valid_i && out_ready_i && in_pair_i) begin
      pend_q <= 1'b1;
    end
  end

  always @(posedge clk_i) begin
    if (!pend_q) depth_q <= in_depth_i;
  end
  // Assertions (sepia_assert.vh): the handshake on both streams.
  `SEPIA_ASSERT_STREAM(u_check_in, clk_i, rst_ni, in_valid_i, in_ready_o,
                       ({in_data_i, in_pair_i, in_depth_i}))
  `SEPIA_ASSERT_STREAM(u_check_out, clk_i, rst_ni, out_valid_o, out_ready_i, out_data_o)
endmodule
`default_nettype wire
