`default_nettype none
// The CRC check flags every error pattern of up to 32 bits within a packet, proved as four
// lemmas (scripts/formal.sh crc_linear, crc_burst, crc_rx; rtl/README.md "Formal proofs"
// composes them). f is one step of sepia_crc32 over a 32-bit word (Width 8: the receiver's
// step); C(P) folds f over a packet's header and payload words from 32'hFFFFFFFF.
// Two packets P and P' = P ^ E of the same length, E a nonzero burst of at most 32 bits:
//   crc_rx      the receiver publishes a packet only if its trailer is ~C(P);
//   crc_linear  f(c ^ c', d ^ d') = f(c, d) ^ f(c', d'), so C(P) ^ C(P') = D, where
//               D folds f over E's words from 0 (and f(0, 0) = 0: words before the burst
//               keep D at 0);
//   crc_burst   the burst leaves D nonzero, and zero words keep it so; or, when the burst
//               ends in the trailer, D differs from the trailer's error;
// so the trailers cannot both check: at most one of P, P' is published.

// crc_linear: sepia_crc32 is linear over XOR in (register, word) together.
module formal_crc_linear (
  input wire [31:0] c1_i, d1_i, c2_i, d2_i
);
  wire [31:0] o1, o2, o12;
  sepia_crc32 #(.DataWidth(32)) u_1 (.crc_i(c1_i), .data_i(d1_i), .crc_o(o1));
  sepia_crc32 #(.DataWidth(32)) u_2 (.crc_i(c2_i), .data_i(d2_i), .crc_o(o2));
  sepia_crc32 #(.DataWidth(32)) u_12 (.crc_i(c1_i ^ c2_i), .data_i(d1_i ^ d2_i), .crc_o(o12));
  always @(*) linear: assert (o12 == (o1 ^ o2));
endmodule

// crc_burst: a nonzero 32-bit pattern err at bit offset s of word k spans words k and k+1
// as {hi, lo} = err << s (hi = 0 when s = 0). From D = 0 before word k:
//   window_nonzero  both words CRC'd: D = f(f(0, lo), hi) != 0;
//   trailer_differs word k the last CRC'd one, k+1 the trailer: D = f(0, lo) != hi, the
//                   trailer's error (the check t ^ hi == ~(C(P) ^ D) fails);
//   step_keeps      a zero error word keeps a nonzero D nonzero: f(d, 0) != 0 for d != 0.
// A burst wholly in the trailer leaves D = 0 against a nonzero trailer error: no lemma.
module formal_crc_burst (
  input wire [31:0] err_i,
  input wire [4:0]  shift_i,
  input wire [31:0] d_i
);
  wire [63:0] e = {32'd0, err_i} << shift_i;
  wire [31:0] d1, d2, dz;
  sepia_crc32 #(.DataWidth(32)) u_lo (.crc_i(32'd0), .data_i(e[31:0]), .crc_o(d1));
  sepia_crc32 #(.DataWidth(32)) u_hi (.crc_i(d1), .data_i(e[63:32]), .crc_o(d2));
  sepia_crc32 #(.DataWidth(32)) u_z (.crc_i(d_i), .data_i(32'd0), .crc_o(dz));
  always @(*) begin
    if (err_i != 32'd0) begin
      window_nonzero: assert (d2 != 32'd0);
      trailer_differs: assert (d1 != e[63:32]);
    end
    if (d_i != 32'd0) step_keeps: assert (dz != 32'd0);
  end
endmodule

// crc_rx: sepia_net_rx (Width 8, 2 slots of 4 words) publishes a packet (ev_good_o) only if
// its last word equals ~C(P) over the words before it since the packet began (ref_q: the
// harness's own fold of sepia_crc32, restarted after every tlast). The link is wholly free
// (any words, gaps, tlast; credits obeyed or not); out_ready free. Reset: first step only.
// Invariant for the induction: the receiver is inside a packet exactly when the harness
// is, and then its CRC register is ref_q.
module formal_crc_rx (
  input wire        clk_i,
  input wire        rx_tvalid_i,
  input wire [31:0] rx_tdata_i,
  input wire        rx_tlast_i,
  input wire        out_ready_i,
  input wire [7:0]  cfg_node_id_i,
  input wire [15:0] cfg_tile_words_i
);
  localparam [2:0] SH0 = 3'd0, SSkip = 3'd5;
  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;

  wire ev_good;
  sepia_net_rx #(.Width(8), .SlotWords(4), .Slots(2)) u_rx (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .cfg_tile_words_i(cfg_tile_words_i), .rx_tvalid_i(rx_tvalid_i), .rx_tready_o(),
    .rx_tdata_i(rx_tdata_i), .rx_tlast_i(rx_tlast_i), .rx_credit_o(), .out_valid_o(),
    .out_ready_i(out_ready_i), .out_data_o(), .out_last_o(), .out_frame_o(), .out_tile_o(),
    .ev_good_o(ev_good), .ev_overflow_o(), .ev_header_o(), .ev_length_o(), .ev_crc_o());
  // u_rx's registers, for the invariant (scripts/formal.sh connects them after flatten).
  wire [2:0]  rx_state_q;
  wire [31:0] rx_crc_q;

  reg         in_pkt, ok_q;
  reg  [31:0] ref_q;
  wire [31:0] ref_next;
  sepia_crc32 #(.DataWidth(32)) u_ref (
    .crc_i(in_pkt ? ref_q : 32'hFFFFFFFF), .data_i(rx_tdata_i), .crc_o(ref_next));
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      in_pkt <= 1'b0;
      ok_q   <= 1'b0;
    end else begin
      // The packet ending now has a trailer that checks against the words before it.
      ok_q <= rx_tvalid_i && rx_tlast_i && in_pkt && rx_tdata_i == ~ref_q;
      if (rx_tvalid_i) begin
        in_pkt <= !rx_tlast_i;
        ref_q  <= ref_next;
      end
    end
  end
  always @(*) begin
    if (rst_ni) begin
`ifndef FORMAL_NO_PROPERTY
      checked: assert (!ev_good || ok_q);
`endif
      in_step: assert (in_pkt == (rx_state_q != SH0));
      state_legal: assert (rx_state_q <= SSkip);
      crc_tracks: assert (!in_pkt || rx_crc_q == ref_q);
    end
  end
endmodule
`default_nettype wire
