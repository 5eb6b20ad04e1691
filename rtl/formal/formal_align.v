`default_nettype none
// formal_align: the tile aligner never sends a tile id twice in a frame
// (scripts/formal.sh align_unique): a frame runs from one start_i to the next, and every
// descriptor it sends (desc_valid_o && desc_ready_i: a tile blended or passed on) has an
// id in range (below cfg_tile_ids_i) not sent before in that frame.
// Environment: both input streams keep the valid/ready rules (valid held until ready,
// data stable meanwhile; what sepia_net_rx and the DMA guarantee); their frame ids, tile
// ids, lasts and data are otherwise free, so stale, duplicate, out-of-order and
// out-of-range tiles all occur. The host's rules: the configuration changes only with
// start_i, and start_i comes only while no frame is active or the last is done. Small: at
// most 4 tile ids, tiles of 1 or 2 words; start_i, net_end_i, bl_ready, desc_ready free.
// A network tile of the frame may arrive after net_end_i, even once the network is
// finished (its buffer empty after it): the aligner drops it (net_bad). Before that fix
// the host had to promise no such tile (-DFORMAL_NET_END_CONTRACT assumes it): without
// the promise BMC showed a local tile passed alone, then the late network tile of its id.
// Reset: rst_ni is low at the first step only.
module formal_align (
  input wire        clk_i,
  input wire        start_i,
  input wire        net_end_i,
  input wire [31:0] cfg_frame_i,
  input wire [4:0]  cfg_op_i,
  input wire        cfg_local_front_i,
  input wire [15:0] cfg_tile_ids_i,
  input wire [15:0] cfg_net_tiles_i,
  input wire [15:0] cfg_local_tiles_i,
  input wire [15:0] cfg_tile_words_i,
  input wire        net_valid_i,
  input wire [31:0] net_data_i,
  input wire        net_last_i,
  input wire [31:0] net_frame_i,
  input wire [15:0] net_tile_i,
  input wire        loc_valid_i,
  input wire [31:0] loc_data_i,
  input wire [15:0] loc_tile_i,
  input wire        bl_ready_i,
  input wire        desc_ready_i
);
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;

  wire        net_ready, loc_ready, desc_valid, active, done;
  wire [15:0] desc_tile;
  sepia_tile_align #(.Width(8)) u_al (
    .clk_i(clk_i), .rst_ni(rst_ni), .start_i(start_i), .net_end_i(net_end_i),
    .cfg_frame_i(cfg_frame_i), .cfg_op_i(cfg_op_i), .cfg_next_hop_i(8'd0),
    .cfg_local_front_i(cfg_local_front_i), .cfg_tile_ids_i(cfg_tile_ids_i),
    .cfg_net_tiles_i(cfg_net_tiles_i), .cfg_local_tiles_i(cfg_local_tiles_i),
    .cfg_tile_words_i(cfg_tile_words_i), .net_valid_i(net_valid_i), .net_ready_o(net_ready),
    .net_data_i(net_data_i), .net_last_i(net_last_i), .net_frame_i(net_frame_i),
    .net_tile_i(net_tile_i), .loc_valid_i(loc_valid_i), .loc_ready_o(loc_ready),
    .loc_data_i(loc_data_i), .loc_tile_i(loc_tile_i), .bl_valid_o(), .bl_ready_i(bl_ready_i),
    .bl_op_o(), .bl_src_o(), .bl_dst_o(),
    .bl_pair_o(), .bl_src_z_o(), .bl_dst_z_o(), .desc_valid_o(desc_valid),
    .desc_ready_i(desc_ready_i), .desc_frame_o(), .desc_tile_o(desc_tile), .desc_len_o(),
    .desc_dst_o(), .frame_active_o(active), .frame_done_o(done), .ev_blend_o(), .ev_pass_net_o(),
    .ev_pass_local_o(), .ev_stale_o(), .ev_net_bad_o(), .ev_local_bad_o());

  // ---- environment ----
  reg        net_held, loc_held, cfg_seen;
  reg [31:0] net_frame_q;
  reg [15:0] net_tile_q, loc_tile_q;
  reg [31:0] net_data_q, loc_data_q;
  reg        net_last_q;
  reg [31:0] cfg_frame_q;
  reg [15:0] cfg_ids_q, cfg_net_q, cfg_loc_q, cfg_words_q;
`ifdef FORMAL_NET_END_CONTRACT
  reg        net_end_seen, net_finished;
`endif
  always @(posedge clk_i) begin
    net_held    <= rst_ni && net_valid_i && !net_ready;
    loc_held    <= rst_ni && loc_valid_i && !loc_ready;
    net_frame_q <= net_frame_i;
    net_tile_q  <= net_tile_i;
    net_data_q  <= net_data_i;
    net_last_q  <= net_last_i;
    loc_tile_q  <= loc_tile_i;
    loc_data_q  <= loc_data_i;
    cfg_seen    <= rst_ni;
    cfg_frame_q <= cfg_frame_i;
    cfg_ids_q   <= cfg_tile_ids_i;
    cfg_net_q   <= cfg_net_tiles_i;
    cfg_loc_q   <= cfg_local_tiles_i;
    cfg_words_q <= cfg_tile_words_i;
`ifdef FORMAL_NET_END_CONTRACT
    if (!rst_ni || start_i) begin
      net_end_seen <= 1'b0;
      net_finished <= 1'b0;
    end else begin
      if (net_end_i) net_end_seen <= 1'b1;
      if (net_end_seen && !net_valid_i) net_finished <= 1'b1;
    end
`endif
  end
  always @(*) begin
    if (rst_ni) begin
      if (net_held)
        assume (net_valid_i && net_frame_i == net_frame_q && net_tile_i == net_tile_q &&
                net_data_i == net_data_q && net_last_i == net_last_q);
      if (loc_held) assume (loc_valid_i && loc_tile_i == loc_tile_q && loc_data_i == loc_data_q);
      if (cfg_seen && !start_i)
        assume (cfg_frame_i == cfg_frame_q && cfg_tile_ids_i == cfg_ids_q &&
                cfg_net_tiles_i == cfg_net_q && cfg_local_tiles_i == cfg_loc_q &&
                cfg_tile_words_i == cfg_words_q);
      if (start_i) assume (!active || done);  // the host starts a frame once the last is done
      assume (cfg_tile_ids_i <= 16'd4);
      assume (cfg_tile_words_i == 16'd1 || cfg_tile_words_i == 16'd2);
`ifdef FORMAL_NET_END_CONTRACT
      if (net_finished) assume (!net_valid_i || net_frame_i != cfg_frame_i);
`endif
    end
  end

  // ---- the property ----
  reg  [3:0] sent;  // the ids sent this frame
  wire       fire = desc_valid && desc_ready_i;
  always @(posedge clk_i) begin
    if (!rst_ni) sent <= 4'd0;
    else if (start_i) sent <= 4'd0;
    else if (fire) sent <= sent | (4'd1 << desc_tile[1:0]);
  end
  always @(*) begin
    if (rst_ni && fire) begin
      in_range: assert (desc_tile < cfg_tile_ids_i);
      once_a_frame: assert (!sent[desc_tile[1:0]]);
    end
  end
endmodule
`default_nettype wire
