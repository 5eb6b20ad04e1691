`default_nettype none
`include "sepia_assert.vh"
`include "sepia_defs.vh"
// sepia_tile_align: pairs the tiles arriving from the network (checked by sepia_net_rx)
// with the local tiles arriving by DMA from the host, for the frame configured in the
// CSRs, and feeds the blend core one pixel pair a clock with the operator to apply.
//
// Both streams carry each frame's tiles in ascending tile id order (every board emits in
// that order, so the order holds down the pipeline). The aligner merges them:
//   network tile id == local tile id: blend (cfg_op_i; src/dst by cfg_local_front_i);
//   the smaller id of the two, or the only stream not yet finished: passed through alone
//   (op src), so tiles with no local data and local tiles the network did not bring
//   both go on.
// A stream is finished when it has given its configured count of tiles for the frame
// (cfg_net_tiles_i, cfg_local_tiles_i), or, for the network, when its buffer is empty
// after net_end_i (the host's way to close a frame whose network tiles were lost: tiles
// already received still count). Finished stays finished: a network tile of the frame
// that arrives after that is late and dropped, counted as net_bad (a local tile of its id
// may have been passed alone already; taking it too would send the id twice).
// frame_done_o = both finished and the last tile wholly issued to the core.
// Never mis-paired: a network tile of an older frame (stale), one whose id is not above
// the last taken (duplicate or out of order), out of range (>= cfg_tile_ids_i) or beyond
// the frame's count is dropped and counted; likewise a local tile that is out of order or
// out of range. A network tile of a later frame waits for start_i of its frame.
// Each tile's descriptor carries the frame's id, length and next hop as configured when
// the tile starts, and the tile keeps the operator and order it started with, so the host
// may configure the next frame once frame_done_o is up while this one drains.
// frame_done_o: both streams finished and the last tile wholly issued to the core.
// Depth frames (operator 16, depth compare): each pixel is two words on both streams, its
// colour word then its depth word (depth in bits [23:0], every other bit zero), and
// cfg_tile_words_i counts words, so it must be even. A blended tile pairs them: the
// colour words are held a clock, then the pixel goes to the core with both depths and
// bl_pair_o high (the core's output pixel is then split back into two words, the board
// top's sepia_depth_split). A tile passed through alone goes word by word (op src, depth
// words unchanged), as in any frame.
// Latency: a tile's first pixel goes out the cycle after both heads are seen (a cycle of
// decision between tiles; a depth frame's blended tile one cycle later, after its colour
// words). Throughput: one pixel a clock within a tile (one word a clock: in a depth
// frame's blended tile, one pixel every two clocks). Reset (rst_ni low, synchronous)
// leaves no frame active; start_i begins a frame and clears its state.
module sepia_tile_align #(
  parameter integer Width = 8,  // channel width in bits: 8, 12 or 16
  // 1: a depth frame's blended tiles are paired, as above. 0: the board has no depth
  // operator (sepia_board_top's OpMask without it: the over build), so no tile is; a tile
  // of operator 16 then blends word by word, to zero, as any operator the core lacks. The
  // depth test, on every cycle of a streaming tile, is then gone from a Verilated model
  // (bench/README.md, "Profile of the board top", 2026-12-22 11:00).
  parameter integer Pairs = 1
) (
  input  wire               clk_i,
  input  wire               rst_ni,
  // frame configuration (sepia_csr)
  input  wire               start_i,
  input  wire               net_end_i,
  input  wire [`SEPIA_FRAME_W-1:0] cfg_frame_i,
  input  wire [`SEPIA_OP_W-1:0] cfg_op_i,
  input  wire [`SEPIA_NODE_W-1:0] cfg_next_hop_i,
  input  wire               cfg_local_front_i,
  input  wire [`SEPIA_TILE_W-1:0] cfg_tile_ids_i,
  input  wire [`SEPIA_TILE_W-1:0] cfg_net_tiles_i,
  input  wire [`SEPIA_TILE_W-1:0] cfg_local_tiles_i,
  input  wire [`SEPIA_LEN_W-1:0] cfg_tile_words_i,
  // network tiles (sepia_net_rx)
  input  wire               net_valid_i,
  output reg                net_ready_o,
  input  wire [4*Width-1:0] net_data_i,
  input  wire               net_last_i,
  input  wire [`SEPIA_FRAME_W-1:0] net_frame_i,
  input  wire [`SEPIA_TILE_W-1:0] net_tile_i,
  // local tiles (host DMA): cfg_tile_words_i pixels a tile, loc_tile_i alongside
  input  wire               loc_valid_i,
  output reg                loc_ready_o,
  input  wire [4*Width-1:0] loc_data_i,
  input  wire [`SEPIA_TILE_W-1:0] loc_tile_i,
  // to the blend core
  output reg                bl_valid_o,
  input  wire               bl_ready_i,
  output reg  [`SEPIA_OP_W-1:0] bl_op_o,
  output reg  [4*Width-1:0] bl_src_o,
  output reg  [4*Width-1:0] bl_dst_o,
  output reg                bl_pair_o,   // a depth pixel: src/dst with depths (op 16)
  output reg  [23:0]        bl_src_z_o,  // their depths; 0 unless bl_pair_o
  output reg  [23:0]        bl_dst_z_o,
  // one descriptor a tile sent on (sepia_net_tx)
  output reg                desc_valid_o,
  input  wire               desc_ready_i,
  output wire [`SEPIA_FRAME_W-1:0] desc_frame_o,
  output reg  [`SEPIA_TILE_W-1:0] desc_tile_o,
  output wire [`SEPIA_LEN_W-1:0] desc_len_o,
  output wire [`SEPIA_NODE_W-1:0] desc_dst_o,
  // status and one-cycle event pulses
  output wire               frame_active_o,
  output wire               frame_done_o,
  output reg                ev_blend_o,
  output reg                ev_pass_net_o,
  output reg                ev_pass_local_o,
  output reg                ev_stale_o,
  output reg                ev_net_bad_o,
  output reg                ev_local_bad_o
);
  localparam integer PixW = 4 * Width;
  localparam [2:0] SIdle = 3'd0, SBlend = 3'd1, SPassNet = 3'd2, SPassLoc = 3'd3,
                   SDropNet = 3'd4, SDropLoc = 3'd5;
  localparam [`SEPIA_OP_W-1:0] OpSrc = `SEPIA_OP_SRC, OpDepth = `SEPIA_OP_DEPTH;

  // Parameter checks: a bad value stops verilator and yosys at elaboration (rtl/README.md).
  if (Width != 8 && Width != 12 && Width != 16) begin : g_check_width
    $error("sepia_tile_align: Width must be 8, 12 or 16");
  end
  if (Pairs != 0 && Pairs != 1) begin : g_check_pairs
    $error("sepia_tile_align: Pairs must be 0 or 1");
  end

  reg  [2:0]  state_q, state_d;
  reg         active_q;
  reg         net_end_q;
  reg         net_fin_q;  // finished by net_end_i: the buffer was empty after it
  reg  [15:0] net_cnt_q, loc_cnt_q;
  // A tile taken this frame: last_*_q holds its id. Equal to the count being nonzero,
  // but the flip-flops are cheaper: testing the counts instead cost 62 more LUTs for 2
  // fewer FFs at 8 bits (scripts/synth_report.sh, xc7).
  reg         net_seen_q, loc_seen_q;
  reg  [15:0] last_net_q, last_loc_q;
  reg  [15:0] word_q, word_d;
  reg  [4:0]  op_q;     // the operator and order of the tile being streamed,
  reg         front_q;  // latched at its start
  // A depth frame's blended tile: the pixel's colour words, held while its depth words come.
  reg  [4*Width-1:0] col_src_q, col_dst_q;
  wire        pair = Pairs != 0 && op_q == OpDepth;
  wire [4*Width-1:0] front_data = front_q ? loc_data_i : net_data_i;
  wire [4*Width-1:0] back_data  = front_q ? net_data_i : loc_data_i;

  // After net_end_i the network is finished once its buffer is empty.
  wire        net_count_done = net_cnt_q == cfg_net_tiles_i;
  wire        net_done = net_count_done || net_fin_q || (net_end_q && !net_valid_i);
  wire        loc_done = loc_cnt_q == cfg_local_tiles_i;
  wire [31:0] frame_diff = net_frame_i - cfg_frame_i;
  wire        n_stale = net_valid_i && frame_diff[31];
  wire        n_cur   = net_valid_i && frame_diff == 32'd0;
  wire        n_bad   = n_cur && (net_count_done || net_fin_q || net_tile_i >= cfg_tile_ids_i ||
                                  (net_seen_q && net_tile_i <= last_net_q));
  wire        n_ok    = n_cur && !n_bad;
  wire        l_live  = loc_valid_i && !loc_done;
  wire        l_bad   = l_live && (loc_tile_i >= cfg_tile_ids_i ||
                                   (loc_seen_q && loc_tile_i <= last_loc_q));
  wire        l_ok    = l_live && !l_bad;
  wire        loc_end = word_q == cfg_tile_words_i - 16'd1;

  assign desc_frame_o   = cfg_frame_i;
  assign desc_len_o     = cfg_tile_words_i;
  assign desc_dst_o     = cfg_next_hop_i;
  assign frame_active_o = active_q;
  assign frame_done_o   = active_q && net_done && loc_done && state_q == SIdle;

  always @(*) begin
    state_d         = state_q;
    word_d          = word_q;
    net_ready_o     = 1'b0;
    loc_ready_o     = 1'b0;
    bl_valid_o      = 1'b0;
    bl_op_o         = OpSrc;
    bl_src_o        = net_data_i;
    bl_dst_o        = {PixW{1'b0}};
    bl_pair_o       = 1'b0;
    bl_src_z_o      = 24'd0;
    bl_dst_z_o      = 24'd0;
    desc_valid_o    = 1'b0;
    desc_tile_o     = net_tile_i;
    ev_blend_o      = 1'b0;
    ev_pass_net_o   = 1'b0;
    ev_pass_local_o = 1'b0;
    ev_stale_o      = 1'b0;
    ev_net_bad_o    = 1'b0;
    ev_local_bad_o  = 1'b0;
    case (state_q)
      SIdle: begin
        word_d = 16'd0;
        if (active_q) begin
          if (n_stale || n_bad) begin
            state_d      = SDropNet;
            ev_stale_o   = n_stale;
            ev_net_bad_o = n_bad;
          end else if (l_bad) begin
            state_d        = SDropLoc;
            ev_local_bad_o = 1'b1;
          end else if (desc_ready_i) begin
            if (n_ok && l_ok && net_tile_i == loc_tile_i) begin
              state_d      = SBlend;
              desc_valid_o = 1'b1;
              ev_blend_o   = 1'b1;
            end else if (n_ok && (l_ok ? net_tile_i < loc_tile_i : loc_done)) begin
              state_d       = SPassNet;
              desc_valid_o  = 1'b1;
              ev_pass_net_o = 1'b1;
            end else if (l_ok && (n_ok || net_done)) begin
              state_d         = SPassLoc;
              desc_valid_o    = 1'b1;
              desc_tile_o     = loc_tile_i;
              ev_pass_local_o = 1'b1;
            end
          end
        end
      end
      SBlend: begin
        bl_op_o = op_q;
        bl_src_o = front_data;
        bl_dst_o = back_data;
        if (pair && !word_q[0]) begin
          // a depth pixel's colour words: taken into col_*_q, nothing to the core yet
          net_ready_o = loc_valid_i;
          loc_ready_o = net_valid_i;
          if (net_valid_i && loc_valid_i) begin
            word_d = word_q + 16'd1;
            if (loc_end) state_d = SIdle;
          end
        end else begin
          bl_valid_o  = net_valid_i && loc_valid_i;
          net_ready_o = bl_ready_i && loc_valid_i;
          loc_ready_o = bl_ready_i && net_valid_i;
          if (pair) begin  // its depth words: the whole pixel goes to the core
            bl_pair_o  = 1'b1;
            bl_src_o   = col_src_q;
            bl_dst_o   = col_dst_q;
            bl_src_z_o = front_data[23:0];
            bl_dst_z_o = back_data[23:0];
          end
          if (bl_valid_o && bl_ready_i) begin
            word_d = word_q + 16'd1;
            if (loc_end) state_d = SIdle;
          end
        end
      end
      SPassNet: begin
        bl_valid_o  = net_valid_i;
        net_ready_o = bl_ready_i;
        if (net_valid_i && bl_ready_i && net_last_i) state_d = SIdle;
      end
      SPassLoc: begin
        bl_valid_o  = loc_valid_i;
        loc_ready_o = bl_ready_i;
        bl_src_o    = loc_data_i;
        if (loc_valid_i && bl_ready_i) begin
          word_d = word_q + 16'd1;
          if (loc_end) state_d = SIdle;
        end
      end
      SDropNet: begin
        net_ready_o = 1'b1;
        if (net_valid_i && net_last_i) state_d = SIdle;
      end
      default: begin  // SDropLoc
        loc_ready_o = 1'b1;
        if (loc_valid_i) begin
          word_d = word_q + 16'd1;
          if (loc_end) state_d = SIdle;
        end
      end
    endcase
  end

  always @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q   <= SIdle;
      active_q  <= 1'b0;
      net_end_q <= 1'b0;
      net_fin_q <= 1'b0;
    end else begin
      state_q <= state_d;
      if (start_i) begin
        active_q  <= 1'b1;
        net_end_q <= 1'b0;
        net_fin_q <= 1'b0;
      end else begin
        if (net_end_i) net_end_q <= 1'b1;
        if (net_end_q && !net_valid_i) net_fin_q <= 1'b1;
      end
    end
  end

  always @(posedge clk_i) begin
    word_q <= word_d;
    if (state_q == SBlend && pair && !word_q[0]) begin
      col_src_q <= front_data;
      col_dst_q <= back_data;
    end
    if (ev_blend_o) begin
      op_q    <= cfg_op_i;
      front_q <= cfg_local_front_i;
    end
    if (start_i) begin
      net_cnt_q  <= 16'd0;
      loc_cnt_q  <= 16'd0;
      net_seen_q <= 1'b0;
      loc_seen_q <= 1'b0;
    end else begin
      if (ev_blend_o || ev_pass_net_o) begin
        net_cnt_q  <= net_cnt_q + 16'd1;
        net_seen_q <= 1'b1;
        last_net_q <= net_tile_i;
      end
      if (ev_blend_o || ev_pass_local_o) begin
        loc_cnt_q  <= loc_cnt_q + 16'd1;
        loc_seen_q <= 1'b1;
        last_loc_q <= loc_tile_i;
      end
    end
  end
  // Assertions (sepia_assert.vh): the handshake on both input streams (the network's, from
  // the receiver, and the host DMA's, from outside the board) and both outputs.
  `SEPIA_ASSERT_STREAM(u_check_net, clk_i, rst_ni, net_valid_i, net_ready_o,
                       ({net_data_i, net_last_i, net_frame_i, net_tile_i}))
  `SEPIA_ASSERT_STREAM(u_check_loc, clk_i, rst_ni, loc_valid_i, loc_ready_o,
                       ({loc_data_i, loc_tile_i}))
  `SEPIA_ASSERT_STREAM(u_check_bl, clk_i, rst_ni, bl_valid_o, bl_ready_i,
                       ({bl_op_o, bl_src_o, bl_dst_o, bl_pair_o, bl_src_z_o, bl_dst_z_o}))
  `SEPIA_ASSERT_STREAM(u_check_desc, clk_i, rst_ni, desc_valid_o, desc_ready_i,
                       ({desc_frame_o, desc_tile_o, desc_len_o, desc_dst_o}))
endmodule
`default_nettype wire
