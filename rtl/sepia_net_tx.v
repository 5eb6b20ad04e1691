`default_nettype none
`include "sepia_assert.vh"
`include "sepia_defs.vh"
`include "sepia_edge.vh"
// sepia_net_tx: the board's network transmitter. For each tile descriptor (frame, tile id,
// length, destination) it waits for a credit from the downstream receiver, sends the three
// header words (golden/sepia_packet.h: source cfg_node_id_i, destination desc_dst_i, the
// sequence number and the frame id's low 24 bits), then `length` payload words taken from the
// pixel stream, then the CRC-32 trailer with tlast.
// Sequence numbers: seq_o, 0 after reset, one more (mod 256) for every packet sent. A resend
// is the host driver's (it keeps each packet's words until the receiver ACKs it, and puts the
// same words on the link again), so it carries the same number.
//
// Credits: the counter starts at Credits (the receiver's slot count), a packet's header
// spends one, and each tx_credit_i pulse returns one; it never goes below zero (no packet
// starts without a credit) or above Credits (checked under `ifdef SEPIA_ASSERT`).
// Descriptors queue two deep, so the next tile may start upstream while this one drains.
// Latency: the first header word is offered the cycle after a descriptor is accepted (if
// a credit is there). Throughput: one word a clock; length + 4 cycles a packet stall-free.
// AXI-Stream rules hold on tx_*: tvalid waits for nothing but its data and the credit, and
// tdata/tlast stay stable while tvalid && !tready (header and trailer come from registers;
// payload words from px_*, whose source holds them). Reset (rst_ni low, synchronous)
// restores the credits and empties the queue.
module sepia_net_tx #(
  parameter integer Width   = 8,  // channel width in bits: 8, 12 or 16
  parameter integer Credits = 2   // the downstream receiver's slots, 1..15
) (
  input  wire               clk_i,
  input  wire               rst_ni,
  input  wire [`SEPIA_NODE_W-1:0] cfg_node_id_i,
  // tile descriptors
  input  wire               desc_valid_i,
  output wire               desc_ready_o,
  input  wire [`SEPIA_FRAME_W-1:0] desc_frame_i,
  input  wire [`SEPIA_TILE_W-1:0] desc_tile_i,
  input  wire [`SEPIA_LEN_W-1:0] desc_len_i,
  input  wire [`SEPIA_NODE_W-1:0] desc_dst_i,   // destination node (the frame's next hop)
  // payload pixels, in order
  input  wire               px_valid_i,
  output wire               px_ready_o,
  input  wire [4*Width-1:0] px_data_i,
  // network edge (AXI-Stream)
  output reg                tx_tvalid_o,
  input  wire               tx_tready_i,
  output reg  [4*Width-1:0] tx_tdata_o,
  output reg                tx_tlast_o,
  input  wire               tx_credit_i,
  // status
  output wire [`SEPIA_CREDIT_W-1:0] credits_o,
  output wire [`SEPIA_SEQ_W-1:0] seq_o,  // the number the next (or current) packet carries
  output wire               ev_sent_o,   // a packet's trailer accepted
  output wire               ev_stall_o,       // tvalid && !tready this cycle
  output wire               ev_credit_wait_o  // a tile queued, no credit this cycle
);
  localparam integer PixW = 4 * Width;
  localparam [2:0] SIdle = 3'd0, SH0 = 3'd1, SH1 = 3'd2, SH2 = 3'd3, SPay = 3'd4, SCrc = 3'd5;
  localparam [7:0] Magic = `SEPIA_PKT_MAGIC, Version = `SEPIA_PKT_VERSION;
  localparam [31:0] Credits32 = Credits;
  localparam [3:0] MaxCredits = Credits32[3:0];

  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (Width != 8 && Width != 12 && Width != 16) begin : g_check_width
    $error("sepia_net_tx: Width must be 8, 12 or 16");
  end
  if (Credits < 1 || Credits > 15) begin : g_check_credits
    $error("sepia_net_tx: Credits must be in 1..15");
  end

  // Two-deep descriptor queue: entry 0 is the head.
  reg  [1:0]  qn_q;
  reg  [71:0] q0_q, q1_q;  // {dst, frame, tile, len}
  wire        q_push = desc_valid_i && desc_ready_o;
  reg         q_pop;
  assign desc_ready_o = qn_q != 2'd2;

  reg  [2:0]  state_q, state_d;
  reg  [3:0]  credits_q;
  reg  [31:0] crc_q, crc_d;
  reg  [15:0] cnt_q, cnt_d;
  reg  [71:0] cur_q;
  reg  [`SEPIA_SEQ_W-1:0] seq_q;
  wire        tx_fire = tx_tvalid_o && tx_tready_i;
  wire        take = state_q == SIdle && qn_q != 2'd0 && credits_q != 4'd0;
  wire [31:0] crc_from = state_q == SH0 ? 32'hFFFFFFFF : crc_q;
`ifdef SEPIA_EDGE_FORM
`include "sepia_crc32_bytes.vh"
  reg  [63:0] tx_data64;  // the link word for the step, zero-extended
`else
  wire [31:0] crc_next;
  sepia_crc32 #(.DataWidth(PixW)) u_crc (
    .crc_i  (crc_from),
    .data_i (tx_tdata_o),
    .crc_o  (crc_next)
  );
`endif

  always @(*) begin
    tx_tvalid_o = 1'b0;
    tx_tdata_o  = {PixW{1'b0}};
    tx_tlast_o  = 1'b0;
    case (state_q)
      SH0: begin
        tx_tvalid_o = 1'b1;
        tx_tdata_o  = {{(PixW - 32){1'b0}}, Magic, cfg_node_id_i, cur_q[71:64], Version};
      end
      SH1: begin
        tx_tvalid_o = 1'b1;
        tx_tdata_o  = {{(PixW - 32){1'b0}}, seq_q, cur_q[63-`SEPIA_SEQ_W:32]};
      end
      SH2: begin
        tx_tvalid_o = 1'b1;
        tx_tdata_o  = {{(PixW - 32){1'b0}}, cur_q[31:0]};
      end
      SPay: begin
        tx_tvalid_o = px_valid_i;
        tx_tdata_o  = px_data_i;
      end
      SCrc: begin
        tx_tvalid_o = 1'b1;
        tx_tdata_o  = {{(PixW - 32){1'b0}}, ~crc_q};
        tx_tlast_o  = 1'b1;
      end
      default: ;
    endcase
  end

  assign px_ready_o = state_q == SPay && tx_tready_i;

  // The next state: read at the edge only (sepia_edge.vh), so Verilated models take it and
  // the CRC step there, once a cycle, not on every eval.
  /* verilator lint_off BLKSEQ */
  `SEPIA_NEXT_STATE(clk_i) begin
    state_d = state_q;
    crc_d   = crc_q;
    cnt_d   = cnt_q;
    q_pop   = 1'b0;
    if (take) begin
      q_pop   = 1'b1;
      state_d = SH0;
    end
    if (tx_fire) begin
`ifdef SEPIA_EDGE_FORM
      tx_data64 = 64'd0;
      tx_data64[PixW-1:0] = tx_tdata_o;
      crc_d = sepia_crc32_bytes(crc_from, tx_data64, PixW / 8);
`else
      crc_d = crc_next;
`endif
      case (state_q)
        SH0: state_d = SH1;
        SH1: state_d = SH2;
        SH2: begin
          state_d = SPay;
          cnt_d   = 16'd0;
        end
        SPay: begin
          cnt_d = cnt_q + 16'd1;
          if (cnt_d == cur_q[15:0]) state_d = SCrc;
        end
        default: state_d = SIdle;  // SCrc
      endcase
    end
  end
  /* verilator lint_on BLKSEQ */

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q   <= SIdle;
      credits_q <= MaxCredits;
      qn_q      <= 2'd0;
      seq_q     <= {`SEPIA_SEQ_W{1'b0}};
    end else begin
      if (ev_sent_o) seq_q <= seq_q + {{(`SEPIA_SEQ_W - 1){1'b0}}, 1'b1};
      state_q   <= state_d;
      credits_q <= credits_q - {3'd0, take} + {3'd0, tx_credit_i};
      qn_q      <= qn_q + {1'b0, q_push} - {1'b0, q_pop};
    end
  end

  always @(posedge clk_i) begin
    crc_q <= crc_d;
    cnt_q <= cnt_d;
    if (take) cur_q <= q0_q;
    if (q_pop) q0_q <= q1_q;
    if (q_push) begin
      if (qn_q == 2'd0 || (qn_q == 2'd1 && q_pop))
        q0_q <= {desc_dst_i, desc_frame_i, desc_tile_i, desc_len_i};
      else q1_q <= {desc_dst_i, desc_frame_i, desc_tile_i, desc_len_i};
    end
  end

  assign credits_o  = credits_q;
  assign seq_o      = seq_q;
  // The frame id's upper 8 bits stay home: the receiver restores them from its own frame.
  wire   unused_frame_hi = ^cur_q[63:56];
  assign ev_sent_o  = tx_fire && state_q == SCrc;
  assign ev_stall_o = tx_tvalid_o && !tx_tready_i;
  assign ev_credit_wait_o = state_q == SIdle && qn_q != 2'd0 && credits_q == 4'd0;
  // Assertions (sepia_assert.vh): the handshake on the descriptor, pixel and link streams;
  // the credit count stays in 0..Credits (a credit back while all are held is a next hop
  // returning more than it had) and the descriptor queue in 0..2.
  `SEPIA_ASSERT_STREAM(u_check_desc, clk_i, rst_ni, desc_valid_i, desc_ready_o,
                       ({desc_dst_i, desc_frame_i, desc_tile_i, desc_len_i}))
  `SEPIA_ASSERT_STREAM(u_check_px, clk_i, rst_ni, px_valid_i, px_ready_o, px_data_i)
  `SEPIA_ASSERT_STREAM(u_check_tx, clk_i, rst_ni, tx_tvalid_o, tx_tready_i,
                       ({tx_tdata_o, tx_tlast_o}))
  `SEPIA_ASSERT_AT(credits_in_range, credits_q <= MaxCredits, clk_i, rst_ni)
  `SEPIA_ASSERT_AT(no_credit_beyond_all, !(credits_q == MaxCredits && tx_credit_i && !take),
                   clk_i, rst_ni)
  `SEPIA_ASSERT_AT(queue_in_range, qn_q <= 2'd2, clk_i, rst_ni)
endmodule
`default_nettype wire
