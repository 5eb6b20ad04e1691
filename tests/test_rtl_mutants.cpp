// Cases that kill what scripts/rtl_mutation.py's generated RTL mutants showed the other
// RTL tests let through, and that reach the lines scripts/rtl_coverage.sh found uncovered
// (rtl/README.md, "Mutation score" and "Coverage"). Each names the mutant or the line.
#include <catch2/catch.hpp>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "Vsepia_net_rx8.h"
#include "Vsepia_net_tx8.h"
#include "sepia_packet.h"
#include "verilated_model.h"

namespace packet = sepia::packet;

namespace {

// sepia's, not Verilator's VerilatedModel base class of the same name.
template <class V>
using Model = sepia::VerilatedModel<V>;

template <class V>
void tick(Model<V>& m) {
  m->clk_i = 0;
  m.eval();
  m->clk_i = 1;
  m.eval();
  if (m.stopped()) throw std::runtime_error("RTL stopped ($stop: the assertion printed above)");
}

template <class V>
void reset(Model<V>& m) {
  m->rst_ni = 0;
  for (int i = 0; i < 2; ++i) tick(m);
  m->rst_ni = 1;
}

// The transmitter alone (Credits = 2, its default), link always ready, pixels always there.
struct Tx {
  Model<Vsepia_net_tx8> m;
  Tx() {
    m->cfg_node_id_i = 3;
    m->desc_valid_i = 0;
    m->px_valid_i = 1;
    m->px_data_i = 0x11223344u;
    m->tx_tready_i = 1;
    m->tx_credit_i = 0;
    reset(m);
  }
  // Offers one descriptor of a 1-pixel tile until the queue takes it.
  void queue(uint16_t tile) {
    m->desc_valid_i = 1;
    m->desc_frame_i = 7;
    m->desc_tile_i = tile;
    m->desc_len_i = 1;
    m->desc_dst_i = 5;
    for (int i = 0; i < 16 && !m->desc_ready_o; ++i) tick(m);
    REQUIRE(m->desc_ready_o);
    tick(m);
    m->desc_valid_i = 0;
  }
  // Clocks until a trailer goes out (ev_sent_o), at most n cycles; false if none did.
  bool send(int n) {
    for (int i = 0; i < n; ++i) {
      m.eval();
      const bool sent = m->ev_sent_o;
      tick(m);
      if (sent) return true;
    }
    return false;
  }
};

}  // namespace

// Kills `assign credits_o = credits_q` with bit 0 stuck at 0 (rtl/sepia_net_tx.v) and
// ev_credit_wait_o's `qn_q != 2'd0` made `!= 2'd1`: the credit count read out follows each
// packet sent and each credit returned, and the credit-wait event is high exactly while a
// tile is queued with no credit.
TEST_CASE(
    "net tx: credits_o counts down per packet and up per credit, credit wait only with a tile "
    "queued",
    "[net][rtl]") {
  Tx tx;
  tx.m.eval();
  CHECK(tx.m->credits_o == 2);
  CHECK(!tx.m->ev_credit_wait_o);  // nothing queued
  tx.queue(0);
  REQUIRE(tx.send(32));
  tx.m.eval();
  CHECK(tx.m->credits_o == 1);
  tx.queue(1);
  REQUIRE(tx.send(32));
  tx.m.eval();
  CHECK(tx.m->credits_o == 0);
  // No credit and an empty queue: not waiting.
  for (int i = 0; i < 4; ++i) {
    tick(tx.m);
    tx.m.eval();
    CHECK(!tx.m->ev_credit_wait_o);
  }
  // One tile queued, no credit: waiting every cycle, and nothing sent.
  tx.queue(2);
  for (int i = 0; i < 8; ++i) {
    tx.m.eval();
    CHECK(tx.m->ev_credit_wait_o);
    CHECK(!tx.m->tx_tvalid_o);
    tick(tx.m);
  }
  // Two queued: still waiting.
  tx.queue(3);
  tx.m.eval();
  CHECK(tx.m->ev_credit_wait_o);
  // A credit back: counted, and the head tile goes.
  tx.m->tx_credit_i = 1;
  tick(tx.m);
  tx.m->tx_credit_i = 0;
  tx.m.eval();
  CHECK((tx.m->credits_o == 1 || (tx.m->credits_o == 0 && tx.m->tx_tvalid_o)));
  REQUIRE(tx.send(32));
  tx.m.eval();
  CHECK(tx.m->credits_o == 0);
  CHECK(tx.m->ev_credit_wait_o);  // the second tile waits
}

// Reaches rtl/sepia_net_rx.v's `if (rx_tlast_i) finish = ...` in state SH1 (coverage: no
// other test ends a packet on its second word): a 2-word packet is a length error (or a
// header error when the first word was bad), dropped, its slot's credit returned.
TEST_CASE("net rx: a packet that ends on its second word is dropped as a length or header error",
          "[net][rtl]") {
  Model<Vsepia_net_rx8> rx;
  rx->cfg_node_id_i = 5;
  rx->cfg_tile_words_i = 4;
  rx->rx_tvalid_i = 0;
  rx->rx_tlast_i = 0;
  rx->out_ready_i = 1;
  reset(rx);
  const uint32_t good_h0 = (packet::kMagic << 24) | (3u << 16) | (5u << 8) | packet::kVersion;
  for (const bool bad_magic : {false, true}) {
    INFO((bad_magic ? "bad magic" : "good header"));
    const std::vector<uint32_t> words = {bad_magic ? good_h0 ^ 0x01000000u : good_h0, 9};
    int length = 0, header = 0, other = 0, credits = 0, out = 0;
    for (size_t i = 0; i < words.size() + 8; ++i) {
      rx->rx_tvalid_i = i < words.size();
      rx->rx_tdata_i = i < words.size() ? words[i] : 0;
      rx->rx_tlast_i = i + 1 == words.size();
      tick(rx);
      rx.eval();
      length += rx->ev_length_o;
      header += rx->ev_header_o;
      other += rx->ev_good_o + rx->ev_overflow_o + rx->ev_crc_o;
      credits += rx->rx_credit_o;
      out += rx->out_valid_o;
    }
    CHECK(length == (bad_magic ? 0 : 1));
    CHECK(header == (bad_magic ? 1 : 0));
    CHECK(other == 0);
    CHECK(credits == 1);
    CHECK(out == 0);
  }
}
