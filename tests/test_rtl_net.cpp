// The network link on its own: a Verilated transmitter (rtl/sepia_net_tx.v) talking to a
// Verilated receiver (rtl/sepia_net_rx.v, 2 slots) over a link that delays words and
// credits by several cycles, with random idle on every source and random backpressure on
// every sink (drivers/stream_harness.h: sources and sinks with pause generators, and the
// sinks check the handshake of the transmitter's link output and the receiver's tile
// output). What goes in comes out, in order, once; the packets on the wire are the golden
// ones (golden/sepia_packet.h, CRC by zlib); the receiver never overflows.
#include <catch2/catch.hpp>
#include <deque>
#include <random>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "Vsepia_net_rx8.h"
#include "Vsepia_net_tx8.h"
#include "rtl_coverage.h"
#include "sepia_packet.h"
#include "stream_harness.h"

using namespace sepia;

namespace {

struct Tile {
  uint32_t frame;
  uint16_t tile;
  std::vector<uint32_t> px;
  bool operator==(const Tile& o) const { return frame == o.frame && tile == o.tile && px == o.px; }
};

struct Knobs {
  unsigned px_idle = 0, desc_idle = 0, link_busy = 0, out_busy = 0;
  unsigned word_delay = 1, credit_delay = 1;
  uint64_t seed = 1;
};

struct Result {
  std::vector<Tile> out;
  std::vector<std::vector<uint64_t>> wire;  // packets as sent
  uint64_t overflows = 0, errors = 0, max_credits = 0, violations = 0, cycles = 0;
};

Result run_link(const std::vector<Tile>& tiles, const Knobs& k) {
  VerilatedContext ctx_tx, ctx_rx;
  Vsepia_net_tx8 tx(&ctx_tx);
  Vsepia_net_rx8 rx(&ctx_rx);
  sepia::RtlCoverageWriter cov_tx(ctx_tx), cov_rx(ctx_rx);  // under SEPIA_RTL_COVERAGE only
  std::mt19937_64 rng(k.seed);
  auto chance = [&](unsigned p) { return p && rng() % 100 < p; };
  Result r;
  const uint16_t len = static_cast<uint16_t>(tiles[0].px.size());
  tx.cfg_node_id_i = 4;
  rx.cfg_node_id_i = 5;
  rx.cfg_tile_words_i = len;
  std::deque<std::pair<uint64_t, std::pair<uint32_t, bool>>> words;  // arrival cycle, word
  std::deque<uint64_t> credits;                                      // arrival cycles
  size_t desc_pos = 0, px_tile = 0, px_pos = 0;
  // The pause generators draw from one engine in this order: descriptors, pixels, link,
  // receiver output.
  stream::Source desc_src, px_src;
  desc_src.set_pause_generator(stream::Pause([&] { return chance(k.desc_idle); }));
  px_src.set_pause_generator(stream::Pause([&] { return chance(k.px_idle); }));
  stream::Sink<std::pair<uint32_t, bool>> link;  // {tdata, tlast} of the transmitter
  link.set_pause_generator(stream::Pause([&] { return chance(k.link_busy); }));
  stream::Sink<std::tuple<uint32_t, bool, uint32_t, uint16_t>> out;  // the receiver's tiles
  out.set_pause_generator(stream::Pause([&] { return chance(k.out_busy); }));
  std::vector<uint64_t> cur;
  Tile rx_cur{0, 0, {}};
  // A $stop (an RTL assertion) only sets gotFinish in the thread's current context, which
  // each eval makes its model's own; the run then ends with an exception.
  ctx_tx.fatalOnError(false);
  ctx_rx.fatalOnError(false);
  auto both = [&](int clk) {
    tx.clk_i = rx.clk_i = static_cast<uint8_t>(clk);
    Verilated::threadContextp(&ctx_tx);
    tx.eval();
    Verilated::threadContextp(&ctx_rx);
    rx.eval();
    if (ctx_tx.gotFinish() || ctx_rx.gotFinish())
      throw std::runtime_error("net RTL stopped ($stop or $finish: the assertion printed above)");
  };
  tx.rst_ni = rx.rst_ni = 0;
  for (int i = 0; i < 2; ++i) {
    both(0);
    both(1);
  }
  tx.rst_ni = rx.rst_ni = 1;
  for (uint64_t c = 0; c < 200000 && r.out.size() < tiles.size(); ++c) {
    // transmitter's sources: descriptors and pixels, held until taken
    tx.desc_valid_i = desc_src.drive(desc_pos < tiles.size());
    if (desc_src.offering()) {
      tx.desc_frame_i = tiles[desc_pos].frame;
      tx.desc_tile_i = tiles[desc_pos].tile;
      tx.desc_len_i = len;
      tx.desc_dst_i = 5;
    }
    tx.px_valid_i = px_src.drive(px_tile < tiles.size());
    if (px_src.offering()) tx.px_data_i = tiles[px_tile].px[px_pos];
    tx.tx_tready_i = link.drive();
    tx.tx_credit_i = !credits.empty() && credits.front() <= c;
    if (tx.tx_credit_i) credits.pop_front();
    // receiver's input: the word due this cycle, if any
    const bool arrive = !words.empty() && words.front().first <= c;
    rx.rx_tvalid_i = arrive;
    if (arrive) {
      rx.rx_tdata_i = words.front().second.first;
      rx.rx_tlast_i = words.front().second.second;
      words.pop_front();
    } else {
      rx.rx_tlast_i = 0;
    }
    rx.out_ready_i = out.drive();
    both(0);
    // sample
    if (link.take(tx.tx_tvalid_o, {tx.tx_tdata_o, tx.tx_tlast_o != 0})) {
      words.push_back({c + k.word_delay, {tx.tx_tdata_o, tx.tx_tlast_o != 0}});
      cur.push_back(tx.tx_tdata_o);
      if (tx.tx_tlast_o) {
        r.wire.push_back(cur);
        cur.clear();
      }
    }
    if (rx.rx_credit_o) credits.push_back(c + k.credit_delay);
    if (out.take(rx.out_valid_o,
                 {rx.out_data_o, rx.out_last_o != 0, rx.out_frame_o, rx.out_tile_o})) {
      if (rx_cur.px.empty()) {
        rx_cur.frame = rx.out_frame_o;
        rx_cur.tile = rx.out_tile_o;
      }
      rx_cur.px.push_back(rx.out_data_o);
      if (rx.out_last_o) {
        r.out.push_back(rx_cur);
        rx_cur = Tile{0, 0, {}};
      }
    }
    desc_src.fire(tx.desc_ready_o);
    px_src.fire(tx.px_ready_o);
    r.overflows += rx.ev_overflow_o;
    r.errors += rx.ev_header_o + rx.ev_length_o + rx.ev_crc_o;
    r.max_credits = std::max<uint64_t>(r.max_credits, tx.credits_o);
    both(1);
    if (desc_src.advance()) ++desc_pos;
    if (px_src.advance()) {
      if (++px_pos == len) {
        px_pos = 0;
        ++px_tile;
      }
    }
    r.violations = link.violations() + out.violations();
    r.cycles = c;
  }
  return r;
}

std::vector<Tile> make_tiles(size_t n, uint16_t len, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Tile> t;
  for (size_t i = 0; i < n; ++i) {
    Tile x{static_cast<uint32_t>(3 + i / 7), static_cast<uint16_t>(i), std::vector<uint32_t>(len)};
    for (auto& p : x.px) p = static_cast<uint32_t>(rng());
    t.push_back(x);
  }
  return t;
}

}  // namespace

TEST_CASE("net: tx to rx, packets on the wire are the golden ones", "[rtl][net]") {
  const auto tiles = make_tiles(40, 64, 1);
  const Result r = run_link(tiles, {});
  REQUIRE(r.out.size() == tiles.size());
  CHECK(r.out == tiles);
  REQUIRE(r.wire.size() == tiles.size());
  for (size_t i = 0; i < tiles.size(); ++i) {
    // The transmitter numbers its packets from 0 after reset.
    const packet::Header h{4, 5, tiles[i].frame, tiles[i].tile, 64, static_cast<uint8_t>(i)};
    const std::vector<uint64_t> px(tiles[i].px.begin(), tiles[i].px.end());
    CHECK(r.wire[i] == packet::build(h, px, 8));
  }
  CHECK(r.overflows == 0);
  CHECK(r.errors == 0);
  CHECK(r.violations == 0);
  CHECK(r.max_credits <= 2);
  WARN("40 packets of 64 words, stall-free, 1-cycle link: " << r.cycles << " cycles");
}

TEST_CASE("net: random stalls, link and credit delays: same tiles, never an overflow",
          "[rtl][net]") {
  const auto tiles = make_tiles(60, 64, 2);
  std::mt19937_64 rng(3);
  for (int round = 0; round < 24; ++round) {
    Knobs k;
    k.px_idle = rng() % 70;
    k.desc_idle = rng() % 90;
    k.link_busy = rng() % 70;
    k.out_busy = rng() % 95;
    k.word_delay = 1 + rng() % 40;
    k.credit_delay = 1 + rng() % 300;
    k.seed = rng();
    INFO("round " << round << ": idle " << k.px_idle << "/" << k.desc_idle << ", busy "
                  << k.link_busy << "/" << k.out_busy << ", delays " << k.word_delay << "/"
                  << k.credit_delay);
    const Result r = run_link(tiles, k);
    CHECK(r.out == tiles);
    CHECK(r.overflows == 0);
    CHECK(r.errors == 0);
    CHECK(r.violations == 0);
    CHECK(r.max_credits <= 2);
  }
}
