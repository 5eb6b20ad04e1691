`default_nettype none
// formal_streams: the modules' own valid/ready assertions (rtl/sepia_assert.vh, read with
// -DSEPIA_ASSERT) proved, one module at a time (scripts/formal.sh streams_align, streams_tx,
// streams_blend; streams_rx is formal_rx_overflow.v). Assume-guarantee: each module's
// checks on its input streams (the environment's side) become assumptions (yosys chformal
// -assert2assume, in formal.sh), and its checks on its outputs and counters are proved
// under them. On the board every input stream but the DMA's and the link's is another
// module's output, whose checks are proved here, so the 25 assertions of the board top
// hold there given the DMA source and the next hop keep the rules.
// Everything else is free; reset: rst_ni is low at the first step only.

// The tile aligner: the network and DMA inputs' checks are assumed; the blend and
// descriptor outputs' are proved.
module formal_streams_align (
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
  sepia_tile_align #(.Width(8)) u_al (
    .clk_i(clk_i), .rst_ni(!f_init), .start_i(start_i), .net_end_i(net_end_i),
    .cfg_frame_i(cfg_frame_i), .cfg_op_i(cfg_op_i), .cfg_next_hop_i(8'd0),
    .cfg_local_front_i(cfg_local_front_i), .cfg_tile_ids_i(cfg_tile_ids_i),
    .cfg_net_tiles_i(cfg_net_tiles_i), .cfg_local_tiles_i(cfg_local_tiles_i),
    .cfg_tile_words_i(cfg_tile_words_i), .net_valid_i(net_valid_i), .net_ready_o(),
    .net_data_i(net_data_i), .net_last_i(net_last_i), .net_frame_i(net_frame_i),
    .net_tile_i(net_tile_i), .loc_valid_i(loc_valid_i), .loc_ready_o(),
    .loc_data_i(loc_data_i), .loc_tile_i(loc_tile_i), .bl_valid_o(), .bl_ready_i(bl_ready_i),
    .bl_op_o(), .bl_src_o(), .bl_dst_o(),
    .bl_pair_o(), .bl_src_z_o(), .bl_dst_z_o(), .desc_valid_o(), .desc_ready_i(desc_ready_i),
    .desc_frame_o(), .desc_tile_o(), .desc_len_o(), .desc_dst_o(), .frame_active_o(),
    .frame_done_o(), .ev_blend_o(), .ev_pass_net_o(), .ev_pass_local_o(), .ev_stale_o(),
    .ev_net_bad_o(), .ev_local_bad_o());
endmodule

// The transmitter: the descriptor and pixel inputs' checks are assumed; the link
// output's, the credit counter's and the queue's are proved. The next hop is honest: it
// returns a credit only for a packet it has had (owed counts packets begun on the link,
// less credits returned), after any delay.
module formal_streams_tx (
  input wire        clk_i,
  input wire        desc_valid_i,
  input wire [31:0] desc_frame_i,
  input wire [15:0] desc_tile_i,
  input wire [15:0] desc_len_i,
  input wire [7:0]  desc_dst_i,
  input wire        px_valid_i,
  input wire [31:0] px_data_i,
  input wire        tx_tready_i,
  input wire        tx_credit_i
);
  localparam [2:0] SIdle = 3'd0, SH0 = 3'd1, SCrc = 3'd5;
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;
  // The node id is a CSR, constant while the link runs: the header's first word carries
  // it combinationally, so changing it under a stalled header word would break the rule.
  (* anyconst *) reg [7:0] cfg_node_id_i;
  wire tx_tvalid;
  sepia_net_tx #(.Width(8), .Credits(2)) u_tx (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .desc_valid_i(desc_valid_i), .desc_ready_o(), .desc_frame_i(desc_frame_i),
    .desc_tile_i(desc_tile_i), .desc_len_i(desc_len_i), .desc_dst_i(desc_dst_i),
    .px_valid_i(px_valid_i), .px_ready_o(), .px_data_i(px_data_i), .tx_tvalid_o(tx_tvalid),
    .tx_tready_i(tx_tready_i), .tx_tdata_o(), .tx_tlast_o(), .tx_credit_i(tx_credit_i),
    .credits_o(), .ev_sent_o(), .ev_stall_o(), .ev_credit_wait_o());
  // u_tx's registers (scripts/formal.sh connects them after flattening).
  wire [2:0] tx_state_q;
  wire [3:0] tx_credits_q;
  reg  [2:0] owed;
  wire       begun = tx_tvalid && tx_tready_i && tx_state_q == SH0;
  always @(*) if (rst_ni && tx_credit_i) assume (owed != 3'd0);
  always @(posedge clk_i) begin
    if (!rst_ni) owed <= 3'd0;
    else owed <= owed + {2'd0, begun} - {2'd0, tx_credit_i};
  end
  // Invariant for the induction: every credit is held, spent on the packet about to
  // begin, or owed by the next hop; the state is one of the six.
  wire [4:0] credits_total = {1'b0, tx_credits_q} + {2'd0, owed} + {4'd0, tx_state_q == SH0};
  always @(*) begin
    if (rst_ni) begin
      credits_conserved: assert (credits_total == 5'd2);
      state_legal: assert (tx_state_q <= SCrc);
    end
  end
endmodule

// The blend core (4-bit channels, 1-bit depth: the handshake does not depend on the
// width): the input's checks are assumed, the output's proved.
module formal_streams_blend (
  input wire        clk_i,
  input wire        in_valid_i,
  input wire [4:0]  in_op_i,
  input wire [15:0] in_src_i,
  input wire        in_src_depth_i,
  input wire [15:0] in_dst_i,
  input wire        in_dst_depth_i,
  input wire        out_ready_i
);
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  sepia_blend_core #(.Width(4), .DepthWidth(1)) u_core (
    .clk_i(clk_i), .rst_ni(!f_init), .in_valid_i(in_valid_i), .in_ready_o(),
    .in_op_i(in_op_i), .in_src_i(in_src_i), .in_src_depth_i(in_src_depth_i),
    .in_dst_i(in_dst_i), .in_dst_depth_i(in_dst_depth_i), .out_valid_o(),
    .out_ready_i(out_ready_i), .out_data_o(), .out_depth_o());
endmodule

// The depth splitter: the core output's check (its input) is assumed; its output's, one
// word a clock with a paired pixel's depth word after its colour word, is proved.
module formal_streams_split (
  input wire        clk_i,
  input wire        in_valid_i,
  input wire [31:0] in_data_i,
  input wire        in_pair_i,
  input wire [23:0] in_depth_i,
  input wire        out_ready_i
);
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  sepia_depth_split #(.Width(8)) u_split (
    .clk_i(clk_i), .rst_ni(!f_init), .in_valid_i(in_valid_i), .in_ready_o(),
    .in_data_i(in_data_i), .in_pair_i(in_pair_i), .in_depth_i(in_depth_i), .out_valid_o(),
    .out_ready_i(out_ready_i), .out_data_o());
endmodule
`default_nettype wire
