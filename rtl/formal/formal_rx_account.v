`default_nettype none
// formal_rx_account: every packet the receiver takes is either delivered or counted as
// dropped, never both and never neither (scripts/formal.sh rx_accounting). The link is
// wholly free: any words, gaps and tlast, credits obeyed or not (so overflows happen too);
// out_ready is free. A packet is one run of words up to tlast. Counters (mod 256):
//   ended     packets whose tlast the link gave (up to the last cycle);
//   events    the receiver's event pulses: good, overflow, header, length, crc, duplicate,
//             one cycle after a packet's tlast; two in a cycle would be a packet counted
//             twice;
//   read_out  tiles read out whole (out_last taken).
// Asserted: at most one event pulse a cycle; events == ended; the good ones are the tiles
// read out plus the tiles waiting in the buffer (delivered, or still to be); an answer
// (ans_valid) exactly with each event, a NACK exactly with each drop for an error (a
// duplicate is ACKed).
// Small buffer: 2 slots of 4 words. Reset: rst_ni is low at the first step only.
module formal_rx_account (
  input wire        clk_i,
  input wire        rx_tvalid_i,
  input wire [31:0] rx_tdata_i,
  input wire        rx_tlast_i,
  input wire        out_ready_i,
  input wire [7:0]  cfg_node_id_i,
  input wire [15:0] cfg_tile_words_i
);
  localparam [2:0] SH0 = 3'd0, SPay = 3'd3, SCrc = 3'd4, SSkip = 3'd5;
  localparam [2:0] EOverflow = 3'd1, ELength = 3'd3;

  reg f_init = 1'b1;
  always @(posedge clk_i) f_init <= 1'b0;
  wire rst_ni = !f_init;

  wire out_valid, out_last, ev_good, ev_overflow, ev_header, ev_length, ev_crc, ev_dup;
  wire ans_valid, ans_nack;
  sepia_net_rx #(.Width(8), .SlotWords(4), .Slots(2)) u_rx (
    .clk_i(clk_i), .rst_ni(rst_ni), .cfg_node_id_i(cfg_node_id_i),
    .cfg_tile_words_i(cfg_tile_words_i), .rx_tvalid_i(rx_tvalid_i), .rx_tready_o(),
    .rx_tdata_i(rx_tdata_i), .rx_tlast_i(rx_tlast_i), .rx_credit_o(),
    .out_valid_o(out_valid), .out_ready_i(out_ready_i), .out_data_o(), .out_last_o(out_last),
    .out_frame_o(), .out_tile_o(), .ev_good_o(ev_good), .ev_overflow_o(ev_overflow),
    .ev_header_o(ev_header), .ev_length_o(ev_length), .ev_crc_o(ev_crc), .ev_dup_o(ev_dup),
    .ans_valid_o(ans_valid), .ans_nack_o(ans_nack), .ans_seq_o());

  // u_rx's registers, for the invariants: scripts/formal.sh drives these with yosys
  // `connect` after flattening (yosys 0.23 reads no hierarchical references).
  wire [2:0] rx_state_q, rx_kind_q;
  wire [1:0] rx_full_q;
  wire       rx_ovf_q;

  reg  [7:0] ended, events, good, read_out;
  wire [2:0] pulses = {2'd0, ev_good} + {2'd0, ev_overflow} + {2'd0, ev_header} +
                      {2'd0, ev_length} + {2'd0, ev_crc} + {2'd0, ev_dup};
  always @(posedge clk_i) begin
    if (!rst_ni) begin
      ended    <= 8'd0;
      events   <= 8'd0;
      good     <= 8'd0;
      read_out <= 8'd0;
    end else begin
      ended    <= ended + {7'd0, rx_tvalid_i && rx_tlast_i};
      events   <= events + {5'd0, pulses};
      good     <= good + {7'd0, ev_good};
      read_out <= read_out + {7'd0, out_valid && out_ready_i && out_last};
    end
  end

  always @(*) begin
    if (rst_ni) begin
`ifndef FORMAL_NO_PROPERTY
      never_both: assert (pulses <= 3'd1);
      never_neither: assert (events + {5'd0, pulses} == ended);
      good_delivered: assert (good + {7'd0, ev_good} == read_out + {6'd0, rx_full_q});
      answered: assert (ans_valid == (pulses != 3'd0));
      nack_on_drop: assert (ans_nack == (ev_overflow || ev_header || ev_length || ev_crc));
`endif
      // Invariants that make it inductive: the parser's state is one of its six, a
      // skipped packet ends with an event, and a packet that may still be published
      // started with a free slot.
      state_legal: assert (rx_state_q <= SSkip);
      skip_counts: assert (rx_state_q != SSkip || (rx_kind_q >= EOverflow && rx_kind_q <= ELength));
      no_publish_on_overflow: assert ((rx_state_q != SPay && rx_state_q != SCrc) || !rx_ovf_q);
      slot_free: assert (rx_state_q == SH0 || rx_state_q == SSkip || rx_ovf_q || rx_full_q < 2'd2);
      slots_in_range: assert (rx_full_q <= 2'd2);
    end
  end
endmodule
`default_nettype wire
