`default_nettype none
// formal_rx_overflow: the receive slots never overflow, under any credit timing
// (scripts/formal.sh rx_overflow; with -DSEPIA_ASSERT, property streams_rx, the receiver's
// own assertions as well). The sender obeys credits and nothing else: it starts a packet
// only while it holds a credit, its words, lengths, gaps and tlast are free, and every
// credit pulse of the receiver reaches it after any delay (link_cred counts those in
// flight: none lost, none made up). out_ready is free. Small buffer: 2 slots of 4 words.
// Reset: rst_ni is low at the first step only.
module formal_rx_overflow (
  input wire        clk_i,
  input wire        rx_tvalid_i,
  input wire [31:0] rx_tdata_i,
  input wire        rx_tlast_i,
  input wire        out_ready_i,
  input wire        credit_arrive_i,  // a credit in flight reaches the sender now
  input wire [7:0]  cfg_node_id_i,
  input wire [15:0] cfg_tile_words_i
);
  localparam integer Slots = 2;
  localparam [2:0] SH0 = 3'd0, SSkip = 3'd5;
  localparam [2:0] EHeader = 3'd2, ELength = 3'd3;

  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;

  wire rx_credit, ev_overflow;
  sepia_net_rx #(.Width(8), .SlotWords(4), .Slots(Slots)) u_rx (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .cfg_tile_words_i(cfg_tile_words_i), .rx_tvalid_i(rx_tvalid_i), .rx_tready_o(),
    .rx_tdata_i(rx_tdata_i), .rx_tlast_i(rx_tlast_i), .rx_credit_o(rx_credit),
    .out_valid_o(), .out_ready_i(out_ready_i), .out_data_o(), .out_last_o(), .out_frame_o(),
    .out_tile_o(), .ev_good_o(), .ev_overflow_o(ev_overflow), .ev_header_o(), .ev_length_o(),
    .ev_crc_o());

  // u_rx's registers, for the invariants below: scripts/formal.sh drives these wires with
  // yosys `connect` after flattening (yosys 0.23 reads no hierarchical references).
  wire [2:0] rx_state_q, rx_kind_q;
  wire [1:0] rx_full_q;
  wire [3:0] rx_credit_pend_q;
  wire       rx_ovf_q;

  // The sender: credits held, credits in flight back to it, inside a packet.
  reg  [2:0] snd_cred, link_cred;
  reg        in_pkt;
  wire       start  = rx_tvalid_i && !in_pkt;
  wire       arrive = credit_arrive_i && link_cred != 3'd0;
  always @(*) if (rst_ni && start) assume (snd_cred != 3'd0);
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      snd_cred  <= Slots;
      link_cred <= 3'd0;
      in_pkt    <= 1'b0;
    end else begin
      snd_cred  <= snd_cred - {2'd0, start} + {2'd0, arrive};
      link_cred <= link_cred + {2'd0, rx_credit} - {2'd0, arrive};
      if (rx_tvalid_i) in_pkt <= !rx_tlast_i;
    end
  end

  wire [5:0] credits_total = {3'd0, snd_cred} + {3'd0, link_cred} + {2'd0, rx_credit_pend_q} +
                             {4'd0, rx_full_q} + {5'd0, in_pkt};
  always @(*) begin
    if (rst_ni) begin
`ifndef FORMAL_NO_PROPERTY
      // The property: no packet ever finds every slot taken.
      no_overflow: assert (!ev_overflow);
`endif
      // Invariants that make it inductive: every credit is somewhere (held, in flight,
      // owed by the receiver, a published tile, the packet being received); the
      // receiver's parser is inside a packet exactly when the sender is, never in an
      // overflowing one, and a skipped packet ends with a drop that returns its credit.
      credits_conserved: assert (credits_total == Slots);
      parser_in_step: assert (in_pkt == (rx_state_q != SH0));
      no_overflow_pending: assert (!in_pkt || !rx_ovf_q);
      state_legal: assert (rx_state_q <= SSkip);
      skip_drops: assert (rx_state_q != SSkip || rx_kind_q == EHeader || rx_kind_q == ELength);
    end
  end
endmodule
`default_nettype wire
