`default_nettype none
`include "sepia_defs.vh"
// sepia_board_top: one Sepia-2 board, nominally clocked at 66 MHz.
//
//   network rx (AXI-Stream, credits) -> sepia_net_rx (CRC/header checks, Slots-tile
//   buffer) -> sepia_tile_align (pairs with the local tiles from host DMA) ->
//   sepia_blend_core (the frame's operator; pass-through tiles as op src) ->
//   sepia_depth_split (a depth pixel back to two words) ->
//   sepia_net_tx (packets with CRC to the next hop, credits) -> network tx (AXI-Stream)
//   sepia_csr: per-frame configuration and status counters on a register bus.
//
// Depth frames (OP = 16, depth compare; rtl/README.md): every pixel is two words, on the
// link (packet payloads), on the DMA stream (loc_data_i) and in the packets sent: its
// colour word, then its depth word (24-bit depth in bits [23:0], every other bit zero;
// smaller is nearer). TILE_WORDS and the packets' length count words, 2 x pixels, so a
// 16x16 tile with depth is 512 words: SlotWords. The aligner pairs the words of a blended
// tile into one pixel with its depths for the core (DepthWidth 25: bit 24 marks such a
// pixel, so that sepia_depth_split knows to send its depth word after it); tiles passed
// through alone go word by word, their depth words unchanged. Other frames are cycle for
// cycle as without depth.
// Latency: a tile's first pixel leaves Width + 3 cycles after the cycle both of its heads
// are present (one of decision, then the blend core's Width + 2; the 3 header words go
// out meanwhile, from 2 cycles after), given a credit and an idle transmitter; a depth
// frame's blended tile Width + 4 (its colour words wait a cycle for its depth words).
// Throughput: one link word a clock within a tile, so one pixel a clock, one pixel every
// two clocks in a depth frame; a packet costs its payload + 4 link words plus one cycle
// of decision. Reset (rst_ni low, synchronous, at least 2 cycles) empties every buffer
// and clears the CSRs; no frame is active until CTRL.start.
module sepia_board_top #(
  parameter integer Width     = 8,    // channel width in bits: 8, 12 or 16
  parameter integer SlotWords = 512,  // the rx buffer's tile size limit in words, a power of 2
  parameter integer Slots     = 2,    // rx buffer tiles = credits a sender holds
  // The blend core's operators (sepia_blend_core's OpMask): a board verilated with fewer
  // is cycle-exact on those it keeps and faster to simulate. Pass-through tiles use src.
  parameter [`SEPIA_OP_COUNT-1:0] OpMask = {`SEPIA_OP_COUNT{1'b1}}
) (
  input  wire               clk_i,
  input  wire               rst_ni,
  // register bus
  input  wire [`SEPIA_CSR_ADDR_W-1:0] csr_addr_i,
  input  wire [`SEPIA_CSR_DATA_W-1:0] csr_wdata_i,
  input  wire               csr_we_i,
  output wire [`SEPIA_CSR_DATA_W-1:0] csr_rdata_o,
  // network in
  input  wire               net_rx_tvalid_i,
  output wire               net_rx_tready_o,
  input  wire [4*Width-1:0] net_rx_tdata_i,
  input  wire               net_rx_tlast_i,
  output wire               net_rx_credit_o,
  // the receiver's answer to each packet (ACK, or NACK: ans_nack), a pulse, back to the
  // sender along the packet's path (like the credit return)
  output wire               net_rx_ans_valid_o,
  output wire               net_rx_ans_nack_o,
  output wire [`SEPIA_SEQ_W-1:0] net_rx_ans_seq_o,
  // network out
  output wire               net_tx_tvalid_o,
  input  wire               net_tx_tready_i,
  output wire [4*Width-1:0] net_tx_tdata_o,
  output wire               net_tx_tlast_o,
  input  wire               net_tx_credit_i,
  // local tiles from host DMA
  input  wire               loc_valid_i,
  output wire               loc_ready_o,
  input  wire [4*Width-1:0] loc_data_i,
  input  wire [`SEPIA_TILE_W-1:0] loc_tile_i,
  // frame done (CSR STATUS bit 1), for an interrupt
  output wire               frame_done_o
`ifdef VERILATOR
  ,
  // Verilated models only (yosys, so the FPGA build, has no such port): the DMA word
  // offered at the last rising edge was taken (loc_valid_i && loc_ready_o then). loc_ready_o
  // is the one output the C++ driver reads that follows inputs combinationally; with this
  // registered copy it learns from the edge's eval alone whether its word went, and skips
  // the clock's low-phase eval, a third of a bare cycle (drivers/board_driver.cpp).
  output reg                loc_taken_o
`endif
);
  localparam integer PixW = 4 * Width;
  localparam integer ZW   = 25;  // the core's depth: {a depth pixel, the 24-bit depth}

  wire        start, net_end, cfg_local_front;
  wire [`SEPIA_OP_W-1:0] cfg_op;
  wire [`SEPIA_NODE_W-1:0] cfg_node_id, cfg_next_hop;
  wire [`SEPIA_FRAME_W-1:0] cfg_frame;
  wire [`SEPIA_LEN_W-1:0] cfg_tile_words, cfg_tile_ids, cfg_net_tiles, cfg_local_tiles;
  wire        frame_active;
  wire [`SEPIA_CREDIT_W-1:0] tx_credits;

  wire            rxo_valid, rxo_ready, rxo_last;
  wire [PixW-1:0] rxo_data;
  wire [`SEPIA_FRAME_W-1:0] rxo_frame, rxo_frame_full;
  wire [`SEPIA_TILE_W-1:0] rxo_tile;
  wire ev_good, ev_overflow, ev_header, ev_length, ev_crc, ev_dup;
  wire [`SEPIA_SEQ_W-1:0] tx_seq;

  wire            bl_valid, bl_ready;
  wire [`SEPIA_OP_W-1:0] bl_op;
  wire [PixW-1:0] bl_src, bl_dst;
  wire            bl_pair;
  wire [23:0]     bl_src_z, bl_dst_z;
  wire            desc_valid, desc_ready;
  wire [`SEPIA_FRAME_W-1:0] desc_frame;
  wire [`SEPIA_TILE_W-1:0] desc_tile, desc_len;
  wire [`SEPIA_NODE_W-1:0] desc_dst;
  wire ev_blend, ev_pass_net, ev_pass_local, ev_stale, ev_net_bad, ev_local_bad;

  wire            co_valid, co_ready;  // the core's output
  wire [PixW-1:0] co_data;
  wire [ZW-1:0]   co_depth;
  wire            px_valid, px_ready;  // to the transmitter: words
  wire [PixW-1:0] px_data;
  wire            ev_sent, ev_tx_stall, ev_credit_wait;

  sepia_csr u_csr (
    .clk_i             (clk_i),
    .rst_ni            (rst_ni),
    .csr_addr_i        (csr_addr_i),
    .csr_wdata_i       (csr_wdata_i),
    .csr_we_i          (csr_we_i),
    .csr_rdata_o       (csr_rdata_o),
    .start_o           (start),
    .net_end_o         (net_end),
    .cfg_op_o          (cfg_op),
    .cfg_local_front_o (cfg_local_front),
    .cfg_node_id_o     (cfg_node_id),
    .cfg_next_hop_o    (cfg_next_hop),
    .cfg_frame_o       (cfg_frame),
    .cfg_tile_words_o  (cfg_tile_words),
    .cfg_tile_ids_o    (cfg_tile_ids),
    .cfg_net_tiles_o   (cfg_net_tiles),
    .cfg_local_tiles_o (cfg_local_tiles),
    .frame_active_i    (frame_active),
    .frame_done_i      (frame_done_o),
    .tx_credits_i      (tx_credits),
    .ev_net_in_i       (ev_good),
    .ev_tile_out_i     (ev_sent),
    .ev_crc_i          (ev_crc),
    .ev_header_i       (ev_header),
    .ev_length_i       (ev_length),
    .ev_overflow_i     (ev_overflow),
    .ev_stale_i        (ev_stale),
    .ev_net_bad_i      (ev_net_bad),
    .ev_local_bad_i    (ev_local_bad),
    .ev_blend_i        (ev_blend),
    .ev_pass_net_i     (ev_pass_net),
    .ev_pass_local_i   (ev_pass_local),
    .ev_tx_stall_i     (ev_tx_stall),
    .ev_credit_wait_i  (ev_credit_wait),
    .ev_ack_i          (net_rx_ans_valid_o && !net_rx_ans_nack_o),
    .ev_nack_i         (net_rx_ans_valid_o && net_rx_ans_nack_o),
    .ev_dup_i          (ev_dup)
  );

  sepia_net_rx #(
    .Width     (Width),
    .SlotWords (SlotWords),
    .Slots     (Slots)
  ) u_rx (
    .clk_i            (clk_i),
    .rst_ni           (rst_ni),
    .cfg_node_id_i    (cfg_node_id),
    .cfg_tile_words_i (cfg_tile_words),
    .rx_tvalid_i      (net_rx_tvalid_i),
    .rx_tready_o      (net_rx_tready_o),
    .rx_tdata_i       (net_rx_tdata_i),
    .rx_tlast_i       (net_rx_tlast_i),
    .rx_credit_o      (net_rx_credit_o),
    .out_valid_o      (rxo_valid),
    .out_ready_i      (rxo_ready),
    .out_data_o       (rxo_data),
    .out_last_o       (rxo_last),
    .out_frame_o      (rxo_frame),
    .out_tile_o       (rxo_tile),
    .ev_good_o        (ev_good),
    .ev_overflow_o    (ev_overflow),
    .ev_header_o      (ev_header),
    .ev_length_o      (ev_length),
    .ev_crc_o         (ev_crc),
    .ev_dup_o         (ev_dup),
    .ans_valid_o      (net_rx_ans_valid_o),
    .ans_nack_o       (net_rx_ans_nack_o),
    .ans_seq_o        (net_rx_ans_seq_o)
  );

  // A packet carries its frame id's low 24 bits: the full id is the one nearest the
  // configured frame with those bits (within 2^23 frames either way), so the aligner's
  // modulo-2^32 comparison (stale, current, later) holds across every wrap.
  wire [`SEPIA_WIRE_FRAME_W-1:0] rxo_frame_delta =
      rxo_frame[`SEPIA_WIRE_FRAME_W-1:0] - cfg_frame[`SEPIA_WIRE_FRAME_W-1:0];
  assign rxo_frame_full = cfg_frame + {{(`SEPIA_FRAME_W - `SEPIA_WIRE_FRAME_W)
                                         {rxo_frame_delta[`SEPIA_WIRE_FRAME_W-1]}},
                                       rxo_frame_delta};
  wire unused_rxo_frame_hi = ^rxo_frame[`SEPIA_FRAME_W-1:`SEPIA_WIRE_FRAME_W];

  sepia_tile_align #(
    .Width (Width),
    .Pairs (OpMask[`SEPIA_OP_DEPTH] ? 1 : 0)  // depth pixels paired only if the core has depth
  ) u_align (
    .clk_i             (clk_i),
    .rst_ni            (rst_ni),
    .start_i           (start),
    .net_end_i         (net_end),
    .cfg_frame_i       (cfg_frame),
    .cfg_op_i          (cfg_op),
    .cfg_next_hop_i    (cfg_next_hop),
    .cfg_local_front_i (cfg_local_front),
    .cfg_tile_ids_i    (cfg_tile_ids),
    .cfg_net_tiles_i   (cfg_net_tiles),
    .cfg_local_tiles_i (cfg_local_tiles),
    .cfg_tile_words_i  (cfg_tile_words),
    .net_valid_i       (rxo_valid),
    .net_ready_o       (rxo_ready),
    .net_data_i        (rxo_data),
    .net_last_i        (rxo_last),
    .net_frame_i       (rxo_frame_full),
    .net_tile_i        (rxo_tile),
    .loc_valid_i       (loc_valid_i),
    .loc_ready_o       (loc_ready_o),
    .loc_data_i        (loc_data_i),
    .loc_tile_i        (loc_tile_i),
    .bl_valid_o        (bl_valid),
    .bl_ready_i        (bl_ready),
    .bl_op_o           (bl_op),
    .bl_src_o          (bl_src),
    .bl_dst_o          (bl_dst),
    .bl_pair_o         (bl_pair),
    .bl_src_z_o        (bl_src_z),
    .bl_dst_z_o        (bl_dst_z),
    .desc_valid_o      (desc_valid),
    .desc_ready_i      (desc_ready),
    .desc_frame_o      (desc_frame),
    .desc_tile_o       (desc_tile),
    .desc_len_o        (desc_len),
    .desc_dst_o        (desc_dst),
    .frame_active_o    (frame_active),
    .frame_done_o      (frame_done_o),
    .ev_blend_o        (ev_blend),
    .ev_pass_net_o     (ev_pass_net),
    .ev_pass_local_o   (ev_pass_local),
    .ev_stale_o        (ev_stale),
    .ev_net_bad_o      (ev_net_bad),
    .ev_local_bad_o    (ev_local_bad)
  );

  sepia_blend_core #(
    .Width      (Width),
    .DepthWidth (ZW),
    .OpMask     (OpMask)
  ) u_blend (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .in_valid_i     (bl_valid),
    .in_ready_o     (bl_ready),
    .in_op_i        (bl_op),
    .in_src_i       (bl_src),
    .in_src_depth_i ({bl_pair, bl_src_z}),
    .in_dst_i       (bl_dst),
    .in_dst_depth_i ({bl_pair, bl_dst_z}),
    .out_valid_o    (co_valid),
    .out_ready_i    (co_ready),
    .out_data_o     (co_data),
    .out_depth_o    (co_depth)
  );

  // Out depth = min of the two: bit 24 stays set for a depth pixel (both had it), and is
  // clear for every other (neither had it).
  sepia_depth_split #(.Width(Width)) u_split (
    .clk_i       (clk_i),
    .rst_ni      (rst_ni),
    .in_valid_i  (co_valid),
    .in_ready_o  (co_ready),
    .in_data_i   (co_data),
    .in_pair_i   (co_depth[24]),
    .in_depth_i  (co_depth[23:0]),
    .out_valid_o (px_valid),
    .out_ready_i (px_ready),
    .out_data_o  (px_data)
  );

  sepia_net_tx #(
    .Width   (Width),
    .Credits (Slots)
  ) u_tx (
    .clk_i          (clk_i),
    .rst_ni         (rst_ni),
    .cfg_node_id_i  (cfg_node_id),
    .desc_valid_i   (desc_valid),
    .desc_ready_o   (desc_ready),
    .desc_frame_i   (desc_frame),
    .desc_tile_i    (desc_tile),
    .desc_len_i     (desc_len),
    .desc_dst_i     (desc_dst),
    .px_valid_i     (px_valid),
    .px_ready_o     (px_ready),
    .px_data_i      (px_data),
    .tx_tvalid_o    (net_tx_tvalid_o),
    .tx_tready_i    (net_tx_tready_i),
    .tx_tdata_o     (net_tx_tdata_o),
    .tx_tlast_o     (net_tx_tlast_o),
    .tx_credit_i    (net_tx_credit_i),
    .credits_o      (tx_credits),
    .seq_o          (tx_seq),
    .ev_sent_o        (ev_sent),
    .ev_stall_o       (ev_tx_stall),
    .ev_credit_wait_o (ev_credit_wait)
  );

`ifdef VERILATOR
  always @(posedge clk_i) loc_taken_o <= loc_valid_i && loc_ready_o;
`endif

  // The transmitter's sequence number is for the waveforms (the packets carry it).
  wire unused = ^tx_seq;
endmodule
`default_nettype wire
