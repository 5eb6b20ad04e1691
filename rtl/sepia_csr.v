`default_nettype none
// sepia_csr: the board's control and status registers on a simple register bus (word
// addresses; a write when csr_we_i is high at the clock edge; csr_rdata_o is the register
// at csr_addr_i, combinationally). The map (systemc/board_driver.h names them):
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
//                    24 frames done
// Configuration registers hold their value through a frame: write them, then CTRL.start.
// Latency: a write takes effect the next cycle. Reset (rst_ni low, synchronous) clears
// every register and counter.
module sepia_csr (
  input  wire        clk_i,
  input  wire        rst_ni,
  input  wire [7:0]  csr_addr_i,
  input  wire [31:0] csr_wdata_i,
  input  wire        csr_we_i,
  output reg  [31:0] csr_rdata_o,
  // configuration out
  output wire        start_o,
  output wire        net_end_o,
  output reg  [4:0]  cfg_op_o,
  output reg         cfg_local_front_o,
  output reg  [7:0]  cfg_node_id_o,
  output reg  [7:0]  cfg_next_hop_o,
  output reg  [31:0] cfg_frame_o,
  output reg  [15:0] cfg_tile_words_o,
  output reg  [15:0] cfg_tile_ids_o,
  output reg  [15:0] cfg_net_tiles_o,
  output reg  [15:0] cfg_local_tiles_o,
  // status in
  input  wire        frame_active_i,
  input  wire        frame_done_i,
  input  wire [3:0]  tx_credits_i,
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
  input  wire        ev_credit_wait_i
);
  localparam integer NumCounters = 17;  // addresses 8 .. 24
  localparam [7:0] CntEnd = 8'd25;

  wire ctrl_we = csr_we_i && csr_addr_i == 8'd0;
  assign start_o   = ctrl_we && csr_wdata_i[0];
  assign net_end_o = ctrl_we && csr_wdata_i[1];
  wire clear = ctrl_we && csr_wdata_i[2];

  reg         done_q;
  wire        frame_done_rise = frame_done_i && !done_q;
  wire [NumCounters-1:0] ev = {frame_done_rise, 1'b1, ev_credit_wait_i, ev_tx_stall_i,
                               ev_pass_local_i, ev_pass_net_i, ev_blend_i, ev_local_bad_i,
                               ev_net_bad_i, ev_stale_i,
                               ev_overflow_i || ev_header_i || ev_length_i || ev_crc_i,
                               ev_overflow_i, ev_length_i, ev_header_i, ev_crc_i,
                               ev_tile_out_i, ev_net_in_i};
  reg [32*NumCounters-1:0] cnt_q;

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

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      done_q            <= 1'b0;
      cfg_op_o          <= 5'd3;  // over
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
          8'd1: begin
            cfg_op_o          <= csr_wdata_i[4:0];
            cfg_local_front_o <= csr_wdata_i[8];
          end
          8'd2: begin
            cfg_node_id_o  <= csr_wdata_i[7:0];
            cfg_next_hop_o <= csr_wdata_i[15:8];
          end
          8'd3: cfg_frame_o      <= csr_wdata_i;
          8'd4: cfg_tile_words_o <= csr_wdata_i[15:0];
          8'd5: cfg_tile_ids_o   <= csr_wdata_i[15:0];
          8'd6: begin
            cfg_net_tiles_o   <= csr_wdata_i[15:0];
            cfg_local_tiles_o <= csr_wdata_i[31:16];
          end
          default: ;
        endcase
      end
    end
  end

  always @(*) begin
    case (csr_addr_i)
      8'd1:    csr_rdata_o = {23'd0, cfg_local_front_o, 3'd0, cfg_op_o};
      8'd2:    csr_rdata_o = {16'd0, cfg_next_hop_o, cfg_node_id_o};
      8'd3:    csr_rdata_o = cfg_frame_o;
      8'd4:    csr_rdata_o = {16'd0, cfg_tile_words_o};
      8'd5:    csr_rdata_o = {16'd0, cfg_tile_ids_o};
      8'd6:    csr_rdata_o = {cfg_local_tiles_o, cfg_net_tiles_o};
      8'd7:    csr_rdata_o = {24'd0, tx_credits_i, 2'd0, frame_done_i, frame_active_i};
      default: begin
        if (csr_addr_i >= 8'd8 && csr_addr_i < CntEnd)
          csr_rdata_o = cnt_q[32*(csr_addr_i - 8'd8) +: 32];
        else
          csr_rdata_o = 32'd0;
      end
    endcase
  end
endmodule
`default_nettype wire
