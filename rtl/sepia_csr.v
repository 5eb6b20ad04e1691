`default_nettype none
`include "sepia_defs.vh"
// sepia_csr: the board's control and status registers on a simple register bus (word
// addresses; a write when csr_we_i is high at the clock edge; csr_rdata_o is the register
// at csr_addr_i, combinationally). The map (addresses and fields: rtl/sepia_defs.vh; the
// C++ names: drivers/board_driver.h csr::):
//   0 CTRL        W  bit0 start frame, bit1 network end (no more network tiles this
//                    frame), bit2 clear the status counters; reads 0
//   1 OP          RW [4:0] operator (golden::BlendOp code), [8] local in front
//   2 NODE        RW [7:0] this board's node id, [15:8] next hop (packet destination)
//   3 FRAME       RW frame id
//   4 TILE_WORDS  RW [15:0] pixels a tile
//   5 TILE_IDS    RW [15:0] tile ids of the frame are 0 .. TILE_IDS-1
//   6 TILE_COUNT  RW [15:0] network tiles expected, [31:16] local tiles expected
//   7 STATUS      R  bit0 frame active, bit1 frame done, [7:4] tx credits
//   8.. counters  R  (32 bits, wrapping): 8 net tiles in (good packets), 9 tiles out
//                    (packets sent), 10 CRC errors, 11 header errors, 12 length errors,
//                    13 rx overflows, 14 rx drops (all four), 15 stale tiles, 16 network
//                    tiles out of order / duplicate / out of range, 17 local tiles out of
//                    order / out of range, 18 blended tiles, 19 network tiles passed,
//                    20 local tiles passed, 21 tx stall cycles (tvalid && !tready),
//                    22 credit wait cycles (a tile ready, no credit), 23 cycles,
//                    24 frames done, 25 ACKs sent, 26 NACKs sent, 27 duplicates
//                    dropped (a resend of the last packet accepted, ACKed again)
// Configuration registers hold their value through a frame: write them, then CTRL.start.
// Latency: a write takes effect the next cycle. Reset (rst_ni low, synchronous) clears
// every register and counter.
module sepia_csr (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire [`SEPIA_CSR_ADDR_W-1:0] csr_addr_i,
  input  wire [`SEPIA_CSR_DATA_W-1:0] csr_wdata_i,
  input  wire                         csr_we_i,
  output reg  [`SEPIA_CSR_DATA_W-1:0] csr_rdata_o,
  // configuration out
  output wire                         start_o,
  output wire                         net_end_o,
  output reg  [`SEPIA_OP_W-1:0]       cfg_op_o,
  output reg                          cfg_local_front_o,
  output reg  [`SEPIA_NODE_W-1:0]     cfg_node_id_o,
  output reg  [`SEPIA_NODE_W-1:0]     cfg_next_hop_o,
  output reg  [`SEPIA_FRAME_W-1:0]    cfg_frame_o,
  output reg  [`SEPIA_LEN_W-1:0]      cfg_tile_words_o,
  output reg  [`SEPIA_TILE_W-1:0]     cfg_tile_ids_o,
  output reg  [`SEPIA_TILE_W-1:0]     cfg_net_tiles_o,
  output reg  [`SEPIA_TILE_W-1:0]     cfg_local_tiles_o,
  // status in
  input  wire                         frame_active_i,
  input  wire                         frame_done_i,
  input  wire [`SEPIA_CREDIT_W-1:0]   tx_credits_i,
  input  wire        ev_net_in_i,
  input  wire        ev_tile_out_i,
  input  wire        ev_crc_i,
  input  wire        ev_header_i,
  input  wire        ev_length_i,
  input  wire        ev_overflow_i,
  input  wire        ev_stale_i,
  input  wire        ev_net_bad_i,
  input  wire        ev_local_bad_i,
  input  wire        ev_blend_i,
  input  wire        ev_pass_net_i,
  input  wire        ev_pass_local_i,
  input  wire        ev_tx_stall_i,
  input  wire        ev_credit_wait_i,
  input  wire        ev_ack_i,
  input  wire        ev_nack_i,
  input  wire        ev_dup_i
);
  localparam integer NumCounters = `SEPIA_CSR_COUNTERS;
  // (no more localparams than these: the traced board's FST keeps its signal set)
  localparam [`SEPIA_CSR_ADDR_W-1:0] CntEnd = `SEPIA_CSR_NET_IN + `SEPIA_CSR_COUNTERS;

  wire ctrl_we = csr_we_i && csr_addr_i == `SEPIA_CSR_CTRL;
  assign start_o   = ctrl_we && csr_wdata_i[`SEPIA_CTRL_START_BIT];
  assign net_end_o = ctrl_we && csr_wdata_i[`SEPIA_CTRL_NET_END_BIT];
  wire clear = ctrl_we && csr_wdata_i[`SEPIA_CTRL_CLEAR_BIT];

  reg         done_q;
  wire        frame_done_rise = frame_done_i && !done_q;
  // Counter k counts event ev[k] and reads at SEPIA_CSR_NET_IN + k: each event at its
  // address.
  wire [NumCounters-1:0] ev /* verilator split_var */;
  assign ev[`SEPIA_CSR_NET_IN - `SEPIA_CSR_NET_IN]             = ev_net_in_i;
  assign ev[`SEPIA_CSR_TILES_OUT - `SEPIA_CSR_NET_IN]          = ev_tile_out_i;
  assign ev[`SEPIA_CSR_CRC_ERRORS - `SEPIA_CSR_NET_IN]         = ev_crc_i;
  assign ev[`SEPIA_CSR_HEADER_ERRORS - `SEPIA_CSR_NET_IN]      = ev_header_i;
  assign ev[`SEPIA_CSR_LENGTH_ERRORS - `SEPIA_CSR_NET_IN]      = ev_length_i;
  assign ev[`SEPIA_CSR_OVERFLOWS - `SEPIA_CSR_NET_IN]          = ev_overflow_i;
  assign ev[`SEPIA_CSR_RX_DROPS - `SEPIA_CSR_NET_IN]           =
      ev_overflow_i || ev_header_i || ev_length_i || ev_crc_i;
  assign ev[`SEPIA_CSR_STALE - `SEPIA_CSR_NET_IN]              = ev_stale_i;
  assign ev[`SEPIA_CSR_NET_BAD - `SEPIA_CSR_NET_IN]            = ev_net_bad_i;
  assign ev[`SEPIA_CSR_LOCAL_BAD - `SEPIA_CSR_NET_IN]          = ev_local_bad_i;
  assign ev[`SEPIA_CSR_BLENDED - `SEPIA_CSR_NET_IN]            = ev_blend_i;
  assign ev[`SEPIA_CSR_PASS_NET - `SEPIA_CSR_NET_IN]           = ev_pass_net_i;
  assign ev[`SEPIA_CSR_PASS_LOCAL - `SEPIA_CSR_NET_IN]         = ev_pass_local_i;
  assign ev[`SEPIA_CSR_TX_STALL_CYCLES - `SEPIA_CSR_NET_IN]    = ev_tx_stall_i;
  assign ev[`SEPIA_CSR_CREDIT_WAIT_CYCLES - `SEPIA_CSR_NET_IN] = ev_credit_wait_i;
  assign ev[`SEPIA_CSR_CYCLES - `SEPIA_CSR_NET_IN]             = 1'b1;
  assign ev[`SEPIA_CSR_FRAMES_DONE - `SEPIA_CSR_NET_IN]        = frame_done_rise;
  assign ev[`SEPIA_CSR_ACKS_SENT - `SEPIA_CSR_NET_IN]          = ev_ack_i;
  assign ev[`SEPIA_CSR_NACKS_SENT - `SEPIA_CSR_NET_IN]         = ev_nack_i;
  assign ev[`SEPIA_CSR_DUPLICATES - `SEPIA_CSR_NET_IN]         = ev_dup_i;
  reg [32*NumCounters-1:0] cnt_q;

  // Two forms of the same counters. A Verilated model (VERILATOR) gets one always block a
  // counter, and ev split into its bits (split_var): as one loop over one 20-bit ev, the
  // model packed ev from its 20 events and walked it on every eval, about 6% of the over
  // build's instructions a cycle (bench/README.md, "Profile of the board top"). yosys
  // keeps the loop: abc mapped the per-counter form to 135 more LUTs (4595 against 4460 at
  // 8 bits, scripts/synth_report.sh), the same registers.
`ifdef VERILATOR
  genvar g;
  /* verilator lint_off BLKSEQ */
  for (g = 0; g < NumCounters; g = g + 1) begin : g_cnt
    always @(posedge clk_i) begin
      if (!rst_ni || clear) cnt_q[32*g +: 32] = 32'd0;
      else if (ev[g]) cnt_q[32*g +: 32] = cnt_q[32*g +: 32] + 32'd1;
    end
  end
  /* verilator lint_on BLKSEQ */
`else
  integer i;
  always @(posedge clk_i) begin
    if (!rst_ni || clear) begin
      cnt_q <= {(32 * NumCounters){1'b0}};
    end else begin
      for (i = 0; i < NumCounters; i = i + 1) begin
        if (ev[i]) cnt_q[32*i +: 32] <= cnt_q[32*i +: 32] + 32'd1;
      end
    end
  end
`endif

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      done_q            <= 1'b0;
      cfg_op_o          <= `SEPIA_OP_OVER;
      cfg_local_front_o <= 1'b0;
      cfg_node_id_o     <= 8'd0;
      cfg_next_hop_o    <= 8'd0;
      cfg_frame_o       <= 32'd0;
      cfg_tile_words_o  <= 16'd0;
      cfg_tile_ids_o    <= 16'd0;
      cfg_net_tiles_o   <= 16'd0;
      cfg_local_tiles_o <= 16'd0;
    end else begin
      done_q <= frame_done_i;
      if (csr_we_i) begin
        case (csr_addr_i)
          `SEPIA_CSR_OP: begin
            cfg_op_o          <= csr_wdata_i[`SEPIA_OP_W-1:0];
            cfg_local_front_o <= csr_wdata_i[`SEPIA_OP_FRONT_BIT];
          end
          `SEPIA_CSR_NODE: begin
            cfg_node_id_o  <= csr_wdata_i[`SEPIA_NODE_W-1:0];
            cfg_next_hop_o <= csr_wdata_i[`SEPIA_NODE_HOP_LSB +: `SEPIA_NODE_W];
          end
          `SEPIA_CSR_FRAME:      cfg_frame_o      <= csr_wdata_i[`SEPIA_FRAME_W-1:0];
          `SEPIA_CSR_TILE_WORDS: cfg_tile_words_o <= csr_wdata_i[`SEPIA_LEN_W-1:0];
          `SEPIA_CSR_TILE_IDS:   cfg_tile_ids_o   <= csr_wdata_i[`SEPIA_TILE_W-1:0];
          `SEPIA_CSR_TILE_COUNT: begin
            cfg_net_tiles_o   <= csr_wdata_i[`SEPIA_TILE_W-1:0];
            cfg_local_tiles_o <= csr_wdata_i[`SEPIA_COUNT_LOCAL_LSB +: `SEPIA_TILE_W];
          end
          default: ;
        endcase
      end
    end
  end

  // Read-back: each field at the bit position the map gives it, zeros elsewhere.
  always @(*) begin
    csr_rdata_o = {`SEPIA_CSR_DATA_W{1'b0}};
    case (csr_addr_i)
      `SEPIA_CSR_OP: begin
        csr_rdata_o[`SEPIA_OP_W-1:0]      = cfg_op_o;
        csr_rdata_o[`SEPIA_OP_FRONT_BIT] = cfg_local_front_o;
      end
      `SEPIA_CSR_NODE: begin
        csr_rdata_o[`SEPIA_NODE_W-1:0]                    = cfg_node_id_o;
        csr_rdata_o[`SEPIA_NODE_HOP_LSB +: `SEPIA_NODE_W] = cfg_next_hop_o;
      end
      `SEPIA_CSR_FRAME:      csr_rdata_o[`SEPIA_FRAME_W-1:0] = cfg_frame_o;
      `SEPIA_CSR_TILE_WORDS: csr_rdata_o[`SEPIA_LEN_W-1:0]   = cfg_tile_words_o;
      `SEPIA_CSR_TILE_IDS:   csr_rdata_o[`SEPIA_TILE_W-1:0]  = cfg_tile_ids_o;
      `SEPIA_CSR_TILE_COUNT: begin
        csr_rdata_o[`SEPIA_TILE_W-1:0]                       = cfg_net_tiles_o;
        csr_rdata_o[`SEPIA_COUNT_LOCAL_LSB +: `SEPIA_TILE_W] = cfg_local_tiles_o;
      end
      `SEPIA_CSR_STATUS: begin
        csr_rdata_o[`SEPIA_STATUS_ACTIVE_BIT]                       = frame_active_i;
        csr_rdata_o[`SEPIA_STATUS_DONE_BIT]                         = frame_done_i;
        csr_rdata_o[`SEPIA_STATUS_CREDITS_LSB +: `SEPIA_CREDIT_W] = tx_credits_i;
      end
      default: begin
        if (csr_addr_i >= `SEPIA_CSR_NET_IN && csr_addr_i < CntEnd)
          csr_rdata_o = cnt_q[32*(csr_addr_i - `SEPIA_CSR_NET_IN) +: 32];
      end
    endcase
  end
endmodule
`default_nettype wire
