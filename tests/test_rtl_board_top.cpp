// The Verilated board (rtl/sepia_board_top.v: net rx, tile alignment, blend core, net tx,
// CSRs) through drivers/board_driver.h, against the golden board (golden/golden_board.h)
// and the golden link (golden/sepia_packet.h, CRC by zlib), bit for bit. Depth frames
// (op depth: each pixel two words, colour then depth) against tests/depth_frame_golden.h.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

#include "board_driver.h"
#include "depth_frame_golden.h"
#include "golden_board.h"
#include "rx_verdict.h"
#include "sepia_packet.h"

using namespace sepia;
using golden::BlendOp;
using golden::BoardFrameConfig;
using golden::BoardTile;

namespace {

constexpr uint8_t kUpstream = 7;

// The cycles run_scenario() takes for a stall-free frame of n tiles of 256 pixels, every
// tile on the network and local: the board is link-bound. A packet is 260 link words (3
// header, 256 payload, CRC); the receiver stores a whole packet before its tile starts;
// 8 cycles later (measured, stepping run(1): the first packet leaves complete at 260 + 8 +
// 260) the transmitter sends the n packets, one word a clock with one idle cycle between
// packets. configure_frame() takes 7 cycles
// first, and run() tests for quiescence every 64 cycles.
uint64_t stall_free_cycles(uint64_t n) {
  const uint64_t words = 256 + 4;
  const uint64_t done = words + 8 + n * words + (n - 1);
  return 7 + (done + 63) / 64 * 64;
}

struct Scenario {
  BoardFrameConfig cfg;
  std::vector<BoardTile> net, local;
};

uint64_t word_mask(unsigned width) { return width >= 16 ? ~0ull : (1ull << (4 * width)) - 1; }

// A depth word: half the time one of a few values, so that the two sides' depths often
// tie, and the ends of the range (0, and 0xFFFFFF: no surface).
uint64_t depth_word(std::mt19937_64& rng) {
  static constexpr uint32_t kFew[] = {0, 1, 2, 0x800000, 0xFFFFFE, 0xFFFFFF};
  return rng() % 2 ? kFew[rng() % 6] : rng() & test::kDepthMask;
}

// Each tile id present on the network with probability p_net, locally with p_local. In a
// depth frame (op depth) tile_words counts words, two a pixel: colour then depth, a far
// pixel's colour 0.
Scenario make_scenario(std::mt19937_64& rng, uint32_t frame, BlendOp op, bool local_front,
                       uint16_t tile_ids, uint16_t tile_words, double p_net = 0.7,
                       double p_local = 0.7, unsigned width = 8) {
  Scenario s;
  s.cfg.op = op;
  s.cfg.local_front = local_front;
  s.cfg.node = 3;
  s.cfg.next_hop = 9;
  s.cfg.frame = frame;
  s.cfg.tile_words = tile_words;
  s.cfg.tile_ids = tile_ids;
  std::uniform_real_distribution<double> u(0, 1);
  auto tile = [&](uint16_t id) {
    BoardTile t{frame, id, std::vector<uint64_t>(tile_words)};
    for (auto& p : t.px) p = rng() & word_mask(width);
    for (size_t k = 0; op == BlendOp::kDepth && k + 1 < t.px.size(); k += 2) {
      t.px[k + 1] = depth_word(rng);
      if (t.px[k + 1] == test::kDepthMask) t.px[k] = 0;
    }
    return t;
  };
  for (uint16_t id = 0; id < tile_ids; ++id) {
    if (u(rng) < p_net) s.net.push_back(tile(id));
    if (u(rng) < p_local) s.local.push_back(tile(id));
  }
  s.cfg.net_tiles = static_cast<uint16_t>(s.net.size());
  s.cfg.local_tiles = static_cast<uint16_t>(s.local.size());
  return s;
}

std::vector<uint32_t> to32(const std::vector<uint64_t>& w) {
  return std::vector<uint32_t>(w.begin(), w.end());
}

std::vector<uint32_t> packet_of(const BoardFrameConfig& cfg, const BoardTile& t, uint8_t seq = 0) {
  packet::Header h{kUpstream, cfg.node, t.frame, t.tile, static_cast<uint16_t>(t.px.size()), seq};
  return to32(packet::build(h, t.px, 8));
}

struct Run {
  std::vector<BoardTile> out;
  BoardStatus st;
  uint64_t cycles = 0;
  size_t bad_packets = 0;         // tx packets that fail packet::parse or carry a wrong header
  std::vector<uint64_t> done_at;  // run_wide: each packet's last word, cycles from the start
};

// Feeds the frame (network packets as given, so they may be corrupted), clocks until the
// board is quiescent; with end_net, closes the network side once every packet went in.
Run run_frame(BoardDriver& b, const BoardFrameConfig& cfg,
              const std::vector<std::vector<uint32_t>>& packets,
              const std::vector<BoardTile>& local, bool end_net = false, unsigned pop_percent = 100,
              uint64_t seed = 5) {
  Run r;
  b.set_tx_auto_credit(pop_percent == 100);
  const uint64_t c0 = b.cycles();
  b.configure_frame(cfg);
  for (const auto& p : packets) b.push_rx_packet(p);
  for (const auto& t : local) b.push_local_tile(t.tile, to32(t.px));
  std::mt19937_64 rng(seed);
  bool ended = !end_net;
  for (int guard = 0; guard < 100000; ++guard) {
    b.run(pop_percent == 100 ? 2048 : 64);
    TxPacket p;
    while ((rng() % 100 < pop_percent) && b.pop_tx_packet(&p)) {
      const packet::Parsed q =
          packet::parse(std::vector<uint64_t>(p.words.begin(), p.words.end()), 8);
      if (q.error != packet::Error::kNone || q.header.source != cfg.node ||
          q.header.destination != cfg.next_hop || p.destination != cfg.next_hop ||
          q.header.frame != (cfg.frame & packet::kFrameMask) || q.header.length != cfg.tile_words) {
        ++r.bad_packets;
        continue;
      }
      // The packet carries the frame id's low 24 bits (checked above).
      r.out.push_back({cfg.frame, q.header.tile, q.payload});
    }
    if (!ended && b.rx_pending() == 0) {
      b.run(64);  // the last packet's checks
      b.end_network();
      ended = true;
    }
    if (ended && b.quiescent() && b.tx_packets() == 0) break;
  }
  r.st = b.status();
  r.cycles = b.cycles() - c0;
  return r;
}

Run run_scenario(BoardDriver& b, const Scenario& s) {
  std::vector<std::vector<uint32_t>> packets;
  for (const auto& t : s.net) packets.push_back(packet_of(s.cfg, t));
  return run_frame(b, s.cfg, packets, s.local);
}

void check_against_golden(const Scenario& s, const std::vector<BoardTile>& good_net, const Run& r) {
  BoardFrameConfig g = s.cfg;
  g.net_tiles = static_cast<uint16_t>(good_net.size());
  const auto want = g.op == BlendOp::kDepth ? test::depth_board_frame(g, good_net, s.local, 8)
                                            : golden::board_frame(g, good_net, s.local, 8);
  CHECK(want.done);
  CHECK(!want.out.empty());
  CHECK(r.bad_packets == 0);
  REQUIRE(r.out.size() == want.out.size());
  size_t bad = 0;
  for (size_t i = 0; i < r.out.size(); ++i) bad += !(r.out[i] == want.out[i]);
  CHECK(bad == 0);
  CHECK(r.st.blended == want.counts.blended);
  CHECK(r.st.pass_net == want.counts.pass_net);
  CHECK(r.st.pass_local == want.counts.pass_local);
  CHECK(r.st.stale == want.counts.stale);
  CHECK(r.st.net_bad == want.counts.net_bad);
  CHECK(r.st.local_bad == want.counts.local_bad);
  CHECK(r.st.overflows == 0);
  CHECK(r.st.frame_done);
}

}  // namespace

TEST_CASE("board: every operator, local in front and behind, equals the golden board",
          "[rtl][board]") {
  BoardDriver b;
  std::mt19937_64 rng(1);
  uint32_t frame = 100;
  for (unsigned op = 0; op < golden::kBlendOpCount; ++op) {
    for (const bool front : {false, true}) {
      INFO("op " << golden::blend_op_name(static_cast<BlendOp>(op)) << ", local front " << front);
      const Scenario s = make_scenario(rng, frame++, static_cast<BlendOp>(op), front, 24, 64);
      const BoardStatus before = b.status();
      Run r = run_scenario(b, s);
      // counters are cumulative: compare this frame's increments
      r.st.blended -= before.blended;
      r.st.pass_net -= before.pass_net;
      r.st.pass_local -= before.pass_local;
      check_against_golden(s, s.net, r);
      CHECK(r.st.net_in - before.net_in == s.net.size());
      CHECK(r.st.tiles_out - before.tiles_out == r.out.size());
      CHECK(r.st.rx_drops == 0);
    }
  }
  CHECK(b.handshake_violations() == 0);
}

TEST_CASE("board: the read-back of the CSRs and the stall-free packet rate", "[rtl][board]") {
  BoardDriver b;
  std::mt19937_64 rng(2);
  Scenario s = make_scenario(rng, 7, BlendOp::kOver, false, 32, 256, 1.0, 1.0);
  const Run r = run_scenario(b, s);
  check_against_golden(s, s.net, r);
  CHECK(b.read_csr(csr::kOp) == 3u);
  CHECK(b.read_csr(csr::kNode) == (3u | (9u << 8)));
  CHECK(b.read_csr(csr::kFrame) == 7u);
  CHECK(b.read_csr(csr::kTileWords) == 256u);
  CHECK(b.read_csr(csr::kTileCount) == (32u | (32u << 16)));
  CHECK(r.st.frames_done == 1);
  CHECK(r.st.tx_stall_cycles == 0);
  // The count is deterministic: any change to the board's timing (or the driver's) shows.
  WARN("32 tiles x 256 px, stall-free: " << r.cycles << " cycles");
  CHECK(r.cycles == stall_free_cycles(32));
  b.write_csr(csr::kCtrl, csr::kCtrlClear);
  CHECK(b.read_csr(csr::kBlended) == 0u);

  // Simulation speed of the plain model, stall-free (the speed is measured, not asserted).
  Scenario big = make_scenario(rng, 8, BlendOp::kOver, true, 128, 256, 1.0, 1.0);
  const auto t0 = std::chrono::steady_clock::now();
  const Run rb = run_scenario(b, big);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(rb.out.size() == 128);
  CHECK(rb.cycles == stall_free_cycles(128));  // 33735 (rtl/README.md)
  WARN("board model: " << rb.cycles << " cycles in " << sec << " s = " << rb.cycles / sec / 1e6
                       << " M cycles/s");
}

TEST_CASE("board: a chain of three boards equals the golden composition", "[rtl][board]") {
  // Board k sends to board k+1; each adds its local tiles behind (op over, local behind),
  // so the head's tiles end in front. The link between boards is the driver's queues.
  std::mt19937_64 rng(9);
  const uint16_t ids = 16, words = 64;
  BoardDriver boards[3];
  std::vector<Scenario> sc;
  for (int k = 0; k < 3; ++k) {
    Scenario s = make_scenario(rng, 77, BlendOp::kOver, false, ids, words, 0.0, 0.75);
    s.cfg.node = static_cast<uint8_t>(10 + k);
    s.cfg.next_hop = static_cast<uint8_t>(11 + k);
    sc.push_back(s);
  }
  std::vector<BoardTile> stream;  // what arrives at board k
  for (int k = 0; k < 3; ++k) {
    Scenario& s = sc[k];
    s.cfg.net_tiles = static_cast<uint16_t>(stream.size());
    std::vector<std::vector<uint32_t>> packets;
    for (const auto& t : stream) {
      packet::Header h{static_cast<uint8_t>(s.cfg.node - 1), s.cfg.node, t.frame, t.tile, words};
      packets.push_back(to32(packet::build(h, t.px, 8)));
    }
    const Run r = run_frame(boards[k], s.cfg, packets, s.local);
    const auto want = golden::board_frame(s.cfg, stream, s.local, 8);
    INFO("board " << k);
    CHECK(r.out == want.out);
    CHECK(r.st.frame_done);
    stream = r.out;
  }
  // the chain's result, pixel by pixel: over of the boards' local tiles, board 0 in front
  for (const auto& t : stream) {
    for (size_t i = 0; i < words; ++i) {
      uint64_t acc = 0;
      bool any = false;
      for (int k = 0; k < 3; ++k)
        for (const auto& l : sc[k].local)
          if (l.tile == t.tile) {
            acc = any ? golden::over(acc, l.px[i], 8) : l.px[i];
            any = true;
          }
      REQUIRE(any);
      CHECK(t.px[i] == acc);
    }
  }
}

TEST_CASE("board: random idle and backpressure on rx, DMA and tx change nothing", "[rtl][board]") {
  std::mt19937_64 rng(3);
  const Scenario s = make_scenario(rng, 11, BlendOp::kXor, true, 20, 64);
  std::vector<BoardTile> reference;
  {
    BoardDriver b;
    reference = run_scenario(b, s).out;
  }
  for (const BoardStalls st :
       {BoardStalls{30, 0, 0, 1}, BoardStalls{0, 30, 0, 2}, BoardStalls{0, 0, 30, 3},
        BoardStalls{50, 50, 50, 4}, BoardStalls{90, 10, 90, 5}, BoardStalls{10, 90, 10, 6}}) {
    INFO("idle rx " << st.rx_idle_percent << "% local " << st.local_idle_percent
                    << "%, backpressure " << st.tx_backpressure_percent << "%");
    BoardDriver b;
    b.set_stalls(st);
    const Run r = run_scenario(b, s);
    CHECK(r.out == reference);
    check_against_golden(s, s.net, r);
    CHECK(b.handshake_violations() == 0);
  }
}

// The packet intact (3 in 10) or damaged at random: bits flipped, truncated, too long, a
// wrong length, destination or magic with the CRC recomputed, or payload and trailer hit.
std::vector<uint32_t> damaged(std::vector<uint32_t> p, const BoardFrameConfig& cfg,
                              std::mt19937_64& rng) {
  const unsigned how = rng() % 10;
  if (how < 3) {          // intact
  } else if (how == 3) {  // one bit anywhere
    p[rng() % p.size()] ^= 1u << (rng() % 32);
  } else if (how == 4) {  // 2..8 bits anywhere
    for (unsigned k = 2 + rng() % 7; k > 0; --k) p[rng() % p.size()] ^= 1u << (rng() % 32);
  } else if (how == 5) {  // truncated (tlast early)
    p.resize(1 + rng() % (p.size() - 1));
  } else if (how == 6) {  // too long: words inserted before the trailer
    p.insert(p.end() - 1, 1 + rng() % 3, static_cast<uint32_t>(rng()));
  } else if (how == 7) {  // wrong length field, CRC recomputed
    p[2] = (p[2] & 0xffff0000u) | ((p[2] + 1 + rng() % 5) & 0xffffu);
    const std::vector<uint64_t> w64(p.begin(), p.end() - 1);
    p.back() = packet::crc(w64.data(), w64.size(), 8);
  } else if (how == 8) {  // wrong destination or magic, CRC recomputed
    p[0] ^= (rng() & 1) ? 0x100u << (rng() % 8) : 0x1000000u << (rng() % 8);
    const std::vector<uint64_t> w64(p.begin(), p.end() - 1);
    p.back() = packet::crc(w64.data(), w64.size(), 8);
  } else {  // a payload bit and the trailer both flipped
    p[3 + rng() % cfg.tile_words] ^= 1u << (rng() % 32);
    p.back() ^= 1u << (rng() % 32);
  }
  return p;
}

TEST_CASE("board: corrupted packets are detected, counted and never blended", "[rtl][board]") {
  using rx::classify;  // what the receiver must do with each packet (drivers/rx_verdict.h)
  using rx::kCrc;
  using rx::kGood;
  using rx::kHeader;
  using rx::Kind;
  using rx::kLength;
  std::mt19937_64 rng(4);
  size_t totals[4] = {0, 0, 0, 0};
  for (int round = 0; round < 24; ++round) {
    Scenario s = make_scenario(rng, 50 + round, BlendOp::kOver, round & 1, 24, 32, 0.9, 0.8);
    std::vector<std::vector<uint32_t>> packets;
    std::vector<BoardTile> good;
    size_t expect[4] = {0, 0, 0, 0};
    for (const auto& t : s.net) {
      std::vector<uint32_t> p = damaged(packet_of(s.cfg, t), s.cfg, rng);
      const Kind k = classify(p, s.cfg);
      ++expect[k];
      if (k == kGood) good.push_back(t);
      packets.push_back(std::move(p));
    }
    BoardDriver b;
    const Run r = run_frame(b, s.cfg, packets, s.local, true);
    INFO("round " << round);
    check_against_golden(s, good, r);  // only intact network tiles were ever blended
    CHECK(r.st.net_in == expect[kGood]);
    CHECK(r.st.header_errors == expect[kHeader]);
    CHECK(r.st.length_errors == expect[kLength]);
    CHECK(r.st.crc_errors == expect[kCrc]);
    CHECK(r.st.rx_drops == packets.size() - expect[kGood]);
    CHECK(b.handshake_violations() == 0);
    for (int k = 0; k < 4; ++k) totals[k] += expect[k];
  }
  // every kind of damage was exercised
  WARN("packets intact " << totals[kGood] << ", header " << totals[kHeader] << ", length "
                         << totals[kLength] << ", crc " << totals[kCrc]);
  CHECK(totals[kHeader] > 20);
  CHECK(totals[kLength] > 20);
  CHECK(totals[kCrc] > 20);
}

TEST_CASE("board: the rx buffer never overflows under any credit timing", "[rtl][board]") {
  std::mt19937_64 rng(5);
  for (int round = 0; round < 12; ++round) {
    const Scenario s = make_scenario(rng, 200 + round, BlendOp::kOver, false, 24, 64, 1.0, 0.5);
    BoardDriver b;
    b.set_stalls({static_cast<unsigned>(rng() % 60), static_cast<unsigned>(rng() % 95),
                  static_cast<unsigned>(rng() % 95), rng()});
    std::vector<std::vector<uint32_t>> packets;
    for (const auto& t : s.net) packets.push_back(packet_of(s.cfg, t));
    // The next hop takes packets (returns credits) at a random, often slow, rate.
    const Run r = run_frame(b, s.cfg, packets, s.local, false, 5 + rng() % 95, rng());
    INFO("round " << round);
    CHECK(r.st.overflows == 0);
    CHECK(b.handshake_violations() == 0);  // incl. never more credits than slots
    check_against_golden(s, s.net, r);
  }
  // A sender that ignores credits overruns the buffer: caught, counted, dropped.
  const Scenario s = make_scenario(rng, 300, BlendOp::kOver, false, 24, 64, 1.0, 0.0);
  BoardDriver b;
  b.set_ignore_rx_credits(true);
  b.configure_frame(s.cfg);
  for (const auto& t : s.net) b.push_rx_packet(packet_of(s.cfg, t));
  b.run(20000);  // nobody takes the output: the buffer fills
  const BoardStatus st = b.status();
  CHECK(st.overflows > 0);
  CHECK(st.net_in + st.overflows == s.net.size());
  // Each word of a packet sent without a credit is one violation, and every packet that
  // overflowed was one (a credited packet always finds its slot free).
  const uint64_t words = 64 + 4;
  CHECK(b.handshake_violations() % words == 0);
  CHECK(b.handshake_violations() >= words * st.overflows);
  CHECK(b.handshake_violations() <= words * s.net.size());
}

TEST_CASE("board: a DMA source that withdraws valid before ready is caught", "[rtl][board]") {
  // The withdrawn word is offered again later, so the tiles would still be right: only
  // the handshake checks can tell the faulty source from a good one. Both catch it: the
  // driver's count, and the RTL's assertion on the DMA stream (sepia_tile_align's
  // u_check_loc.valid_held), which stops the run.
  std::mt19937_64 rng(12);
  const Scenario s = make_scenario(rng, 40, BlendOp::kOver, true, 16, 32, 0.5, 1.0);
  for (const bool faulty : {false, true}) {
    INFO("faulty DMA " << faulty);
    BoardDriver b;
    // Backpressure on tx stalls the core, so DMA words wait unaccepted for a while.
    b.set_stalls({0, 20, 70, 4});
    b.set_faulty_dma(faulty);
    if (faulty) {
      CHECK_THROWS_WITH(run_scenario(b, s), Catch::Contains("board RTL stopped"));
      CHECK(b.handshake_violations() > 0);
    } else {
      check_against_golden(s, s.net, run_scenario(b, s));
      CHECK(b.handshake_violations() == 0);
    }
  }
}

TEST_CASE("board: an RTL assertion that fires stops the run with an exception", "[rtl][board]") {
  // sepia_net_tx asserts (no_credit_beyond_all, rtl/sepia_assert.vh) that no credit comes
  // back while it holds all of them. A next hop that returns a packet's credit twice (once as it
  // completes, once as it is popped) breaks that, and the driver throws instead of clocking on.
  std::mt19937_64 rng(13);
  const Scenario s = make_scenario(rng, 50, BlendOp::kOver, false, 4, 16, 1.0, 1.0);
  BoardDriver b;
  b.set_tx_auto_credit(true);
  b.configure_frame(s.cfg);
  for (const auto& t : s.net) b.push_rx_packet(packet_of(s.cfg, t));
  for (const auto& t : s.local) b.push_local_tile(t.tile, to32(t.px));
  b.run(5000);
  REQUIRE(b.tx_packets() > 0);
  b.set_tx_auto_credit(false);
  TxPacket p;
  REQUIRE(b.pop_tx_packet(&p));  // a second credit for a packet already credited
  // The board is quiescent, so run() would not clock: a register write clocks one cycle.
  CHECK_THROWS_WITH(b.write_csr(csr::kFrame, s.cfg.frame), Catch::Contains("board RTL stopped"));
  CHECK_THROWS_WITH(b.write_csr(csr::kFrame, s.cfg.frame), Catch::Contains("board RTL stopped"));
}

TEST_CASE("board: stale, duplicate, out-of-order and out-of-range tiles are dropped",
          "[rtl][board]") {
  std::mt19937_64 rng(6);
  Scenario s = make_scenario(rng, 40, BlendOp::kAtop, false, 16, 32, 0.8, 0.8);
  // The network brings: a tile of frame 39 first, a duplicate, one out of order, one with
  // an id beyond the frame's range; the host's DMA one out of order and one out of range.
  // The out-of-range tiles come before the last good one of their stream, while the
  // frame's count is not yet reached, so only their id can drop them.
  std::vector<BoardTile> net = s.net;
  BoardTile stale = net[0];
  stale.frame = 39;
  net.insert(net.begin(), stale);
  // A duplicate of the tile before, in a packet of its own (its own sequence number: not a
  // resend, which the receiver drops before the aligner sees it).
  net.insert(net.begin() + 3, net[2]);
  net.insert(net.begin() + 6, net[1]);  // an old id again: out of order
  BoardTile far = net.back();
  far.tile = s.cfg.tile_ids;  // the first id out of range
  net.insert(net.end() - 1, far);
  std::vector<BoardTile> local = s.local;
  local.insert(local.begin() + 4, local[1]);  // out of order
  BoardTile far_local = local.back();
  far_local.tile = s.cfg.tile_ids;
  local.insert(local.end() - 1, far_local);
  std::vector<std::vector<uint32_t>> packets;
  uint8_t seq = 0;
  for (const auto& t : net) packets.push_back(packet_of(s.cfg, t, seq++));
  BoardDriver b;
  const Run r = run_frame(b, s.cfg, packets, local);
  const auto want = golden::board_frame(s.cfg, net, local, 8);
  CHECK(want.counts.stale == 1);
  CHECK(want.counts.net_bad == 3);
  CHECK(want.counts.local_bad == 2);
  CHECK(want.done);
  CHECK(r.out == want.out);
  CHECK(r.st.stale == 1);
  CHECK(r.st.net_bad == 3);
  CHECK(r.st.local_bad == 2);
  CHECK(r.st.blended == want.counts.blended);
}

TEST_CASE("board: frames back to back with a new operator and order each", "[rtl][board]") {
  BoardDriver b;
  std::mt19937_64 rng(7);
  const BlendOp ops[] = {BlendOp::kOver, BlendOp::kMax, BlendOp::kSaturate, BlendOp::kMin,
                         BlendOp::kAdd};
  for (unsigned f = 0; f < 5; ++f) {
    const Scenario s = make_scenario(rng, 1000 + f, ops[f], f & 1, 12, 128);
    const Run r = run_scenario(b, s);
    const auto want = golden::board_frame(s.cfg, s.net, s.local, 8);
    CHECK(r.out == want.out);
  }
  CHECK(b.status().frames_done == 5);
}

TEST_CASE("board: FST tracing switched on at run time on the traced model only", "[rtl][board]") {
  CHECK_THROWS_AS(BoardDriver(false).open_trace("x.fst"), std::logic_error);
  const std::string path = "test_rtl_board_top_trace.fst";
  std::remove(path.c_str());
  std::mt19937_64 rng(8);
  const Scenario s = make_scenario(rng, 1, BlendOp::kOver, false, 4, 16);
  {
    BoardDriver b(true);
    CHECK(b.traced());
    b.open_trace(path);
    b.trace(false);
    run_scenario(b, s);
    b.trace(true);
    const Run r = run_scenario(b, make_scenario(rng, 2, BlendOp::kOver, false, 4, 16));
    CHECK(r.out.size() > 0);
    b.close_trace();
  }
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  CHECK(f.good());
  CHECK(f.tellg() > 1000);
}

TEST_CASE("board: the next frame configured while this one drains keeps each its next hop",
          "[rtl][board]") {
  std::mt19937_64 rng(10);
  Scenario a = make_scenario(rng, 500, BlendOp::kOver, false, 8, 64, 1.0, 1.0);
  Scenario c = make_scenario(rng, 501, BlendOp::kXor, true, 8, 64, 1.0, 1.0);
  c.cfg.next_hop = 12;
  BoardDriver b;
  b.set_tx_auto_credit(true);
  b.configure_frame(a.cfg);
  for (const auto& t : a.net) b.push_rx_packet(packet_of(a.cfg, t));
  for (const auto& t : a.local) b.push_local_tile(t.tile, to32(t.px));
  for (int i = 0; i < 100000 && !(b.read_csr(csr::kStatus) & 2); ++i) b.run(1);
  REQUIRE(b.status().frame_done);
  const uint32_t sent_before = b.read_csr(csr::kTilesOut);
  CHECK(sent_before < a.net.size());  // the last tile is still on its way
  b.configure_frame(c.cfg);
  for (const auto& t : c.net) b.push_rx_packet(packet_of(c.cfg, t));
  for (const auto& t : c.local) b.push_local_tile(t.tile, to32(t.px));
  b.run(200000);
  std::vector<BoardTile> out_a, out_c;
  TxPacket p;
  while (b.pop_tx_packet(&p)) {
    const auto q = packet::parse(std::vector<uint64_t>(p.words.begin(), p.words.end()), 8);
    REQUIRE(q.error == packet::Error::kNone);
    if (q.header.frame == a.cfg.frame) {
      CHECK(p.destination == a.cfg.next_hop);
      out_a.push_back({q.header.frame, q.header.tile, q.payload});
    } else {
      CHECK(p.destination == c.cfg.next_hop);
      out_c.push_back({q.header.frame, q.header.tile, q.payload});
    }
  }
  CHECK(out_a == golden::board_frame(a.cfg, a.net, a.local, 8).out);
  CHECK(out_c == golden::board_frame(c.cfg, c.net, c.local, 8).out);
}

// The over build (sepia_board_top with OpMask = src | over, BoardBuild::kOver) is the full
// board on the operators it keeps: the same packets, counters and cycle counts, frame by
// frame, under random stalls; an operator it lacks blends to zero, so the driver refuses it.
TEST_CASE("board: the over build is cycle-exact with the full build on src and over",
          "[rtl][board][build]") {
  BoardDriver full(false, BoardBuild::kFull), over(false, BoardBuild::kOver);
  CHECK(over.build() == BoardBuild::kOver);
  CHECK(BoardDriver::build_ops(BoardBuild::kOver) ==
        ((1u << static_cast<unsigned>(BlendOp::kSrc)) |
         (1u << static_cast<unsigned>(BlendOp::kOver))));
  const BoardStalls stalls{20, 20, 20, 9};
  full.set_stalls(stalls);
  over.set_stalls(stalls);
  std::mt19937_64 rng(11);
  uint32_t frame = 1;
  for (int i = 0; i < 12; ++i) {
    const BlendOp op = i % 3 == 2 ? BlendOp::kSrc : BlendOp::kOver;
    const Scenario s = make_scenario(rng, frame++, op, i % 2 == 0, 6, 64);
    full.write_csr(csr::kCtrl, csr::kCtrlClear);  // the counters count this frame only
    over.write_csr(csr::kCtrl, csr::kCtrlClear);
    const Run a = run_scenario(full, s), b = run_scenario(over, s);
    check_against_golden(s, s.net, b);
    REQUIRE(a.out.size() == b.out.size());
    for (size_t k = 0; k < a.out.size(); ++k) CHECK(a.out[k] == b.out[k]);
    CHECK(a.cycles == b.cycles);
    CHECK(a.st.cycles == b.st.cycles);
    CHECK(a.st.tx_stall_cycles == b.st.tx_stall_cycles);
  }
  golden::BoardFrameConfig cfg;
  cfg.op = BlendOp::kMax;
  cfg.tile_words = 16;
  cfg.tile_ids = 1;
  CHECK_THROWS_WITH(over.configure_frame(cfg), Catch::Contains("no operator 14"));
  CHECK_NOTHROW(full.configure_frame(cfg));
}

// BoardDriver skips the clock's low-phase eval (board_driver.cpp, cycle(): Verilator's
// memory of the clock set instead, the DMA acceptance read from loc_taken_o after the
// edge). A board clocked so is the board clocked with an eval at both phases, byte for
// byte: the model's whole state after every cycle, for each build, through frames with
// random stalls on every stream and a faulty DMA source, and the same packets and counts.
// Two models differ from the start in Verilator's pointers (the module's name, the symbol
// table) and in the padding between members (heap garbage, never written): those bytes,
// the ones that differ out of reset, are left out, and they must be few.
TEST_CASE("board: skipping the low-phase eval leaves the same state after every cycle",
          "[rtl][board][build]") {
  for (const BoardBuild build : {BoardBuild::kFull, BoardBuild::kOver}) {
    for (const bool faulty : {false, true}) {
      INFO("build " << to_string(build) << ", faulty DMA " << faulty);
      BoardDriver lazy(false, build), settled(false, build);
      settled.set_settle_low_phase(true);
      CHECK(lazy.lazy_low_phase());  // Verilator 5.006's edge memory is known
      CHECK_FALSE(settled.lazy_low_phase());
      const BoardStalls stalls{25, 25, 25, 3};
      lazy.set_stalls(stalls);
      settled.set_stalls(stalls);
      lazy.set_faulty_dma(faulty);
      settled.set_faulty_dma(faulty);
      std::vector<bool> apart;
      {
        const auto x = lazy.state_bytes(), y = settled.state_bytes();
        REQUIRE(x.size() == y.size());
        for (size_t i = 0; i < x.size(); ++i) apart.push_back(x[i] != y[i]);
        CHECK(std::count(apart.begin(), apart.end(), true) < 64);
      }
      std::mt19937_64 rng(31);
      uint64_t cycles = 0, differ = 0, taken = 0;
      for (uint32_t frame = 1; frame <= 3; ++frame) {
        const BlendOp op = frame == 2 ? BlendOp::kSrc : BlendOp::kOver;
        const Scenario s = make_scenario(rng, frame, op, frame % 2 == 0, 5, 32);
        for (BoardDriver* b : {&lazy, &settled}) {
          b->set_tx_auto_credit(true);
          b->configure_frame(s.cfg);
          for (const auto& t : s.net) b->push_rx_packet(packet_of(s.cfg, t));
          for (const auto& t : s.local) b->push_local_tile(t.tile, to32(t.px));
        }
        for (int k = 0; k < 20000 && !(lazy.quiescent() && settled.quiescent()); ++k) {
          const size_t before = lazy.local_pending();
          bool threw[2] = {false, false};
          try {
            lazy.run(1);
          } catch (const std::runtime_error&) {
            threw[0] = true;
          }
          try {
            settled.run(1);
          } catch (const std::runtime_error&) {
            threw[1] = true;
          }
          REQUIRE(threw[0] == threw[1]);
          ++cycles;
          taken += lazy.local_pending() < before;
          const auto x = lazy.state_bytes(), y = settled.state_bytes();
          for (size_t i = 0; i < x.size(); ++i) differ += !apart[i] && x[i] != y[i];
          CHECK(lazy.handshake_violations() == settled.handshake_violations());
          if (threw[0]) break;  // the faulty source's first broken rule stops both alike
        }
        if (faulty) break;
        TxPacket a, b;
        while (lazy.pop_tx_packet(&a)) {
          REQUIRE(settled.pop_tx_packet(&b));
          CHECK(a.words == b.words);
          CHECK(a.cycle == b.cycle);
        }
        CHECK_FALSE(settled.pop_tx_packet(&b));
      }
      CHECK(differ == 0);
      CHECK(cycles > (faulty ? 0u : 500u));
      if (!faulty) CHECK(taken > 0);  // DMA tiles went in: loc_taken_o was read as taken
      CHECK(lazy.cycles() == settled.cycles());
      if (faulty) CHECK(lazy.handshake_violations() > 0);
    }
  }
}

// A stall-free batch without a waveform or settling eval runs the cycle compiled with
// those off (BoardDriver::clock_cycles<true>); a settled board (set_settle_low_phase) runs
// the general one. The two leave the same state after every cycle, and the same packets,
// answers, start cycles, counters and rule checks, through frames with and without credits
// returned at once, and after batches with tx backpressure (a word they left held is
// still checked by the plain cycle).
namespace {

// Two drivers of the same inputs: every tx packet and every rx answer one gave, the other
// gave the same, at the same cycle (and nothing more). Counts what was drained.
void drain_same_tx(BoardDriver& a, BoardDriver& b, uint64_t& packets, uint64_t& words) {
  TxPacket x, y;
  while (a.pop_tx_packet(&x)) {
    REQUIRE(b.pop_tx_packet(&y));
    CHECK(x.words == y.words);
    CHECK(x.destination == y.destination);
    CHECK(x.cycle == y.cycle);
    ++packets;
    words += x.words.size();
  }
  CHECK_FALSE(b.pop_tx_packet(&y));
}
void drain_same_answers(BoardDriver& a, BoardDriver& b, uint64_t& answers, uint64_t& nacks) {
  RxAnswer x, y;
  while (a.pop_rx_answer(&x)) {
    REQUIRE(b.pop_rx_answer(&y));
    CHECK(x.nack == y.nack);
    CHECK(x.seq == y.seq);
    CHECK(x.cycle == y.cycle);
    ++answers;
    nacks += x.nack;
  }
  CHECK_FALSE(b.pop_rx_answer(&y));
}

}  // namespace

TEST_CASE("board: the plain cycle equals the general one, cycle for cycle", "[rtl][board][build]") {
  for (const BoardBuild build : {BoardBuild::kFull, BoardBuild::kOver}) {
    INFO("build " << to_string(build));
    BoardDriver plain(false, build), general(false, build);
    general.set_settle_low_phase(true);
    std::vector<bool> apart;
    {
      const auto x = plain.state_bytes(), y = general.state_bytes();
      REQUIRE(x.size() == y.size());
      for (size_t i = 0; i < x.size(); ++i) apart.push_back(x[i] != y[i]);
    }
    std::mt19937_64 rng(47);
    uint64_t cycles = 0, differ = 0, words = 0, packets = 0, stalled_before = 0;
    for (uint32_t frame = 1; frame <= 3; ++frame) {
      const BlendOp op = frame == 2 ? BlendOp::kSrc : BlendOp::kOver;
      const Scenario s = make_scenario(rng, frame, op, frame % 2 == 0, 5, 32);
      const bool auto_credit = frame != 2;
      for (BoardDriver* b : {&plain, &general}) {
        b->set_tx_auto_credit(auto_credit);
        // frame 3 starts with tx backpressure, taken off after 60 batches below
        b->set_stalls(frame == 3 ? BoardStalls{0, 0, 60, 9} : BoardStalls{});
        b->configure_frame(s.cfg);
        for (const auto& t : s.net) b->push_rx_packet(packet_of(s.cfg, t));
        for (const auto& t : s.local) b->push_local_tile(t.tile, to32(t.px));
      }
      for (int k = 0; k < 20000 && !(plain.quiescent() && general.quiescent()); ++k) {
        if (frame == 3 && k == 60) {
          // the tx stream had started (both read: the register bus is in the state)
          stalled_before += plain.status().tx_stall_cycles > 0;
          CHECK(general.status().tx_stall_cycles == plain.status().tx_stall_cycles);
          plain.set_stalls(BoardStalls{});
          general.set_stalls(BoardStalls{});
        }
        plain.run(1 + k % 3);  // batches of 1 to 3 cycles
        general.run(1 + k % 3);
        ++cycles;
        const auto x = plain.state_bytes(), y = general.state_bytes();
        for (size_t i = 0; i < x.size(); ++i) differ += !apart[i] && x[i] != y[i];
        REQUIRE(plain.cycles() == general.cycles());
        CHECK(plain.handshake_violations() == general.handshake_violations());
        TxPacket a, b;
        if (!auto_credit && plain.tx_packets() > 0) {  // the next hop takes one, credit back
          REQUIRE(plain.pop_tx_packet(&a));
          REQUIRE(general.pop_tx_packet(&b));
          CHECK(a.words == b.words);
          CHECK(a.cycle == b.cycle);
          ++packets;
          words += a.words.size();
        }
      }
      uint64_t answers = 0, nacks = 0;
      drain_same_tx(plain, general, packets, words);
      drain_same_answers(plain, general, answers, nacks);
      uint64_t sa = 0, sb = 0;
      while (plain.pop_rx_start(&sa)) {
        REQUIRE(general.pop_rx_start(&sb));
        CHECK(sa == sb);
      }
      CHECK_FALSE(general.pop_rx_start(&sb));
    }
    const BoardStatus x = plain.status(), y = general.status();
    CHECK(x.tiles_out == y.tiles_out);
    CHECK(x.blended == y.blended);
    CHECK(x.tx_stall_cycles == y.tx_stall_cycles);
    CHECK(x.cycles == y.cycles);
    CHECK(x.tiles_out > 10);
    CHECK(differ == 0);
    CHECK(stalled_before == 1);
    CHECK(packets > 10);
    CHECK(words > 300);
    CHECK(plain.handshake_violations() == 0);
  }
}

// The traced build keeps the next-state blocks combinational (SEPIA_COMB_NEXT_STATE,
// rtl/sepia_edge.vh: the form yosys reads, and the receiver's and transmitter's CRC step
// through sepia_crc32); the untraced full build evaluates them at the clock edge, with the
// CRC step called there. The two are one board at the ports, cycle for cycle: the DMA
// words taken, every packet sent (words and cycle), every answer (kind, sequence number,
// cycle) and every counter, through frames of intact and damaged packets, several
// operators and random stalls on every stream.
TEST_CASE("board: the traced build's combinational next state is the edge form, cycle for cycle",
          "[rtl][board][build]") {
  BoardDriver comb(true), edge(false);
  const BoardStalls stalls{25, 25, 25, 7};
  comb.set_stalls(stalls);
  edge.set_stalls(stalls);
  std::mt19937_64 rng(41);
  uint64_t cycles = 0, sent = 0, sent_words = 0, answers = 0, dropped = 0;
  const BlendOp ops[] = {BlendOp::kOver, BlendOp::kXor, BlendOp::kSaturate, BlendOp::kSrc};
  for (uint32_t round = 0; round < 8; ++round) {
    INFO("round " << round);
    const Scenario s = make_scenario(rng, 70 + round, ops[round % 4], round & 1, 12, 32, 0.9, 0.8);
    std::vector<std::vector<uint32_t>> packets;
    for (const auto& t : s.net) packets.push_back(damaged(packet_of(s.cfg, t), s.cfg, rng));
    for (BoardDriver* b : {&comb, &edge}) {
      b->set_tx_auto_credit(true);
      b->configure_frame(s.cfg);
      for (const auto& p : packets) b->push_rx_packet(p);
      for (const auto& t : s.local) b->push_local_tile(t.tile, to32(t.px));
    }
    bool ended = false;
    for (int k = 0; k < 40000 && !(ended && comb.quiescent() && edge.quiescent()); ++k) {
      if (!ended && comb.rx_pending() == 0 && edge.rx_pending() == 0) {
        comb.end_network();  // damaged packets leave the frame short: close it
        edge.end_network();
        ended = true;
      }
      comb.run(1);
      edge.run(1);
      ++cycles;
      REQUIRE(comb.local_pending() == edge.local_pending());
      drain_same_tx(comb, edge, sent, sent_words);
      drain_same_answers(comb, edge, answers, dropped);
    }
    const BoardStatus p = comb.status(), q = edge.status();
    CHECK(p.frame_done);
    CHECK(p.frame_done == q.frame_done);
    CHECK(p.frame_active == q.frame_active);
    CHECK(p.tx_credits == q.tx_credits);
    const uint32_t BoardStatus::*counters[] = {
        &BoardStatus::net_in,         &BoardStatus::tiles_out,       &BoardStatus::crc_errors,
        &BoardStatus::header_errors,  &BoardStatus::length_errors,   &BoardStatus::overflows,
        &BoardStatus::rx_drops,       &BoardStatus::stale,           &BoardStatus::net_bad,
        &BoardStatus::local_bad,      &BoardStatus::blended,         &BoardStatus::pass_net,
        &BoardStatus::pass_local,     &BoardStatus::tx_stall_cycles,
        &BoardStatus::credit_wait_cycles, &BoardStatus::cycles,      &BoardStatus::frames_done,
        &BoardStatus::acks_sent,      &BoardStatus::nacks_sent,      &BoardStatus::duplicates};
    for (const auto c : counters) CHECK(p.*c == q.*c);
  }
  WARN("cycles " << cycles << ", packets sent " << sent << ", answers " << answers << ", NACKs "
                  << dropped);
  CHECK(comb.cycles() == edge.cycles());
  CHECK(comb.handshake_violations() == 0);
  CHECK(edge.handshake_violations() == 0);
  CHECK(cycles > 5000);
  CHECK(sent > 40);      // packets went out
  CHECK(dropped > 10);   // and damaged ones were dropped: the receiver's error paths ran
  CHECK(answers > dropped);
}

// The over build's pruned operators blend as the unused codes do, to transparent black
// (written to the OP register directly: the driver would refuse them).
TEST_CASE("board: the over build blends an operator it lacks to zero", "[rtl][board][build]") {
  BoardDriver over(false, BoardBuild::kOver);
  std::mt19937_64 rng(12);
  // kDepth too: the over build's aligner pairs no depth words (sepia_tile_align's Pairs
  // 0), so its tiles blend word by word, to zero, the depth words as well.
  for (const BlendOp op :
       {BlendOp::kAdd, BlendOp::kSaturate, BlendOp::kMax, BlendOp::kIn, BlendOp::kDepth}) {
    Scenario s =
        make_scenario(rng, 50 + static_cast<uint32_t>(op), BlendOp::kOver, false, 4, 16, 1.0, 1.0);
    over.configure_frame(s.cfg);
    over.write_csr(csr::kOp, static_cast<uint32_t>(op));
    over.write_csr(csr::kCtrl, csr::kCtrlStart);
    for (const auto& t : s.net) over.push_rx_packet(packet_of(s.cfg, t));
    for (const auto& t : s.local) over.push_local_tile(t.tile, to32(t.px));
    over.set_tx_auto_credit(true);
    for (int g = 0; g < 100 && !over.quiescent(); ++g) over.run(1024);
    REQUIRE(over.quiescent());
    size_t packets = 0, nonzero = 0;
    TxPacket p;
    while (over.pop_tx_packet(&p)) {
      const auto q = packet::parse(std::vector<uint64_t>(p.words.begin(), p.words.end()), 8);
      REQUIRE(q.error == packet::Error::kNone);
      ++packets;
      for (const auto w : q.payload) nonzero += w != 0;
    }
    CHECK(packets == 4);
    CHECK(nonzero == 0);
  }
}

// Frame ids are 32 bits and wrap: every bit of the id is carried through the receive
// buffer's slots and compared (the aligner's frame difference is modulo 2^32), so frames
// across 2^31 and across the wrap to 0 blend as any others.
TEST_CASE("board: frame ids across 2^31 and across the 32-bit wrap", "[rtl][board]") {
  BoardDriver b;
  b.set_stalls(BoardStalls{30, 30, 30, 4});
  std::mt19937_64 rng(21);
  for (const uint32_t first : {0x7ffffffeu, 0xfffffffdu}) {
    for (uint32_t k = 0; k < 5; ++k) {
      const Scenario s = make_scenario(rng, first + k, BlendOp::kOver, k % 2 == 1, 5, 64);
      b.write_csr(csr::kCtrl, csr::kCtrlClear);
      const Run r = run_scenario(b, s);
      INFO("frame 0x" << std::hex << s.cfg.frame);
      check_against_golden(s, s.net, r);
      for (const auto& t : r.out) CHECK(t.frame == s.cfg.frame);
    }
  }
}

// ---- depth frames (op depth): every pixel two words, its colour word then its depth
// word (depth in [23:0]), on the link, on the DMA stream and in the packets sent ----
namespace {

// run_scenario at the board's width (link and DMA words of 4 x width bits), stall-free
// unless the board has stalls set; packets parsed at that width.
Run run_wide(BoardDriver& b, const Scenario& s) {
  Run r;
  const unsigned w = b.width();
  b.set_tx_auto_credit(true);
  const uint64_t c0 = b.cycles();
  b.configure_frame(s.cfg);
  for (const auto& t : s.net) {
    packet::Header h{kUpstream, s.cfg.node, t.frame, t.tile, static_cast<uint16_t>(t.px.size())};
    b.push_rx_packet(packet::build(h, t.px, w));
  }
  for (const auto& t : s.local) b.push_local_tile(t.tile, t.px);
  for (int guard = 0; guard < 100000; ++guard) {
    b.run(2048);
    TxPacket p;
    while (b.pop_tx_packet(&p)) {
      const packet::Parsed q = packet::parse(p.words, w);
      if (q.error != packet::Error::kNone || q.header.source != s.cfg.node ||
          q.header.destination != s.cfg.next_hop || q.header.frame != s.cfg.frame ||
          q.header.length != s.cfg.tile_words) {
        ++r.bad_packets;
        continue;
      }
      r.out.push_back({q.header.frame, q.header.tile, q.payload});
      r.done_at.push_back(p.cycle - c0);
    }
    if (b.quiescent() && b.tx_packets() == 0) break;
  }
  r.st = b.status();
  r.cycles = b.cycles() - c0;
  return r;
}

// Every word of every tile sent (colour and depth) against the golden depth frame, and
// this frame's counters (the board's are cumulative: `before` is the status before it).
void check_depth_frame(const Scenario& s, const Run& r, const BoardStatus& before, unsigned width) {
  const auto want = s.cfg.op == BlendOp::kDepth
                        ? test::depth_board_frame(s.cfg, s.net, s.local, width)
                        : golden::board_frame(s.cfg, s.net, s.local, width);
  REQUIRE(want.done);
  CHECK(r.bad_packets == 0);
  REQUIRE(r.out.size() == want.out.size());
  size_t bad_words = 0, words = 0;
  for (size_t i = 0; i < r.out.size(); ++i) {
    CHECK(r.out[i].tile == want.out[i].tile);
    REQUIRE(r.out[i].px.size() == want.out[i].px.size());
    for (size_t k = 0; k < r.out[i].px.size(); ++k, ++words)
      bad_words += r.out[i].px[k] != want.out[i].px[k];
  }
  CHECK(words == want.out.size() * s.cfg.tile_words);
  CHECK(bad_words == 0);
  CHECK(r.st.blended - before.blended == want.counts.blended);
  CHECK(r.st.pass_net - before.pass_net == want.counts.pass_net);
  CHECK(r.st.pass_local - before.pass_local == want.counts.pass_local);
  CHECK(r.st.frames_done - before.frames_done == 1);
  CHECK(r.st.overflows == 0);
  CHECK(r.st.header_errors == 0);
}

}  // namespace

// Random 16x16 tiles with depth (512 words: the receive slot's size), blended, passed on
// from the network alone and from the host alone, local in front and behind.
TEST_CASE("board: depth frames of 16x16 tiles equal the golden depth compare, word by word",
          "[rtl][board][depth]") {
  BoardDriver b;
  std::mt19937_64 rng(31);
  for (int f = 0; f < 6; ++f) {
    const bool front = f % 2 == 1;
    INFO("frame " << f << ", local front " << front);
    const Scenario s = make_scenario(rng, 300 + f, BlendOp::kDepth, front, 12, 512);
    const BoardStatus before = b.status();
    const Run r = run_wide(b, s);
    check_depth_frame(s, r, before, 8);
    CHECK(r.st.blended - before.blended > 0);
  }
  CHECK(b.handshake_violations() == 0);
}

// Stall-free, every tile blended: the link carries one word a clock (one pixel every two),
// so a depth frame's packets leave as those of an over frame of as many words do (512:
// 256 pixels with depth, or 512 without), each one cycle later: a blended tile's first
// pixel reaches the core a cycle later (its colour words wait for its depth words), and
// from then on the transmitter, one word a clock, sets the pace for both.
TEST_CASE("board: a stall-free depth frame runs at one link word a clock", "[rtl][board][depth]") {
  std::mt19937_64 rng(32);
  const uint64_t n = 16, words = 512 + 4;
  Run r[2];
  for (const bool depth : {false, true}) {
    BoardDriver b;
    const Scenario s =
        make_scenario(rng, 40, depth ? BlendOp::kDepth : BlendOp::kOver, true, n, 512, 1.0, 1.0);
    r[depth] = run_wide(b, s);
    check_depth_frame(s, r[depth], BoardStatus{}, 8);
    CHECK(r[depth].st.tx_stall_cycles == 0);
    REQUIRE(r[depth].done_at.size() == n);
  }
  for (size_t k = 0; k < n; ++k) CHECK(r[1].done_at[k] == r[0].done_at[k] + 1);
  // packet k completes (k + 1) x (words + 1) cycles after the first starts: link-bound
  for (size_t k = 1; k < n; ++k) CHECK(r[1].done_at[k] - r[1].done_at[k - 1] == words + 1);
  WARN("16 tiles x 512 words (16x16 with depth), stall-free: last packet done at cycle "
       << r[1].done_at.back() << " (over, 512 pixels: " << r[0].done_at.back() << ")");
  const uint64_t done = words + 9 + n * words + (n - 1);
  CHECK(r[1].cycles == 7 + (done + 63) / 64 * 64);
}

// The corner cases, each pixel's winner written out: equal depths (src wins: the local
// pixel when local is in front, else the network's), depth 0 against anything, 0xFFFFFF
// (far, colour 0) on one side and on both, and tiles present on one side only (passed on
// with their depth words unchanged).
TEST_CASE("board: depth frame corner cases: ties, depth 0, far, one-sided tiles",
          "[rtl][board][depth]") {
  struct Px {
    uint32_t net_rgba, net_z, loc_rgba, loc_z;
  };
  constexpr uint32_t kFar = test::kDepthMask;
  const Px px[] = {
      {0x11223344, 100, 0x55667788, 100},        // tie
      {0x11223344, 0, 0x55667788, 0},            // tie at 0
      {0x00000000, kFar, 0x00000000, kFar},      // both far
      {0x00000000, kFar, 0xa0b0c0d0, 7},         // network far
      {0x01020304, 0xFFFFFE, 0x00000000, kFar},  // local far, network just nearer
      {0xdeadbeef, 0, 0x0badf00d, 1},            // network at 0
      {0xdeadbeef, 1, 0x0badf00d, 0},            // local at 0
      {0xffffffff, 0x800000, 0x80808080, 0x7fffff},
  };
  const size_t n = sizeof px / sizeof px[0];
  for (const bool front : {false, true}) {
    INFO("local front " << front);
    Scenario s;
    s.cfg.op = BlendOp::kDepth;
    s.cfg.local_front = front;
    s.cfg.node = 3;
    s.cfg.next_hop = 9;
    s.cfg.frame = 60 + front;
    s.cfg.tile_words = static_cast<uint16_t>(2 * n);
    s.cfg.tile_ids = 4;
    BoardTile net0{s.cfg.frame, 0, {}}, loc0{s.cfg.frame, 0, {}};
    std::vector<uint64_t> want0;
    for (const Px& p : px) {
      net0.px.insert(net0.px.end(), {p.net_rgba, p.net_z});
      loc0.px.insert(loc0.px.end(), {p.loc_rgba, p.loc_z});
      // src = the pixel in front; it wins when not farther
      const uint32_t src_rgba = front ? p.loc_rgba : p.net_rgba, src_z = front ? p.loc_z : p.net_z;
      const uint32_t dst_rgba = front ? p.net_rgba : p.loc_rgba, dst_z = front ? p.net_z : p.loc_z;
      if (src_z <= dst_z)
        want0.insert(want0.end(), {src_rgba, src_z});
      else
        want0.insert(want0.end(), {dst_rgba, dst_z});
    }
    // tile 1 only on the network, tile 3 only local: their words go on as they came
    BoardTile net1{s.cfg.frame, 1, net0.px}, loc3{s.cfg.frame, 3, loc0.px};
    s.net = {net0, net1};
    s.local = {loc0, loc3};
    s.cfg.net_tiles = 2;
    s.cfg.local_tiles = 2;
    BoardDriver b;
    const Run r = run_wide(b, s);
    REQUIRE(r.out.size() == 3);
    CHECK(r.out[0].tile == 0);
    CHECK(r.out[0].px == want0);
    CHECK(r.out[1].tile == 1);
    CHECK(r.out[1].px == net1.px);
    CHECK(r.out[2].tile == 3);
    CHECK(r.out[2].px == loc3.px);
    check_depth_frame(s, r, BoardStatus{}, 8);
    CHECK(r.st.blended == 1);
    CHECK(r.st.pass_net == 1);
    CHECK(r.st.pass_local == 1);
  }
}

// Depth frames between frames of other operators on one board, at each width the board
// top is built at, under random stalls: a depth frame leaves no trace in the next frame,
// and the next frame none in it.
TEST_CASE("board: depth and other frames back to back, at 8, 12 and 16 bits, with stalls",
          "[rtl][board][depth]") {
  const BlendOp ops[] = {BlendOp::kOver,  BlendOp::kDepth, BlendOp::kXor,   BlendOp::kDepth,
                         BlendOp::kDepth, BlendOp::kMax,   BlendOp::kDepth, BlendOp::kSrc};
  for (const unsigned width : {8u, 12u, 16u}) {
    for (const bool stalls : {false, true}) {
      BoardDriver b(false, BoardBuild::kFull, width);
      if (stalls) b.set_stalls(BoardStalls{25, 25, 25, width});
      std::mt19937_64 rng(40 + width);
      uint32_t frame = 700;
      for (size_t f = 0; f < sizeof ops / sizeof ops[0]; ++f) {
        INFO("width " << width << ", stalls " << stalls << ", frame " << f << ": "
                      << golden::blend_op_name(ops[f]));
        const uint16_t words = ops[f] == BlendOp::kDepth ? 128 : 64;
        const Scenario s =
            make_scenario(rng, frame++, ops[f], (f / 2) % 2 == 1, 10, words, 0.7, 0.7, width);
        const BoardStatus before = b.status();
        const Run r = run_wide(b, s);
        check_depth_frame(s, r, before, width);
      }
      CHECK(b.handshake_violations() == 0);
    }
  }
}

// A depth frame configured while an over frame drains, and an over frame while a depth
// frame drains: each tile keeps the operator (and word format) it started with.
TEST_CASE("board: a depth frame configured while another frame drains, and the reverse",
          "[rtl][board][depth]") {
  for (const bool depth_first : {false, true}) {
    INFO("depth first " << depth_first);
    std::mt19937_64 rng(50 + depth_first);
    const BlendOp op_a = depth_first ? BlendOp::kDepth : BlendOp::kOver;
    const BlendOp op_c = depth_first ? BlendOp::kOver : BlendOp::kDepth;
    const Scenario a = make_scenario(rng, 500, op_a, false, 8, 128, 1.0, 1.0);
    const Scenario c = make_scenario(rng, 501, op_c, true, 8, 128, 1.0, 1.0);
    BoardDriver b;
    b.set_tx_auto_credit(true);
    b.configure_frame(a.cfg);
    for (const auto& t : a.net) b.push_rx_packet(packet_of(a.cfg, t));
    for (const auto& t : a.local) b.push_local_tile(t.tile, to32(t.px));
    for (int i = 0; i < 100000 && !(b.read_csr(csr::kStatus) & 2); ++i) b.run(1);
    REQUIRE(b.status().frame_done);
    CHECK(b.read_csr(csr::kTilesOut) < a.net.size());  // the last tile is still on its way
    b.configure_frame(c.cfg);
    for (const auto& t : c.net) b.push_rx_packet(packet_of(c.cfg, t));
    for (const auto& t : c.local) b.push_local_tile(t.tile, to32(t.px));
    b.run(200000);
    std::vector<BoardTile> out_a, out_c;
    TxPacket p;
    while (b.pop_tx_packet(&p)) {
      const auto q = packet::parse(p.words, 8);
      REQUIRE(q.error == packet::Error::kNone);
      (q.header.frame == a.cfg.frame ? out_a : out_c)
          .push_back({q.header.frame, q.header.tile, q.payload});
    }
    auto want = [](const Scenario& s) {
      return s.cfg.op == BlendOp::kDepth ? test::depth_board_frame(s.cfg, s.net, s.local, 8).out
                                         : golden::board_frame(s.cfg, s.net, s.local, 8).out;
    };
    CHECK(out_a == want(a));
    CHECK(out_c == want(c));
  }
}

// Delivery (rtl/sepia_net_rx.v): every packet the receiver finishes is answered on
// net_rx_ans_*, in order: ACK with the packet's sequence number for a good one, NACK for
// a damaged one (a CRC, header or length error). A resend of the last packet accepted
// (same source, number, frame and tile: its ACK was lost) is dropped before the aligner,
// counted and ACKed again. The CSRs count the answers and the duplicates.
TEST_CASE("board: ACK, NACK and duplicates on the answer port, counted", "[rtl][board][ack]") {
  std::mt19937_64 rng(31);
  Scenario s = make_scenario(rng, 0x01fffffeu, BlendOp::kOver, false, 12, 32, 1.0, 0.5);
  REQUIRE(s.net.size() >= 6);
  struct Want {
    bool nack;
    int seq;  // -1: a NACK's (the field as it arrived)
  };
  std::vector<std::vector<uint32_t>> packets;
  std::vector<Want> want;
  uint8_t seq = 200;  // wraps past 255 within the frame
  for (size_t i = 0; i < s.net.size(); ++i) {
    const auto good = packet_of(s.cfg, s.net[i], seq);
    if (i == 1) {  // damaged payload: NACK, then the resend (same number) is ACKed
      auto bad = good;
      bad[5] ^= 0x100u;
      packets.push_back(bad);
      want.push_back({true, -1});
    }
    if (i == 2) {  // damaged header word 0 (the magic): NACK
      auto bad = good;
      bad[0] ^= 0x80000000u;
      packets.push_back(bad);
      want.push_back({true, -1});
    }
    if (i == 3) {  // truncated after header word 0: a NACK carrying 0
      packets.push_back({good[0]});
      want.push_back({true, 0});
    }
    packets.push_back(good);
    want.push_back({false, seq});
    if (i == 2 || i == 4) {  // its ACK lost: the same packet again, a duplicate
      packets.push_back(good);
      want.push_back({false, seq});
    }
    seq = static_cast<uint8_t>(seq + 1);
  }
  BoardDriver b;
  const Run r = run_frame(b, s.cfg, packets, s.local);
  check_against_golden(s, s.net, r);  // every tile once: no duplicate reached the aligner
  std::vector<RxAnswer> got;
  RxAnswer a;
  while (b.pop_rx_answer(&a)) got.push_back(a);
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    INFO("answer " << i);
    CHECK(got[i].nack == want[i].nack);
    if (want[i].seq >= 0) CHECK(got[i].seq == want[i].seq);
    if (i > 0) CHECK(got[i].cycle > got[i - 1].cycle);
  }
  CHECK(r.st.acks_sent == s.net.size() + 2);
  CHECK(r.st.nacks_sent == 3);
  CHECK(r.st.duplicates == 2);
  CHECK(r.st.net_in == s.net.size());
  CHECK(r.st.crc_errors == 1);
  CHECK(r.st.header_errors == 1);
  CHECK(r.st.length_errors == 1);
  CHECK(r.st.net_bad == 0);
}

// The transmitter numbers its packets: 0 after reset, one more a packet, mod 256.
TEST_CASE("board: the transmitter stamps consecutive sequence numbers", "[rtl][board][ack]") {
  std::mt19937_64 rng(32);
  BoardDriver b;
  int next = 0;
  for (uint32_t f = 0; f < 3; ++f) {
    const Scenario s = make_scenario(rng, 0xfffffe + f, BlendOp::kOver, false, 120, 4, 0.6, 0.6);
    b.write_csr(csr::kCtrl, csr::kCtrlClear);
    b.set_tx_auto_credit(true);
    b.configure_frame(s.cfg);
    uint8_t seq = 0;
    for (const auto& t : s.net) b.push_rx_packet(packet_of(s.cfg, t, seq++));
    for (const auto& t : s.local) b.push_local_tile(t.tile, to32(t.px));
    for (int guard = 0; guard < 1000 && !b.quiescent(); ++guard) b.run(256);
    TxPacket p;
    size_t n = 0;
    while (b.pop_tx_packet(&p)) {
      const auto q = packet::parse(p.words, 8);
      REQUIRE(q.error == packet::Error::kNone);
      CHECK(q.header.seq == (next & 255));
      CHECK(q.header.frame == ((0xfffffe + f) & packet::kFrameMask));
      ++next;
      ++n;
    }
    CHECK(n > 0);
  }
  CHECK(next > 256);  // the number wrapped
}
