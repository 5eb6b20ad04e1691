`default_nettype none
// sepia_blend: the Sepia-2 blend core, front-to-back "over" on premultiplied RGBA.
//
//   out = front + back * (M - front.a) / M   per channel (alpha included), M = 2^Width - 1,
//   the product rounded to nearest exactly as host/golden_blend.h mul_round() and the sum
//   saturated at M (pixman's OVER for Width = 8).
//
// Pixel bus: channel c (0 R, 1 G, 2 B, 3 A) at bits [Width*c +: Width].
// Latency: 2 cycles. Throughput: one pixel per clock. The whole pipeline advances when
// the output register is empty or accepted (in_ready_o = !out_valid_o || out_ready_i), so
// a stall holds every stage and nothing is lost or duplicated. Reset (rst_ni low,
// synchronous) empties the pipeline; data registers are not reset.
module sepia_blend #(
  parameter integer Width = 8  // channel width in bits, 2..16
) (
  input  wire                 clk_i,
  input  wire                 rst_ni,
  input  wire                 in_valid_i,
  output wire                 in_ready_o,
  input  wire [4*Width-1:0]   in_front_i,
  input  wire [4*Width-1:0]   in_back_i,
  output wire                 out_valid_o,
  input  wire                 out_ready_i,
  output wire [4*Width-1:0]   out_data_o
);
  // a*b + 2^(W-1) < 2^(2W) for a, b <= M, so the rounded product needs no carry bit.
  localparam integer ProdW = 2 * Width;
  localparam [Width-1:0] MaxVal = {Width{1'b1}};
  localparam [ProdW-1:0] Half = {{(ProdW - Width){1'b0}}, 1'b1, {(Width - 1){1'b0}}};

  initial begin
    if (Width < 2 || Width > 16) begin
      $display("%m: Width = %0d out of range 2..16", Width);
      $finish;
    end
  end

  wire advance = !out_valid_o || out_ready_i;
  assign in_ready_o = advance;

  // Stage 1: back * (M - front.a) + half, per channel.
  reg               valid_q1;
  reg [4*Width-1:0] front_q1;
  reg [4*ProdW-1:0] prod_q1;
  wire [Width-1:0]  inv_alpha = MaxVal - in_front_i[3*Width +: Width];

  // Stage 2: front + rounded product, saturated.
  reg               valid_q2;
  reg [4*Width-1:0] data_q2;
  reg [4*Width-1:0] data_d2;

  integer c;
  always @(*) begin
    for (c = 0; c < 4; c = c + 1) begin : g_round
      data_d2[c*Width +: Width] = sat_add(front_q1[c*Width +: Width],
                                          round_shift(prod_q1[c*ProdW +: ProdW]));
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      valid_q1 <= 1'b0;
      valid_q2 <= 1'b0;
    end else if (advance) begin
      valid_q1 <= in_valid_i;
      valid_q2 <= valid_q1;
    end
  end

  always @(posedge clk_i) begin
    if (advance) begin
      front_q1 <= in_front_i;
      prod_q1  <= {mul_half(in_back_i[3*Width +: Width], inv_alpha),
                   mul_half(in_back_i[2*Width +: Width], inv_alpha),
                   mul_half(in_back_i[1*Width +: Width], inv_alpha),
                   mul_half(in_back_i[0*Width +: Width], inv_alpha)};
      data_q2  <= data_d2;
    end
  end

  assign out_valid_o = valid_q2;
  assign out_data_o  = data_q2;

  function automatic [ProdW-1:0] mul_half(input [Width-1:0] a, input [Width-1:0] b);
    mul_half = {{Width{1'b0}}, a} * {{Width{1'b0}}, b} + Half;
  endfunction

  // (t + (t >> W)) >> W, the exact rounding of a*b/M (host/golden_blend.h), written as
  // hi + carry(lo + hi) with t = {hi, lo}, so that no adder bit is left unused.
  function automatic [Width-1:0] round_shift(input [ProdW-1:0] t);
    reg [Width-1:0] hi;
    reg [Width-1:0] lo;
    begin
      hi = t[ProdW-1:Width];
      lo = t[Width-1:0];
      round_shift = hi + {{(Width - 1){1'b0}}, (lo > (MaxVal - hi))};
    end
  endfunction

  function automatic [Width-1:0] sat_add(input [Width-1:0] a, input [Width-1:0] b);
    reg [Width:0] s;
    begin
      s = {1'b0, a} + {1'b0, b};
      sat_add = s[Width] ? MaxVal : s[Width-1:0];
    end
  endfunction
endmodule
`default_nettype wire
