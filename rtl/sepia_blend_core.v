`default_nettype none
`include "sepia_assert.vh"
`include "sepia_defs.vh"
// sepia_blend_core: the Sepia-2 blend core. Premultiplied RGBA src and dst pixels (plus a depth
// word each) in, one blended pixel out, operator chosen per pixel by in_op_i (the board
// holds it constant for a frame). Bit-exact with golden/golden_blend.h blend_depth():
//
//   Porter-Duff (op 0..12, the X Render / pixman codes, see golden::BlendOp):
//     out = sat(mul(sc, Fa) + mul(dc, Fb)), Fa in {0, M, da, M-da}, Fb in {0, M, sa, M-sa}
//     per channel, alpha included, M = 2^Width - 1, each product rounded to nearest as
//     golden::mul_round and the sum saturated at M (pixman's UN8x4_MUL_UN8_ADD_UN8x4_MUL_UN8).
//   saturate (13): sat(sc + dc) when sa <= M-da, else
//     min(M, floor(2^Width * (sc*(M-da) + dc*sa) / (M*sa))), one pipelined restoring
//     divider a channel (one quotient bit a stage) on the multiplier stage's products.
//   max (14), min (15): per channel.  depth (16): the pixel with the smaller depth wins, src
//   on a tie.  Every op: out_depth_o = min(src depth, dst depth).  Codes 17..31: all zero.
//
// OpMask (bit k: operator k is built) leaves operators out at elaboration: a code whose
// bit is clear blends as 17..31 do (all zero), and without saturate the divider pipeline
// is not built at all. The latency and the handshake are the same for every mask, so a
// pruned core is cycle-exact with the full one on the operators it keeps; it exists for
// speed ("model no more than a scene needs": a Verilated core evaluates every operator on
// every cycle, and saturate's divider is most of that).
//
// Pixel bus: channel c (0 R, 1 G, 2 B, 3 A) at bits [Width*c +: Width].
// Latency: Width + 2 cycles (input register, products, round/add and the first divider
// step, Width - 2 divider stages, the last divider step and output). Throughput: one pixel per clock. The whole pipeline
// advances when the output register is empty or accepted (in_ready_o = !out_valid_o ||
// out_ready_i), so a stall holds every stage and nothing is lost or duplicated. Reset
// (rst_ni low, synchronous) empties the pipeline; data registers are not reset.
module sepia_blend_core #(
  parameter integer Width      = 8,  // channel width in bits, 4..16
  parameter integer DepthWidth = 24,  // depth word width in bits, 1..32
  parameter [`SEPIA_OP_COUNT-1:0] OpMask = {`SEPIA_OP_COUNT{1'b1}}  // the operators built
) (
  input  wire                  clk_i,
  input  wire                  rst_ni,
  input  wire                  in_valid_i,
  output wire                  in_ready_o,
  input  wire [`SEPIA_OP_W-1:0] in_op_i,
  input  wire [4*Width-1:0]    in_src_i,
  input  wire [DepthWidth-1:0] in_src_depth_i,
  input  wire [4*Width-1:0]    in_dst_i,
  input  wire [DepthWidth-1:0] in_dst_depth_i,
  output wire                  out_valid_o,
  input  wire                  out_ready_i,
  output wire [4*Width-1:0]    out_data_o,
  output wire [DepthWidth-1:0] out_depth_o
);
  localparam integer PixW    = 4 * Width;
  localparam integer ProdW   = 2 * Width;
  localparam integer CarryW  = `SEPIA_OP_W + 2 * PixW + 2 * DepthWidth;  // {op, src, dst, sz, dz}
  localparam integer Stages  = Width + 1;                      // carry stages 0 .. Width
  localparam integer Latency = Width + 2;
  localparam integer DivW    = 3 * Width;                      // {remainder, quotient}
  localparam integer SatW    = 5;                              // {sat, big[3:0]}
  localparam [Width-1:0] MaxVal = {Width{1'b1}};
  localparam [Width-1:0] Zero   = {Width{1'b0}};
  // a*b + 2^(W-1) < 2^(2W) for a, b <= M, so the rounded product needs no carry bit.
  localparam [ProdW-1:0] Half = {{(ProdW - Width){1'b0}}, 1'b1, {(Width - 1){1'b0}}};

  localparam [`SEPIA_OP_W-1:0] OpClear = `SEPIA_OP_CLEAR, OpSrc = `SEPIA_OP_SRC,
      OpDst = `SEPIA_OP_DST, OpOver = `SEPIA_OP_OVER, OpOverReverse = `SEPIA_OP_OVER_REVERSE,
      OpIn = `SEPIA_OP_IN, OpInReverse = `SEPIA_OP_IN_REVERSE, OpOut = `SEPIA_OP_OUT,
      OpOutReverse = `SEPIA_OP_OUT_REVERSE, OpAtop = `SEPIA_OP_ATOP,
      OpAtopReverse = `SEPIA_OP_ATOP_REVERSE, OpXor = `SEPIA_OP_XOR, OpAdd = `SEPIA_OP_ADD,
      OpSaturate = `SEPIA_OP_SATURATE, OpMax = `SEPIA_OP_MAX, OpMin = `SEPIA_OP_MIN,
      OpDepth = `SEPIA_OP_DEPTH;

  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (Width < 4 || Width > 16) begin : g_check_width
    $error("sepia_blend_core: Width must be in 4..16");
  end
  if (DepthWidth < 1 || DepthWidth > 32) begin : g_check_depth_width
    $error("sepia_blend_core: DepthWidth must be in 1..32");
  end
  if (OpMask == {`SEPIA_OP_COUNT{1'b0}}) begin : g_check_op_mask
    $error("sepia_blend_core: OpMask must keep at least one operator");
  end
  localparam HasSaturate = OpMask[OpSaturate];
  // Only saturate, max, min and depth read a stage's operands (and its op) after the
  // products. Without them a stage past 0 carries just the output's depth, min(sz, dz),
  // taken at stage 0: a Verilated core copies every stage's word on every cycle, and the
  // over build's 9 words of 119 bits were its largest cost. (yosys would have pruned the
  // unread bits alone; the Verilated model does not.)
  localparam LateOps = OpMask[OpSaturate] | OpMask[OpMax] | OpMask[OpMin] | OpMask[OpDepth];
  localparam integer LateW = LateOps ? CarryW : DepthWidth;  // a carry word past stage 0

  // The op a stage computes: its own code if that operator is built, else 31 (no
  // operator, all zero), so the result muxes below never select a pruned operator.
  // (The mask widened to every code, so that no select is out of range: yosys would read
  // one as x.)
  localparam [(1 << `SEPIA_OP_W)-1:0] OpMaskAll = {{((1 << `SEPIA_OP_W) - `SEPIA_OP_COUNT){1'b0}}, OpMask};
  function automatic [`SEPIA_OP_W-1:0] kept(input [`SEPIA_OP_W-1:0] op);
    kept = OpMaskAll[op] ? op : {`SEPIA_OP_W{1'b1}};
  endfunction

  wire advance = !out_valid_o || out_ready_i;
  assign in_ready_o = advance;

  reg [Latency-1:0]            valid_q;   // bit s: stage s holds a pixel; top bit: output
  reg [CarryW-1:0]             carry0_q;  // stage 0's operands
  reg [LateW*(Stages-1)-1:0]   late_q;    // stages 1..Width at [LateW*(s-1) +: LateW]
  reg [4*ProdW-1:0]            prod_s_q;  // stage 1: sc*Fa per channel
  reg [4*ProdW-1:0]            prod_d_q;  // stage 1: dc*Fb per channel
  reg [PixW*(Width-1)-1:0]     res_q;     // stages 2..Width at [PixW*(s-2) +: PixW]
  reg [PixW-1:0]               data_q;
  reg [DepthWidth-1:0]         depth_q;

  wire [CarryW-1:0] in_carry = {in_op_i, in_src_i, in_dst_i, in_src_depth_i, in_dst_depth_i};

  // Operand fields of a carry word: their lowest bits.
  localparam integer OpLo = CarryW - `SEPIA_OP_W, SrcLo = 2 * DepthWidth + PixW,
                     DstLo = 2 * DepthWidth;

  // Stage 1: the products, with the Porter-Duff factors for the op (saturate: the
  // divider's dividend terms sc*(M-da) and dc*sa).
  wire [`SEPIA_OP_W-1:0] m_op = kept(carry0_q[OpLo +: `SEPIA_OP_W]);
  wire [PixW-1:0]  m_src = carry0_q[SrcLo +: PixW];
  wire [PixW-1:0]  m_dst = carry0_q[DstLo +: PixW];
  wire [Width-1:0] m_sa  = m_src[3*Width +: Width];
  wire [Width-1:0] m_da  = m_dst[3*Width +: Width];
  reg  [Width-1:0] fa, fb;
  always @(*) begin
    case (m_op)
      OpClear:       begin fa = Zero;           fb = Zero;           end
      OpSrc:         begin fa = MaxVal;         fb = Zero;           end
      OpDst:         begin fa = Zero;           fb = MaxVal;         end
      OpOver:        begin fa = MaxVal;         fb = MaxVal - m_sa;  end
      OpOverReverse: begin fa = MaxVal - m_da;  fb = MaxVal;         end
      OpIn:          begin fa = m_da;           fb = Zero;           end
      OpInReverse:   begin fa = Zero;           fb = m_sa;           end
      OpOut:         begin fa = MaxVal - m_da;  fb = Zero;           end
      OpOutReverse:  begin fa = Zero;           fb = MaxVal - m_sa;  end
      OpAtop:        begin fa = m_da;           fb = MaxVal - m_sa;  end
      OpAtopReverse: begin fa = MaxVal - m_da;  fb = m_sa;           end
      OpXor:         begin fa = MaxVal - m_da;  fb = MaxVal - m_sa;  end
      OpAdd:         begin fa = MaxVal;         fb = MaxVal;         end
      OpSaturate:    begin fa = MaxVal - m_da;  fb = m_sa;           end
      default:       begin fa = Zero;           fb = Zero;           end  // 14..31
    endcase
  end

  reg [4*ProdW-1:0] prod_s_d, prod_d_d;
  integer c;
  always @(*) begin
    for (c = 0; c < 4; c = c + 1) begin
      prod_s_d[c*ProdW +: ProdW] = {Zero, m_src[c*Width +: Width]} * {Zero, fa};
      prod_d_d[c*ProdW +: ProdW] = {Zero, m_dst[c*Width +: Width]} * {Zero, fb};
    end
  end

  // Stage 2: the rounded Porter-Duff sum.
  reg  [PixW-1:0]   res_d;
  integer k;
  always @(*) begin
    for (k = 0; k < 4; k = k + 1) begin
      res_d[k*Width +: Width] = sat_add(round_shift(prod_s_q[k*ProdW +: ProdW] + Half),
                                        round_shift(prod_d_q[k*ProdW +: ProdW] + Half));
    end
  end

  // Output stage, from stage Width: the last quotient bit; pick the op's result. Without
  // LateOps only the default (Porter-Duff) result is ever picked, and the depth is ready.
  wire [PixW-1:0]        o_src;
  wire [PixW-1:0]        o_dst;
  wire [`SEPIA_OP_W-1:0] o_op;
  wire [DepthWidth-1:0]  o_depth;  // min(sz, dz): the nearer pixel's, src on a tie
  wire                   o_src_nearer;
  wire [LateW-1:0]       late_d;   // stage 1's carry word
  wire [PixW-1:0]        o_res = res_q[PixW*(Width-2) +: PixW];
  generate
    if (LateOps) begin : g_late
      localparam integer    At   = CarryW * (Width - 1);  // stage Width in late_q
      wire [DepthWidth-1:0] o_sz = late_q[At + DepthWidth +: DepthWidth];
      wire [DepthWidth-1:0] o_dz = late_q[At +: DepthWidth];
      assign o_src   = late_q[At + SrcLo +: PixW];
      assign o_dst   = late_q[At + DstLo +: PixW];
      assign o_op    = kept(late_q[At + OpLo +: `SEPIA_OP_W]);
      assign o_src_nearer = o_sz <= o_dz;
      assign o_depth = o_src_nearer ? o_sz : o_dz;
      assign late_d  = carry0_q;
    end else begin : g_early
      wire [DepthWidth-1:0] in_sz = carry0_q[DepthWidth +: DepthWidth];
      wire [DepthWidth-1:0] in_dz = carry0_q[0 +: DepthWidth];
      assign o_src   = {PixW{1'b0}};
      assign o_dst   = {PixW{1'b0}};
      assign o_op    = {`SEPIA_OP_W{1'b1}};
      assign o_src_nearer = 1'b0;
      assign o_depth = late_q[LateW*(Width-1) +: LateW];
      assign late_d  = in_sz <= in_dz ? in_sz : in_dz;
    end
  endgenerate

  // Saturate's divider, stages 2..Width: its first step on {N, 0} in stage 2 when it
  // divides, then one quotient bit a stage, most significant first (stage st holds st - 1
  // bits); the output stage takes the last bit. Stage 2 also finds, for the output stage,
  // sat = sa > M - da (else the result is sc + dc) and, a channel, big = N >= M*sa (the
  // result is M), with N = sc*(M-da) + dc*sa. Not built when OpMask leaves saturate out.
  wire [PixW-1:0] quot;     // the 4 channels' quotients at the output stage
  wire [SatW-1:0] o_flags;  // {sat, big[3:0]} at the output stage
  generate
    if (HasSaturate) begin : g_div
      reg [4*DivW*(Width-1)-1:0] div_q;
      reg [4*DivW*(Width-1)-1:0] div_d;
      reg [SatW*(Width-1)-1:0]   flag_q;  // stages 2..Width at [SatW*(s-2) +: SatW]
      reg [SatW-1:0]             flag_d;
      reg [ProdW-1:0]            n;  // N mod 2^(2W): when the divider runs, N < M*sa
      reg [ProdW:0]              num;
      wire [Width-1:0]           o_sa  = o_src[3*Width +: Width];
      wire [Width-1:0]           r_sa  = stage_sa(1);
      wire [Width-1:0]           r_da  = late_q[DstLo + 3*Width +: Width];  // stage 1's
      wire                       r_sat = r_sa > MaxVal - r_da;
      wire [ProdW-1:0]           r_div = {r_sa, Zero} - {Zero, r_sa};  // M * sa
      integer s, ch;
      always @(*) begin
        flag_d[4] = r_sat;
        for (ch = 0; ch < 4; ch = ch + 1) begin
          num = {1'b0, prod_s_q[ch*ProdW +: ProdW]} + {1'b0, prod_d_q[ch*ProdW +: ProdW]};
          flag_d[ch] = num >= {1'b0, r_div};
        end
        for (ch = 0; ch < 4; ch = ch + 1) begin
          n = prod_s_q[ch*ProdW +: ProdW] + prod_d_q[ch*ProdW +: ProdW];
          div_d[ch*DivW +: DivW] = div_step((r_sat && !flag_d[ch]) ? {n, Zero}
                                                                       : {DivW{1'b0}}, r_sa, 1);
        end
        for (s = 1; s < Width - 1; s = s + 1) begin
          for (ch = 0; ch < 4; ch = ch + 1) begin
            div_d[(4*s+ch)*DivW +: DivW] = div_step(div_q[(4*(s-1)+ch)*DivW +: DivW],
                                                    stage_sa(s + 1), s + 1);
          end
        end
      end
      always @(posedge clk_i) begin
        if (advance) begin
          div_q  <= div_d;
          flag_q <= {flag_q[SatW*(Width-2)-1:0], flag_d};
        end
      end
      assign o_flags = flag_q[SatW*(Width-2) +: SatW];
      genvar g;
      for (g = 0; g < 4; g = g + 1) begin : g_last
        assign quot[g*Width +: Width] = div_last(div_q[(4*(Width-2)+g)*DivW +: DivW], o_sa);
      end
    end else begin : g_no_div
      assign quot    = {PixW{1'b0}};
      assign o_flags = {SatW{1'b0}};
    end
  endgenerate

  reg  [PixW-1:0]       data_d;
  reg  [Width-1:0]      sc, dc;
  integer j;
  always @(*) begin
    for (j = 0; j < 4; j = j + 1) begin
      sc = o_src[j*Width +: Width];
      dc = o_dst[j*Width +: Width];
      case (o_op)
        OpSaturate: data_d[j*Width +: Width] = !o_flags[4] ? sat_add(sc, dc) :
                                               o_flags[j] ? MaxVal : quot[j*Width +: Width];
        OpMax:      data_d[j*Width +: Width] = sc > dc ? sc : dc;
        OpMin:      data_d[j*Width +: Width] = sc < dc ? sc : dc;
        OpDepth:    data_d[j*Width +: Width] = o_src_nearer ? sc : dc;
        default:    data_d[j*Width +: Width] = o_res[j*Width +: Width];
      endcase
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      valid_q <= {Latency{1'b0}};
    end else if (advance) begin
      valid_q <= {valid_q[Latency-2:0], in_valid_i};
    end
  end

  always @(posedge clk_i) begin
    if (advance) begin
      carry0_q <= in_carry;
      late_q   <= {late_q[LateW*(Stages-2)-1:0], late_d};
      prod_s_q <= prod_s_d;
      prod_d_q <= prod_d_d;
      res_q    <= {res_q[PixW*(Width-2)-1:0], res_d};
      data_q   <= data_d;
      depth_q  <= o_depth;
    end
  end

  assign out_valid_o = valid_q[Latency-1];
  assign out_data_o  = data_q;
  assign out_depth_o = depth_q;

  // The src alpha of carry stage st (1..Width, LateOps only).
  function automatic [Width-1:0] stage_sa(input integer st);
    stage_sa = late_q[CarryW*(st-1) + SrcLo + 3*Width +: Width];
  endfunction

  // One restoring-division step on p = {remainder, quotient} by M*sa: the remainder
  // doubles, subtracts M*sa if it can, and the quotient bit Width-1-st is set. The
  // remainder stays below M*sa, so it keeps to 2*Width bits.
  function automatic [DivW-1:0] div_step(input [DivW-1:0] p, input [Width-1:0] sa,
                                         input integer st);
    reg [ProdW:0]   t;
    reg [ProdW:0]   d;
    reg [ProdW-1:0] r;
    reg [Width-1:0] qb;
    begin
      d  = {1'b0, sa, Zero} - {{(Width + 1){1'b0}}, sa};
      t  = {p[DivW-1:Width], 1'b0};
      r  = t[ProdW-1:0] - d[ProdW-1:0];  // t - d < d < 2^(2W): exact modulo 2^(2W)
      qb = {{(Width - 1){1'b0}}, t >= d} << (Width - st);
      div_step = {t >= d ? r : t[ProdW-1:0], p[Width-1:0] | qb};
    end
  endfunction

  // The last step: only the quotient's bit 0.
  function automatic [Width-1:0] div_last(input [DivW-1:0] p, input [Width-1:0] sa);
    reg [ProdW:0] t;
    reg [ProdW:0] d;
    begin
      d = {1'b0, sa, Zero} - {{(Width + 1){1'b0}}, sa};
      t = {p[DivW-1:Width], 1'b0};
      div_last = p[Width-1:0] | {{(Width - 1){1'b0}}, t >= d};
    end
  endfunction

  // (t + (t >> W)) >> W, the exact rounding of a*b/M (golden/golden_blend.h), written as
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
    reg [Width:0] sum;
    begin
      sum = {1'b0, a} + {1'b0, b};
      // the carry ORed over the sum, not a select: the same value, and a Verilated model
      // has no branch on the pixel data, which streams at random (bench/README.md,
      // "Profile of the board top", 2026-12-22 11:00)
      sat_add = sum[Width-1:0] | {Width{sum[Width]}};
    end
  endfunction
  // Assertions (sepia_assert.vh): the handshake rules on both streams.
  `SEPIA_ASSERT_STREAM(u_check_in, clk_i, rst_ni, in_valid_i, in_ready_o,
                       ({in_op_i, in_src_i, in_src_depth_i, in_dst_i, in_dst_depth_i}))
  `SEPIA_ASSERT_STREAM(u_check_out, clk_i, rst_ni, out_valid_o, out_ready_i,
                       ({out_data_o, out_depth_o}))
endmodule
`default_nettype wire
