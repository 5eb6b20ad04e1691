`default_nettype none
// formal_crc: the receiver's checks flag every error pattern confined to a 32-bit window
// of a packet (scripts/formal.sh crc_detect). Two receivers take the same first packet
// after reset, word for word and with the same tlast, except that u_bad's words are XORed
// with an error: a nonzero 32-bit pattern (any bits within the window) at any bit offset,
// spanning at most two adjacent words. When u_ok publishes the packet (its CRC and header
// check), u_bad must drop it (header, length or CRC event), and when the window lies in
// the payload and trailer (the header untouched) by the CRC check itself.
// tvalid is held high: an idle cycle changes no state of the receiver, so gaps add
// nothing. 32-bit words (Width 8) and 4-word slots: a packet u_ok publishes is at most 8
// words (3 header, 1-4 payload, the trailer), so BMC to depth 12 covers every one.
module formal_crc (
  input wire        clk_i,
  input wire [31:0] rx_tdata_i,
  input wire        rx_tlast_i,
  input wire        out_ready_i,
  input wire [7:0]  cfg_node_id_i,
  input wire [15:0] cfg_tile_words_i
);
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;

  (* anyconst *) reg [31:0] f_err;    // the error pattern
  (* anyconst *) reg [4:0]  f_shift;  // its bit offset within word f_word
  (* anyconst *) reg [3:0]  f_word;   // the packet word it starts in
  always @(*) assume (f_err != 32'd0);

  // Position within the first packet; first_q: that packet is still going.
  reg  [3:0]  pos;
  reg         first_q, flipped_q, done_q;
  wire [63:0] err64 = {32'd0, f_err} << f_shift;
  wire [31:0] err_now = !first_q ? 32'd0 :
                        pos == f_word ? err64[31:0] :
                        {1'b0, pos} == {1'b0, f_word} + 5'd1 ? err64[63:32] : 32'd0;
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      pos       <= 4'd0;
      first_q   <= 1'b1;
      flipped_q <= 1'b0;
      done_q    <= 1'b0;
    end else begin
      done_q <= first_q && rx_tlast_i;  // the first packet's events come this cycle
      if (first_q) begin
        pos       <= pos + 4'd1;
        flipped_q <= flipped_q || err_now != 32'd0;
        if (rx_tlast_i) first_q <= 1'b0;
      end
    end
  end
  // The true packet's frame id, tile id and payload are zero: the CRC is linear over XOR
  // (crc(c ^ c', d ^ d') = crc(c, d) ^ crc(c', d'), proved for sepia_crc32 by crc_linear
  // below), so whether an error is caught does not depend on them; free, they make z3
  // take hours over the two CRC chains.
  always @(*) begin
    if (rst_ni && first_q && !rx_tlast_i) begin
      if (pos == 4'd1) assume (rx_tdata_i == 32'd0);
      if (pos == 4'd2) assume (rx_tdata_i[31:16] == 16'd0);
      if (pos >= 4'd3) assume (rx_tdata_i == 32'd0);
    end
  end
  // A packet of 16 words or more is too long to be published anyway (pos would wrap).
  always @(*) if (rst_ni && first_q) assume (pos != 4'd15 || rx_tlast_i);

  wire ok_good, bad_good, bad_header, bad_length, bad_crc;
  wire [31:0] bad_data = rx_tdata_i ^ err_now;
  sepia_net_rx #(.Width(8), .SlotWords(4), .Slots(2)) u_ok (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .cfg_tile_words_i(cfg_tile_words_i), .rx_tvalid_i(1'b1), .rx_tready_o(),
    .rx_tdata_i(rx_tdata_i), .rx_tlast_i(rx_tlast_i), .rx_credit_o(), .out_valid_o(),
    .out_ready_i(out_ready_i), .out_data_o(), .out_last_o(), .out_frame_o(), .out_tile_o(),
    .ev_good_o(ok_good), .ev_overflow_o(), .ev_header_o(), .ev_length_o(), .ev_crc_o());
  sepia_net_rx #(.Width(8), .SlotWords(4), .Slots(2)) u_bad (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .cfg_tile_words_i(cfg_tile_words_i), .rx_tvalid_i(1'b1), .rx_tready_o(),
    .rx_tdata_i(bad_data), .rx_tlast_i(rx_tlast_i), .rx_credit_o(), .out_valid_o(),
    .out_ready_i(out_ready_i), .out_data_o(), .out_last_o(), .out_frame_o(), .out_tile_o(),
    .ev_good_o(bad_good), .ev_overflow_o(), .ev_header_o(bad_header),
    .ev_length_o(bad_length), .ev_crc_o(bad_crc));

  always @(*) begin
    if (rst_ni && done_q && ok_good && flipped_q) begin
      flagged: assert (!bad_good && (bad_header || bad_length || bad_crc));
      if (f_word >= 4'd3) by_crc: assert (bad_crc);
    end
  end
endmodule

// crc_linear: sepia_crc32 is linear over XOR in (register, word) together, the lemma that
// lets formal_crc fix the packet's data (scripts/formal.sh crc_detect proves both).
module formal_crc_linear (
  input wire [31:0] c1_i, d1_i, c2_i, d2_i
);
  wire [31:0] o1, o2, o12;
  sepia_crc32 #(.DataWidth(32)) u_1 (.crc_i(c1_i), .data_i(d1_i), .crc_o(o1));
  sepia_crc32 #(.DataWidth(32)) u_2 (.crc_i(c2_i), .data_i(d2_i), .crc_o(o2));
  sepia_crc32 #(.DataWidth(32)) u_12 (.crc_i(c1_i ^ c2_i), .data_i(d1_i ^ d2_i), .crc_o(o12));
  always @(*) linear: assert (o12 == (o1 ^ o2));
endmodule
`default_nettype wire
