// The tile aligner (rtl/sepia_tile_align.v) alone, against golden::board_frame's merge
// rules (golden/golden_board.h): random frames of network and local tiles with random
// operators and order, stale, duplicate, out-of-order, out-of-range and beyond-the-count
// tiles among them, fed and drained through the valid/ready harness
// (drivers/stream_harness.h) with random idle on both inputs and random backpressure on
// the blend and descriptor outputs. The descriptors name the golden tiles in order, the
// pixel pairs blended with the operator sent alongside are the golden pixels, the event
// pulses count what the golden model counts, frame_done_o rises, and the outputs keep the
// handshake rules. Depth frames (op depth) carry each pixel as two words, colour then
// depth: their blended pixels come out paired with both depths (bl_pair_o) and are checked
// against tests/depth_frame_golden.h.
#include <catch2/catch.hpp>
#include <deque>
#include <random>
#include <tuple>
#include <vector>

#include "Vsepia_tile_align8.h"
#include "depth_frame_golden.h"
#include "golden_blend.h"
#include "golden_board.h"
#include "stall_rng.h"
#include "stream_harness.h"

using namespace sepia;
using golden::BlendOp;
using golden::BoardTile;

namespace {

constexpr unsigned kWidth = 8;

struct Frame {
  golden::BoardFrameConfig cfg;
  std::vector<BoardTile> net, local;
};

// A depth word: often one of a few values, so that the two streams' depths tie, and the
// ends of the range (0, and 0xFFFFFF: no surface).
uint64_t depth_word(std::mt19937_64& rng) {
  static constexpr uint32_t kFew[] = {0, 1, 2, 0x800000, 0xFFFFFE, 0xFFFFFF};
  return rng() % 2 ? kFew[rng() % 6] : rng() & test::kDepthMask;
}

// A depth frame's tile: colour, depth, colour, depth...; a far pixel's colour is 0.
BoardTile make_tile(std::mt19937_64& rng, uint32_t frame, uint16_t id, unsigned words,
                    bool depth = false) {
  BoardTile t{frame, id, std::vector<uint64_t>(words)};
  for (auto& p : t.px) p = rng() & 0xffffffffu;
  for (size_t k = 0; depth && k + 1 < words; k += 2) {
    t.px[k + 1] = depth_word(rng);
    if (t.px[k + 1] == test::kDepthMask) t.px[k] = 0;
  }
  return t;
}

// A frame's streams, ascending ids, with bad tiles inserted where they are bad whatever
// the other stream holds: right after a good tile (its duplicate, a smaller id) or
// anywhere (an older frame, an id out of range).
Frame make_frame(std::mt19937_64& rng, uint32_t frame) {
  Frame f;
  f.cfg.op = static_cast<BlendOp>(rng() % golden::kBlendOpCount);
  f.cfg.local_front = rng() & 1;
  f.cfg.next_hop = static_cast<uint8_t>(rng());
  f.cfg.frame = frame;
  f.cfg.tile_words = static_cast<uint16_t>(1 + rng() % 12);
  const bool z = f.cfg.op == BlendOp::kDepth;  // two words a pixel
  if (z) f.cfg.tile_words = static_cast<uint16_t>(2 * (1 + f.cfg.tile_words % 6));
  f.cfg.tile_ids = static_cast<uint16_t>(4 + rng() % 12);
  const unsigned w = f.cfg.tile_words;
  for (uint16_t id = 0; id < f.cfg.tile_ids; ++id) {
    if (rng() % 100 < 60) f.net.push_back(make_tile(rng, frame, id, w, z));
    if (rng() % 100 < 60) f.local.push_back(make_tile(rng, frame, id, w, z));
  }
  f.cfg.net_tiles = static_cast<uint16_t>(f.net.size());
  f.cfg.local_tiles = static_cast<uint16_t>(f.local.size());
  // beyond the count: the last good network tile is one too many
  if (!f.net.empty() && rng() % 100 < 25) --f.cfg.net_tiles;
  // Not after the last local tile: once the local count is reached the aligner (and the
  // golden model) takes no more local tiles, and they would wait for the next frame.
  auto corrupt = [&](std::vector<BoardTile>& s, bool net) {
    std::vector<BoardTile> out;
    for (const BoardTile& t : s) {
      out.push_back(t);
      if (!net && &t == &s.back()) break;
      const unsigned how = rng() % 16;
      if (how == 0) out.push_back(make_tile(rng, frame, t.tile, w));  // duplicate id
      if (how == 1 && t.tile > 0)                                     // out of order
        out.push_back(make_tile(rng, frame, static_cast<uint16_t>(rng() % t.tile), w));
      if (how == 2)  // out of range
        out.push_back(make_tile(rng, frame, static_cast<uint16_t>(f.cfg.tile_ids + rng() % 5), w));
      if (how == 3 && net && frame > 0)  // an older frame's
        out.push_back(make_tile(rng, frame - 1 - static_cast<uint32_t>(rng() % 3),
                                static_cast<uint16_t>(rng() % f.cfg.tile_ids), w));
    }
    s = out;
  };
  corrupt(f.net, true);
  corrupt(f.local, false);
  return f;
}

struct Stalls {
  unsigned net_idle = 0, loc_idle = 0, bl_busy = 0, desc_busy = 0;
  uint64_t seed = 1;
};

struct Aligner {
  VerilatedContext ctx;
  Vsepia_tile_align8 m{&ctx};
  StallRng rng;
  stream::Source net_src, loc_src;
  // op, src, dst, pair, src depth, dst depth
  stream::Sink<std::tuple<uint8_t, uint32_t, uint32_t, bool, uint32_t, uint32_t>> bl;
  stream::Sink<std::tuple<uint32_t, uint16_t, uint16_t, uint8_t>> desc;  // frame, tile, len, dst
  uint64_t cycles = 0;

  explicit Aligner(const Stalls& s) {
    ctx.fatalOnError(false);  // an RTL assertion throws below instead of aborting
    rng.seed(s.seed);
    net_src.set_pause_generator(stream::Pause(&rng, s.net_idle));
    loc_src.set_pause_generator(stream::Pause(&rng, s.loc_idle));
    bl.set_pause_generator(stream::Pause(&rng, s.bl_busy));
    desc.set_pause_generator(stream::Pause(&rng, s.desc_busy));
    m.rst_ni = 0;
    m.start_i = m.net_end_i = m.net_valid_i = m.loc_valid_i = 0;
    m.bl_ready_i = m.desc_ready_i = 1;
    for (int i = 0; i < 2; ++i) tick();
    m.rst_ni = 1;
  }
  void tick() {
    m.clk_i = 0;
    m.eval();
    m.clk_i = 1;
    m.eval();
    if (ctx.gotFinish()) throw std::runtime_error("tile align RTL stopped (assertion above)");
  }
};

struct Result {
  std::vector<BoardTile> out;
  golden::BoardCounts counts;
  bool done = false;
  uint64_t violations = 0, bad_desc = 0;
};

// One frame: configure, start, feed both streams, collect until both are fed, every
// golden tile came out and frame_done_o is up (or a cycle budget ran out), then 32 more
// cycles in which nothing else may come out.
Result run_frame(Aligner& a, const Frame& f, size_t want_tiles) {
  auto& m = a.m;
  m.cfg_frame_i = f.cfg.frame;
  m.cfg_op_i = static_cast<uint8_t>(f.cfg.op);
  m.cfg_next_hop_i = f.cfg.next_hop;
  m.cfg_local_front_i = f.cfg.local_front;
  m.cfg_tile_ids_i = f.cfg.tile_ids;
  m.cfg_net_tiles_i = f.cfg.net_tiles;
  m.cfg_local_tiles_i = f.cfg.local_tiles;
  m.cfg_tile_words_i = f.cfg.tile_words;
  m.start_i = 1;
  a.tick();
  m.start_i = 0;
  Result r;
  size_t ni = 0, nw = 0, li = 0, lw = 0, px_in_tile = 0;
  const size_t words = f.cfg.tile_words;
  uint64_t extra = 0;
  for (uint64_t c = 0; c < 200000 && extra < 32; ++c) {
    const bool net_offer = a.net_src.drive(ni < f.net.size());
    m.net_valid_i = net_offer;
    if (net_offer) {
      m.net_data_i = static_cast<uint32_t>(f.net[ni].px[nw]);
      m.net_last_i = nw + 1 == words;
      m.net_frame_i = f.net[ni].frame;
      m.net_tile_i = f.net[ni].tile;
    }
    const bool loc_offer = a.loc_src.drive(li < f.local.size());
    m.loc_valid_i = loc_offer;
    if (loc_offer) {
      m.loc_data_i = static_cast<uint32_t>(f.local[li].px[lw]);
      m.loc_tile_i = f.local[li].tile;
    }
    m.bl_ready_i = a.bl.drive();
    m.desc_ready_i = a.desc.drive();
    m.clk_i = 0;
    m.eval();
    if (a.desc.take(m.desc_valid_o, {m.desc_frame_o, m.desc_tile_o, m.desc_len_o, m.desc_dst_o})) {
      r.bad_desc += m.desc_frame_o != f.cfg.frame || m.desc_len_o != f.cfg.tile_words ||
                    m.desc_dst_o != f.cfg.next_hop;
      r.out.push_back(BoardTile{m.desc_frame_o, m.desc_tile_o, {}});
    }
    if (a.bl.take(m.bl_valid_o,
                  {m.bl_op_o, m.bl_src_o, m.bl_dst_o, m.bl_pair_o, m.bl_src_z_o, m.bl_dst_z_o})) {
      // pixels belong to the oldest tile still short of its words; a depth pixel (paired)
      // is two words, as the board sends it: colour, then depth
      std::vector<uint64_t> px;
      if (m.bl_pair_o) {
        const golden::DepthPixel o =
            golden::blend_depth(static_cast<BlendOp>(m.bl_op_o), {m.bl_src_o, m.bl_src_z_o},
                                {m.bl_dst_o, m.bl_dst_z_o}, kWidth);
        px = {o.rgba, o.depth};
      } else {
        px = {golden::blend(static_cast<BlendOp>(m.bl_op_o), m.bl_src_o, m.bl_dst_o, kWidth)};
        // unpaired pixels carry no depth
        r.bad_desc += m.bl_src_z_o != 0 || m.bl_dst_z_o != 0;
      }
      for (const uint64_t w : px) {
        if (px_in_tile < r.out.size()) {
          r.out[px_in_tile].px.push_back(w);
          if (r.out[px_in_tile].px.size() == words) ++px_in_tile;
        } else {
          ++r.bad_desc;  // a pixel with no descriptor before it
        }
      }
    }
    r.counts.blended += m.ev_blend_o;
    r.counts.pass_net += m.ev_pass_net_o;
    r.counts.pass_local += m.ev_pass_local_o;
    r.counts.stale += m.ev_stale_o;
    r.counts.net_bad += m.ev_net_bad_o;
    r.counts.local_bad += m.ev_local_bad_o;
    a.net_src.fire(m.net_ready_o);
    a.loc_src.fire(m.loc_ready_o);
    m.clk_i = 1;
    m.eval();
    if (a.ctx.gotFinish()) throw std::runtime_error("tile align RTL stopped (assertion above)");
    if (a.net_src.advance() && ++nw == words) {
      nw = 0;
      ++ni;
    }
    if (a.loc_src.advance() && ++lw == words) {
      lw = 0;
      ++li;
    }
    m.eval();
    r.done = m.frame_done_o;
    const bool finished = ni == f.net.size() && li == f.local.size() && px_in_tile == want_tiles &&
                          r.out.size() == want_tiles && r.done;
    if (finished) ++extra;
  }
  r.violations = a.bl.violations() + a.desc.violations();
  return r;
}

void check_frames(const Stalls& s, int frames, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Aligner a(s);
  for (int k = 0; k < frames; ++k) {
    const Frame f = make_frame(rng, 10 + static_cast<uint32_t>(k));
    const golden::BoardResult want = f.cfg.op == BlendOp::kDepth
                                         ? test::depth_board_frame(f.cfg, f.net, f.local, kWidth)
                                         : golden::board_frame(f.cfg, f.net, f.local, kWidth);
    INFO("frame " << k << ": op " << golden::blend_op_name(f.cfg.op) << ", local front "
                  << f.cfg.local_front << ", " << f.net.size() << " network / " << f.local.size()
                  << " local tiles");
    REQUIRE(want.done);  // the frames are built to finish
    const Result r = run_frame(a, f, want.out.size());
    CHECK(r.out == want.out);
    CHECK(r.counts == want.counts);
    CHECK(r.done);
    CHECK(r.bad_desc == 0);
    CHECK(r.violations == 0);
  }
}

}  // namespace

TEST_CASE("tile align: the golden merge, stall-free", "[rtl][align]") { check_frames({}, 60, 1); }

TEST_CASE("tile align: the golden merge under random idle and backpressure", "[rtl][align]") {
  std::mt19937_64 rng(2);
  for (int round = 0; round < 12; ++round) {
    Stalls s;
    s.net_idle = static_cast<unsigned>(rng() % 80);
    s.loc_idle = static_cast<unsigned>(rng() % 80);
    s.bl_busy = static_cast<unsigned>(rng() % 80);
    s.desc_busy = static_cast<unsigned>(rng() % 80);
    s.seed = rng();
    INFO("round " << round << ": idle " << s.net_idle << "/" << s.loc_idle << ", busy " << s.bl_busy
                  << "/" << s.desc_busy);
    check_frames(s, 20, 100 + static_cast<uint64_t>(round));
  }
}

// net_end_i's late tile (found by scripts/formal.sh align_unique): after net_end_i the
// network is finished once its buffer is empty, and a local tile with no network partner
// then goes on alone. A network tile of the frame arriving after that must be dropped and
// counted as net_bad: taking it would send its tile id a second time.
TEST_CASE("tile align: a network tile late after net_end_i is dropped, its id not sent twice",
          "[rtl][align]") {
  Aligner a({});
  auto& m = a.m;
  m.cfg_frame_i = 5;
  m.cfg_op_i = static_cast<uint8_t>(BlendOp::kOver);
  m.cfg_next_hop_i = 1;
  m.cfg_local_front_i = 0;
  m.cfg_tile_ids_i = 2;
  m.cfg_net_tiles_i = 2;  // the network's count is never reached: only net_end_i ends it
  m.cfg_local_tiles_i = 1;
  m.cfg_tile_words_i = 1;
  m.bl_ready_i = m.desc_ready_i = 1;
  unsigned desc_tile0 = 0, pass_net = 0, pass_local = 0, net_bad = 0;
  bool net_taken = false, loc_taken = false;
  // One clock: outputs sampled before the edge, as the harness's consumers see them.
  auto cycle = [&] {
    m.clk_i = 0;
    m.eval();
    desc_tile0 += m.desc_valid_o && m.desc_ready_i && m.desc_tile_o == 0;
    pass_net += m.ev_pass_net_o;
    pass_local += m.ev_pass_local_o;
    net_bad += m.ev_net_bad_o;
    const bool net_fire = m.net_valid_i && m.net_ready_o;
    const bool loc_fire = m.loc_valid_i && m.loc_ready_o;
    m.clk_i = 1;
    m.eval();
    if (a.ctx.gotFinish()) throw std::runtime_error("tile align RTL stopped (assertion above)");
    if (net_fire) net_taken = true, m.net_valid_i = 0;
    if (loc_fire) loc_taken = true, m.loc_valid_i = 0;
  };
  m.start_i = 1;
  cycle();
  m.start_i = 0;
  m.net_end_i = 1;  // the host closes the network side: nothing has arrived
  cycle();
  m.net_end_i = 0;
  m.loc_valid_i = 1;  // local tile 0: passed alone, the network being finished
  m.loc_data_i = 0x11223344;
  m.loc_tile_i = 0;
  for (int c = 0; c < 20; ++c) cycle();
  REQUIRE(loc_taken);
  REQUIRE(pass_local == 1);
  CHECK(m.frame_done_o);
  m.net_valid_i = 1;  // then network tile 0 of the same frame, late
  m.net_data_i = 0x55667788;
  m.net_last_i = 1;
  m.net_frame_i = 5;
  m.net_tile_i = 0;
  for (int c = 0; c < 20; ++c) cycle();
  CHECK(net_taken);  // taken off the buffer (dropped), not left blocking it
  CHECK(desc_tile0 == 1);
  CHECK(pass_net == 0);
  CHECK(net_bad == 1);
  CHECK(m.frame_done_o);
}
