`default_nettype none
`include "sepia_assert.vh"
`include "sepia_defs.vh"
`include "sepia_edge.vh"
// sepia_net_rx: the board's network receiver. Takes packets (golden/sepia_packet.h) from the
// link as an AXI-Stream (one word a beat, tlast on the CRC trailer), checks them, stores
// good payloads in a buffer of Slots tiles and hands them on in arrival order as a pixel
// stream with the tile's frame and tile id alongside.
//
// Checks, in priority order, one error event per dropped packet:
//   overflow - the packet began with every slot taken (the sender ignored its credits);
//   header   - magic, version, destination (cfg_node_id_i), nonzero upper bits, or a
//              length field other than cfg_tile_words_i (or 0, or above SlotWords);
//   length   - tlast before the trailer (truncated) or not on it (too long);
//   crc      - the trailer is not the CRC-32 of the header and payload.
// Delivery (ServerNet-II style): every packet that ends (its tlast) is answered on ans_*, a
// one-cycle pulse the cycle after its tlast: ACK (ans_nack_o low) with the packet's sequence
// number (header word 1 [31:24]) for a good one, NACK for one dropped by the checks above.
// A NACK carries the sequence field as it arrived, which may itself be damaged (0 when the
// packet ended before header word 1): the sender matches an answer to its one outstanding
// packet on the path, not by this field. The answer goes back along the packet's path, so
// a damaged source field does not misroute it.
// Duplicates: a good packet with the source, sequence number, frame and tile of the last
// packet accepted is the sender's resend after a lost ACK: it is dropped (its slot and
// credit freed), counted (ev_dup_o) and ACKed again. The frame and tile are compared too,
// so a new upstream (after a remap) or a sender reset, whose number happens to match, is not
// taken for a resend.
// A packet is stored speculatively and published only when its trailer checks, so no word
// of a damaged packet ever reaches out_*: the buffer is store-and-forward.
//
// Flow control is by credits, one per slot: the sender starts with Slots credits and
// spends one a packet; rx_credit_o pulses once for every slot freed (a tile read out, or a
// packet dropped other than for overflow). rx_tready_o is always high: the link never waits,
// and a packet that finds no free slot is an overflow (counted; the test bench asserts
// there are none under any credit timing).
// Latency: a good packet's first pixel is offered the cycle after its trailer. Throughput:
// one word a clock in and out. Reset (rst_ni low, synchronous) empties the buffer and
// drops a packet in flight; the memory is not reset.
module sepia_net_rx #(
  parameter integer Width     = 8,    // channel width in bits: 8, 12 or 16
  parameter integer SlotWords = 256,  // payload words a slot holds, a power of 2, 4..4096
  parameter integer Slots     = 2     // slots (credits), a power of 2, 2..8
) (
  input  wire              clk_i,
  input  wire              rst_ni,
  input  wire [`SEPIA_NODE_W-1:0] cfg_node_id_i,
  input  wire [`SEPIA_LEN_W-1:0] cfg_tile_words_i,
  // network edge (AXI-Stream)
  input  wire              rx_tvalid_i,
  output wire              rx_tready_o,
  input  wire [4*Width-1:0] rx_tdata_i,
  input  wire              rx_tlast_i,
  output wire              rx_credit_o,
  // checked tiles, in arrival order
  output wire              out_valid_o,
  input  wire              out_ready_i,
  output wire [4*Width-1:0] out_data_o,
  output wire              out_last_o,
  output wire [`SEPIA_FRAME_W-1:0] out_frame_o,
  output wire [`SEPIA_TILE_W-1:0] out_tile_o,
  // one-cycle event pulses for the status counters
  output reg               ev_good_o,
  output reg               ev_overflow_o,
  output reg               ev_header_o,
  output reg               ev_length_o,
  output reg               ev_crc_o,
  output reg               ev_dup_o,   // a duplicate dropped (and ACKed)
  // the answer to each packet, a pulse the cycle after its tlast
  output reg               ans_valid_o,
  output reg               ans_nack_o,
  output reg  [`SEPIA_SEQ_W-1:0] ans_seq_o
);
  localparam integer PixW  = 4 * Width;
  localparam integer OffW  = $clog2(SlotWords);
  localparam integer SlotW = $clog2(Slots);
  localparam integer CntW  = SlotW + 1;
  localparam [2:0] SH0 = 3'd0, SH1 = 3'd1, SH2 = 3'd2, SPay = 3'd3, SCrc = 3'd4, SSkip = 3'd5;
  localparam [2:0] ENone = 3'd0, EOverflow = 3'd1, EHeader = 3'd2, ELength = 3'd3, ECrc = 3'd4;
  localparam [7:0] Magic = `SEPIA_PKT_MAGIC, Version = `SEPIA_PKT_VERSION;

  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (Width != 8 && Width != 12 && Width != 16) begin : g_check_width
    $error("sepia_net_rx: Width must be 8, 12 or 16");
  end
  if (SlotWords < 4 || SlotWords > 4096 || (SlotWords & (SlotWords - 1)) != 0)
  begin : g_check_slot_words
    $error("sepia_net_rx: SlotWords must be a power of 2 in 4..4096");
  end
  if (Slots < 2 || Slots > 8 || (Slots & (Slots - 1)) != 0) begin : g_check_slots
    $error("sepia_net_rx: Slots must be a power of 2 in 2..8");
  end

  // ---- receive side ----
  reg  [2:0]       state_q, state_d;
  reg  [31:0]      crc_q, crc_d;
  reg  [15:0]      cnt_q, cnt_d;
  reg              bad_q, bad_d;        // header error seen
  reg              ovf_q, ovf_d;        // no slot at the packet's start
  reg  [2:0]       kind_q, kind_d;      // error to report at tlast (SSkip)
  reg  [31:0]      frame_q, frame_d;
  reg  [15:0]      tile_q, tile_d;
  reg  [15:0]      len_q, len_d;
  reg  [7:0]       src_q, src_d;        // header word 0's source
  reg  [`SEPIA_SEQ_W-1:0] seq_q, seq_d;  // header word 1's sequence number
  // the last packet accepted: a good one equal to it in all four is a resend (duplicate)
  reg              last_v_q;
  reg  [7:0]       last_src_q;
  reg  [`SEPIA_SEQ_W-1:0] last_seq_q;
  reg  [23:0]      last_frame_q;
  reg  [15:0]      last_tile_q;
  reg              dup;                 // a good packet ending now is a duplicate
  reg  [2:0]       finish;              // error kind of a packet ending now, or ENone
  reg              commit, drop, wr_en;
  reg  [SlotW-1:0] wslot_q;
  reg  [CntW-1:0]  full_q;              // slots holding a published tile
  reg  [3:0]       credit_pend_q;       // freed slots not yet returned as credits

  wire             fire = rx_tvalid_i;
  wire [31:0]      w_lo = rx_tdata_i[31:0];
  wire             w_hi_zero = (rx_tdata_i >> 32) == {PixW{1'b0}};
  wire [31:0]      crc_from = state_q == SH0 ? 32'hFFFFFFFF : crc_q;
`ifdef SEPIA_EDGE_FORM
`include "sepia_crc32_bytes.vh"
  reg  [63:0]      rx_data64;  // the link word for the step, zero-extended
`else
  wire [31:0]      crc_next;
  sepia_crc32 #(.DataWidth(PixW)) u_crc (
    .crc_i  (crc_from),
    .data_i (rx_tdata_i),
    .crc_o  (crc_next)
  );
`endif

  assign rx_tready_o = 1'b1;

  // The receive side's next state: read at the edge only (sepia_edge.vh), so Verilated
  // models take it and the CRC step there, once a cycle, not on every eval.
  /* verilator lint_off BLKSEQ */
  `SEPIA_NEXT_STATE(clk_i) begin
    state_d = state_q;
    crc_d   = crc_q;
    cnt_d   = cnt_q;
    bad_d   = bad_q;
    ovf_d   = ovf_q;
    kind_d  = kind_q;
    frame_d = frame_q;
    tile_d  = tile_q;
    len_d   = len_q;
    src_d   = src_q;
    seq_d   = seq_q;
    finish  = ENone;
    commit  = 1'b0;
    dup     = 1'b0;
    wr_en   = 1'b0;
    if (fire) begin
`ifdef SEPIA_EDGE_FORM
      rx_data64 = 64'd0;
      rx_data64[PixW-1:0] = rx_tdata_i;
      crc_d = sepia_crc32_bytes(crc_from, rx_data64, PixW / 8);
`else
      crc_d = crc_next;
`endif
      case (state_q)
        SH0: begin
          ovf_d = {{(32 - CntW){1'b0}}, full_q} == Slots;
          bad_d = w_lo[31:24] != Magic || w_lo[15:8] != cfg_node_id_i || w_lo[7:0] != Version ||
                  !w_hi_zero;
          cnt_d = 16'd0;
          src_d = w_lo[23:16];
          seq_d = {`SEPIA_SEQ_W{1'b0}};
          if (rx_tlast_i) finish = ovf_d ? EOverflow : bad_d ? EHeader : ELength;
          else state_d = SH1;
        end
        SH1: begin
          bad_d   = bad_q || !w_hi_zero;
          // version 2: [31:24] sequence number, [23:0] frame id
          seq_d   = w_lo[31:32-`SEPIA_SEQ_W];
          frame_d = {{`SEPIA_SEQ_W{1'b0}}, w_lo[31-`SEPIA_SEQ_W:0]};
          if (rx_tlast_i) finish = ovf_q ? EOverflow : bad_d ? EHeader : ELength;
          else state_d = SH2;
        end
        SH2: begin
          tile_d = w_lo[31:16];
          len_d  = w_lo[15:0];
          bad_d  = bad_q || !w_hi_zero || w_lo[15:0] != cfg_tile_words_i ||
                   w_lo[15:0] == 16'd0 || {16'd0, w_lo[15:0]} > SlotWords;
          if (rx_tlast_i) begin
            finish = ovf_q ? EOverflow : bad_d ? EHeader : ELength;
          end else if (ovf_q || bad_d) begin
            kind_d  = ovf_q ? EOverflow : EHeader;
            state_d = SSkip;
          end else begin
            state_d = SPay;
          end
        end
        SPay: begin
          wr_en = 1'b1;
          cnt_d = cnt_q + 16'd1;
          if (rx_tlast_i) finish = ELength;
          else if (cnt_d == len_q) state_d = SCrc;
        end
        SCrc: begin
          if (!rx_tlast_i) begin
            kind_d  = ELength;
            state_d = SSkip;
          end else if (!w_hi_zero || w_lo != ~crc_q) begin
            finish = ECrc;
          end else begin
            dup = last_v_q && last_src_q == src_q && last_seq_q == seq_q &&
                  last_frame_q == frame_q[23:0] && last_tile_q == tile_q;
            commit  = !dup;
            state_d = SH0;
          end
        end
        default: begin  // SSkip
          if (rx_tlast_i) finish = kind_q;
        end
      endcase
      if (finish != ENone) state_d = SH0;
    end
    drop = (finish != ENone && finish != EOverflow) || dup;
  end
  /* verilator lint_on BLKSEQ */

  // ---- buffer ----
  reg [PixW-1:0]     mem [0:Slots*SlotWords-1];
  reg [32*Slots-1:0] slot_frame_q;
  reg [16*Slots-1:0] slot_tile_q;
  reg [16*Slots-1:0] slot_len_q;
  reg [SlotW-1:0]    rslot_q, rslot_d;
  reg [OffW-1:0]     roff_q, roff_d;
  reg [PixW-1:0]     rdata_q;

  wire [15:0] head_len  = slot_len_q[16*rslot_q +: 16];
  wire        head_last = {{(16 - OffW){1'b0}}, roff_q} == head_len - 16'd1;
  wire        out_fire  = out_valid_o && out_ready_i;
  wire        freed     = out_fire && head_last;

  always @(*) begin
    rslot_d = rslot_q;
    roff_d  = roff_q;
    if (out_fire) begin
      if (head_last) begin
        rslot_d = rslot_q + {{(SlotW - 1){1'b0}}, 1'b1};
        roff_d  = {OffW{1'b0}};
      end else begin
        roff_d = roff_q + {{(OffW - 1){1'b0}}, 1'b1};
      end
    end
  end

  // The read address runs one step ahead, so rdata_q always holds the word at rslot_q/roff_q.
  always @(posedge clk_i) begin
    if (wr_en) mem[{wslot_q, cnt_q[OffW-1:0]}] <= rx_tdata_i;
    rdata_q <= mem[{rslot_d, roff_d}];
  end

  always @(posedge clk_i) begin
    if (commit) begin
      slot_frame_q[32*wslot_q +: 32] <= frame_q;
      slot_tile_q[16*wslot_q +: 16]  <= tile_q;
      slot_len_q[16*wslot_q +: 16]   <= len_q;
    end
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q       <= SH0;
      wslot_q       <= {SlotW{1'b0}};
      rslot_q       <= {SlotW{1'b0}};
      roff_q        <= {OffW{1'b0}};
      full_q        <= {CntW{1'b0}};
      credit_pend_q <= 4'd0;
      ev_good_o     <= 1'b0;
      ev_overflow_o <= 1'b0;
      ev_header_o   <= 1'b0;
      ev_length_o   <= 1'b0;
      ev_crc_o      <= 1'b0;
      ev_dup_o      <= 1'b0;
      ans_valid_o   <= 1'b0;
      ans_nack_o    <= 1'b0;
      ans_seq_o     <= {`SEPIA_SEQ_W{1'b0}};
      last_v_q      <= 1'b0;
    end else begin
      state_q       <= state_d;
      rslot_q       <= rslot_d;
      roff_q        <= roff_d;
      if (commit) wslot_q <= wslot_q + {{(SlotW - 1){1'b0}}, 1'b1};
      full_q        <= full_q + {{(CntW - 1){1'b0}}, commit} - {{(CntW - 1){1'b0}}, freed};
      credit_pend_q <= credit_pend_q + {3'd0, drop} + {3'd0, freed} -
                       {3'd0, credit_pend_q != 4'd0};
      ev_good_o     <= commit;
      ev_overflow_o <= finish == EOverflow;
      ev_header_o   <= finish == EHeader;
      ev_length_o   <= finish == ELength;
      ev_crc_o      <= finish == ECrc;
      ev_dup_o      <= dup;
      ans_valid_o   <= commit || dup || finish != ENone;
      ans_nack_o    <= finish != ENone;
      ans_seq_o     <= seq_d;
      if (commit) last_v_q <= 1'b1;
    end
  end

  always @(posedge clk_i) begin
    crc_q   <= crc_d;
    cnt_q   <= cnt_d;
    bad_q   <= bad_d;
    ovf_q   <= ovf_d;
    kind_q  <= kind_d;
    frame_q <= frame_d;
    tile_q  <= tile_d;
    len_q   <= len_d;
    src_q   <= src_d;
    seq_q   <= seq_d;
    if (commit) begin
      last_src_q   <= src_q;
      last_seq_q   <= seq_q;
      last_frame_q <= frame_q[23:0];
      last_tile_q  <= tile_q;
    end
  end

  assign rx_credit_o = credit_pend_q != 4'd0;
  assign out_valid_o = full_q != {CntW{1'b0}};
  assign out_data_o  = rdata_q;
  assign out_last_o  = head_last;
  assign out_frame_o = slot_frame_q[32*rslot_q +: 32];
  assign out_tile_o  = slot_tile_q[16*rslot_q +: 16];
  // Assertions (sepia_assert.vh): the output stream's handshake; never more published
  // tiles than slots, nor more credits owed than slots (the link has no tready to check:
  // it is always high).
  `SEPIA_ASSERT_STREAM(u_check_out, clk_i, rst_ni, out_valid_o, out_ready_i,
                       ({out_data_o, out_last_o, out_frame_o, out_tile_o}))
  `SEPIA_ASSERT_AT(slots_in_range, full_q <= Slots[CntW-1:0], clk_i, rst_ni)
  `SEPIA_ASSERT_AT(credits_owed_in_range, {28'd0, credit_pend_q} <= Slots, clk_i, rst_ni)
endmodule
`default_nettype wire
