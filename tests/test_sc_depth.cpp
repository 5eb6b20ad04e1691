// Depth across the network (issue 11; /work/DEPTH_CONTRACT.md): in a depth frame
// (FrameScene::depth, operator depth) every pixel travels as two words, its colour and its
// depth, and the boards z-composite: the nearer surface wins, and of equal depths src (the
// stream in front). Random colour + depth base planes with ties, far pixels and partial
// coverage, on odd node counts, chain and switched, at 8, 12 and 16 bits: the display's
// SBP (colour and depth) equals golden, golden equals the boards' golden path and the
// host's z-composite of whole images (compose_depth), and all of them equal a z-buffer
// computed here by brute force. One SystemC simulation per test case (ctest runs each case
// in its own process).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "board_regs.h"
#include "cluster_run.h"
#include "frame_scene.h"
#include "golden_compose.h"
#include "golden_sbp.h"

using namespace sepia;
using golden::BlendOp;
using golden::kDepthFar;

namespace {

struct DepthCase {
  int nodes = 7, frames = 3, width = 67, height = 45, tile = 16;
  unsigned bits = 8;
  bool chain = false;
  uint64_t seed = 1;
};

// A random premultiplied pixel at `bits` (each colour channel at most alpha, alpha > 0).
uint64_t random_pixel(std::mt19937_64& rng, unsigned bits) {
  const uint32_t m = golden::channel_max(bits);
  const uint32_t a = 1 + static_cast<uint32_t>(rng() % m);
  auto c = [&] { return static_cast<uint32_t>(rng() % (a + 1)); };
  const uint32_t r = c(), g = c(), b = c();
  return golden::pack(r, g, b, a, bits);
}

// Frame f of the case: each node a random rectangle of the SBP (one of them, on odd frames,
// empty), a quarter of its pixels far (no surface: colour 0), the rest at one of 6 depths,
// so that nodes tie often. The visibility order: random (switched), or ascending on even
// frames and descending on odd ones (a chain can only follow those).
FrameScene depth_scene(const DepthCase& c, int f) {
  std::mt19937_64 rng(c.seed * 1000003u + static_cast<uint64_t>(f));
  FrameScene s;
  s.frame = f;
  s.grid = TileGrid{c.width, c.height, c.tile};
  s.channel_bits = c.bits;
  s.depth = true;
  for (int n = 0; n < c.nodes; ++n) {
    NodeBasePlane bp;
    const bool empty = f % 2 == 1 && n == c.nodes / 2;
    if (!empty) {
      const int w = 1 + static_cast<int>(rng() % static_cast<uint64_t>(c.width));
      const int h = 1 + static_cast<int>(rng() % static_cast<uint64_t>(c.height));
      bp.x0 = static_cast<int>(rng() % static_cast<uint64_t>(c.width - w + 1));
      bp.y0 = static_cast<int>(rng() % static_cast<uint64_t>(c.height - h + 1));
      bp.img = ImageRgba8(w, h, 0);
      std::vector<uint64_t> wide(static_cast<size_t>(w) * h, 0);
      bp.depth.assign(wide.size(), kDepthFar);
      for (size_t i = 0; i < wide.size(); ++i) {
        if (rng() % 4 == 0) continue;  // far: colour 0
        wide[i] = random_pixel(rng, c.bits);
        bp.depth[i] = 100 + static_cast<uint32_t>(rng() % 6) * 1000;
      }
      for (size_t i = 0; i < wide.size(); ++i) bp.img.px[i] = to_rgba8(wide[i], c.bits);
      if (c.bits > 8) bp.wide = std::move(wide);
    }
    bp.samples = 1000;
    s.nodes.push_back(std::move(bp));
  }
  for (int n = 0; n < c.nodes; ++n) s.order.push_back(n);
  if (!c.chain) {
    std::shuffle(s.order.begin(), s.order.end(), rng);
  } else if (f % 2 == 1) {
    std::reverse(s.order.begin(), s.order.end());
  }
  return s;
}

struct DepthFrames {
  std::vector<FrameScene> scenes;
  std::vector<PipelinePlan> plans;
};

DepthFrames depth_frames(const DepthCase& c) {
  DepthFrames d;
  for (int f = 0; f < c.frames; ++f) {
    d.scenes.push_back(depth_scene(c, f));
    d.plans.push_back(plan_pipeline(d.scenes.back(), c.chain));
    d.plans.back().op = BlendOp::kDepth;
  }
  return d;
}

// The z-buffer by brute force, sharing no code with golden: at each SBP pixel the least
// depth of the nodes whose BP has a surface there, and its colour from the node earliest
// in the visibility order among those at that depth; colour 0 at kDepthFar where none has.
// `ties`: pixels where two nodes met at the least depth with different colours (where the
// tie rule decides).
golden::DepthPixel brute_pixel(const FrameScene& s, int x, int y, int* ties) {
  golden::DepthPixel best{0, kDepthFar};
  bool tie = false;
  for (int n : s.order) {
    const NodeBasePlane& bp = s.nodes[static_cast<size_t>(n)];
    const int bx = x - bp.x0, by = y - bp.y0;
    if (bx < 0 || by < 0 || bx >= bp.img.width || by >= bp.img.height) continue;
    const uint32_t z = bp.depth[static_cast<size_t>(by) * bp.img.width + bx];
    const uint64_t px = bp_pixel(bp, bx, by);
    if (z == kDepthFar) continue;
    if (z < best.depth) {
      best = {px, z};
      tie = false;
    } else if (z == best.depth && px != best.rgba) {
      tie = true;  // an earlier node in the order keeps the pixel
    }
  }
  if (tie) ++*ties;
  return best;
}

void check_brute(const FrameScene& s, const ImageWide& rgba, const std::vector<uint32_t>& depth,
                 int* ties) {
  REQUIRE(depth.size() == rgba.px.size());
  size_t bad = 0;
  for (int y = 0; y < s.grid.height; ++y) {
    for (int x = 0; x < s.grid.width; ++x) {
      const golden::DepthPixel want = brute_pixel(s, x, y, ties);
      const size_t i = static_cast<size_t>(y) * s.grid.width + x;
      bad += rgba.px[i] != want.rgba || depth[i] != want.depth;
    }
  }
  CHECK(bad == 0);
}

// Each node's BP as a whole SBP-sized image with its depths (colour 0 at kDepthFar off it):
// what the host's z-composite of whole images takes.
std::vector<DepthImage> whole_layers(const FrameScene& s) {
  std::vector<DepthImage> layers;
  for (const NodeBasePlane& bp : s.nodes) {
    DepthImage l{
        ImageWide(s.grid.width, s.grid.height, s.channel_bits, 0),
        std::vector<uint32_t>(static_cast<size_t>(s.grid.width) * s.grid.height, kDepthFar)};
    for (int y = 0; y < bp.img.height; ++y) {
      for (int x = 0; x < bp.img.width; ++x) {
        const size_t i = static_cast<size_t>(bp.y0 + y) * s.grid.width + bp.x0 + x;
        l.rgba.px[i] = bp_pixel(bp, x, y);
        l.depth[i] = bp.depth[static_cast<size_t>(y) * bp.img.width + x];
      }
    }
    layers.push_back(std::move(l));
  }
  return layers;
}

// Golden's two paths and the host's z-composite agree with the brute-force z-buffer; the
// tie rule decided some pixels. Returns golden's colour and depth of every frame.
std::vector<DepthImage> check_goldens(const DepthFrames& d, bool want_ties = true) {
  std::vector<DepthImage> out;
  int ties = 0;
  for (size_t f = 0; f < d.scenes.size(); ++f) {
    INFO("frame " << f);
    const FrameScene& s = d.scenes[f];
    DepthImage g;
    g.rgba = golden_compose_sbp_wide(s, d.plans[f], &g.depth);
    std::vector<uint32_t> board_z;
    const ImageWide board = golden_board_pipeline_wide(s, d.plans[f], &board_z);
    CHECK(board.px == g.rgba.px);
    CHECK(board_z == g.depth);
    const DepthImage host = compose_depth(whole_layers(s), s.order);
    CHECK(host.rgba.px == g.rgba.px);
    CHECK(host.depth == g.depth);
    check_brute(s, g.rgba, g.depth, &ties);
    out.push_back(std::move(g));
  }
  if (want_ties) CHECK(ties > 0);  // the scenes exercise the tie rule
  return out;
}

void check_run(const ClusterResult& r, const std::vector<DepthImage>& golden) {
  REQUIRE(r.depth_sbps.size() == golden.size());
  REQUIRE(r.sbps.size() == golden.size());
  for (size_t f = 0; f < golden.size(); ++f) {
    INFO("frame " << f);
    if (golden[f].rgba.bits == 8) {
      CHECK(r.sbps[f].px == to_rgba8(golden[f].rgba).px);
    } else {
      REQUIRE(r.wide_sbps.size() == golden.size());
      CHECK(r.wide_sbps[f].px == golden[f].rgba.px);
    }
    CHECK(r.depth_sbps[f] == golden[f].depth);
  }
  CHECK(r.frames_ok == static_cast<int>(golden.size()));
}

ClusterConfig depth_config(const DepthCase& c, bool rtl) {
  ClusterConfig cfg;
  cfg.network.switched = !c.chain;
  cfg.board.set_channel_bits(c.bits);
  cfg.board_is_rtl.assign(static_cast<size_t>(c.nodes), rtl);
  cfg.board_ops = board_ops(BlendOp::kDepth);
  return cfg;
}

}  // namespace

TEST_CASE("depth: golden, boards' golden path, host z-composite and brute force agree",
          "[sc][depth]") {
  for (unsigned bits : {8u, 12u, 16u}) {
    for (bool chain : {false, true}) {
      for (int nodes : {1, 2, 5, 7}) {
        INFO(bits << " bits, " << (chain ? "chain" : "switched") << ", " << nodes << " nodes");
        DepthCase c;
        c.bits = bits;
        c.chain = chain;
        c.nodes = nodes;
        c.frames = 2;
        c.seed = bits * 10 + nodes + (chain ? 500 : 0);
        const DepthFrames d = depth_frames(c);
        if (nodes > 1) {
          check_goldens(d, nodes >= 5);  // two random rectangles may not meet
        } else {                         // one node: no ties to decide, the BP as it is
          int ties = 0;
          DepthImage g;
          g.rgba = golden_compose_sbp_wide(d.scenes[0], d.plans[0], &g.depth);
          check_brute(d.scenes[0], g.rgba, g.depth, &ties);
        }
      }
    }
  }
}

TEST_CASE("depth: a depth frame wants the depth operator, other frames carry no depth",
          "[sc][depth]") {
  DepthCase c;
  DepthFrames d = depth_frames(c);
  PipelinePlan p = d.plans[0];
  p.op = BlendOp::kOver;
  CHECK_THROWS_WITH(golden_compose_sbp_wide(d.scenes[0], p), Catch::Contains("depth frame"));
  CHECK_THROWS_WITH(golden_board_pipeline_wide(d.scenes[0], p), Catch::Contains("depth frame"));
  // the same planes with no depth: over as ever, no depth out
  FrameScene s = d.scenes[0];
  s.depth = false;
  std::vector<uint32_t> z{1, 2, 3};
  golden_compose_sbp_wide(s, p, &z);
  CHECK(z.empty());
}

TEST_CASE("depth: packets, DMA and TILE_WORDS count two words a pixel", "[sc][depth]") {
  Tile t;
  t.px.assign(256, golden::pack(1, 2, 3, 4, 8));
  const uint64_t plain = wire_bytes(t);
  CHECK(plain == 4u * (packet::kHeaderWords + 256 + 1));
  t.z.assign(256, 77);
  CHECK(wire_bytes(t) == 4u * (packet::kHeaderWords + 512 + 1));
  const std::vector<uint64_t> w = payload_words(t);
  REQUIRE(w.size() == 512);
  CHECK(w[0] == t.px[0]);
  CHECK(w[1] == 77);
  Tile back;
  set_payload_words(back, w, true);
  CHECK(back.px == t.px);
  CHECK(back.z == t.z);

  // The register file: TILE_WORDS = 2 x pixels with op depth is a depth frame, and its DMA
  // is two words a pixel; the same TILE_WORDS with another operator is refused.
  for (const unsigned bits : {8u, 16u}) {
    INFO(bits << " bits");
    FrameConfig cfg;
    cfg.node = 0;
    cfg.tile_size = 4;
    cfg.tile_pixels = std::make_shared<std::vector<int>>(2, 16);
    cfg.local_tiles = {1};
    cfg.op = BlendOp::kDepth;
    cfg.depth = true;
    regs::RegisterFile rf(0, bits);
    auto put = [&](uint64_t addr, std::vector<uint32_t> words) {
      tlm::tlm_generic_payload p;
      p.set_command(tlm::TLM_WRITE_COMMAND);
      p.set_address(addr);
      p.set_data_ptr(reinterpret_cast<unsigned char*>(words.data()));
      p.set_data_length(static_cast<unsigned>(4 * words.size()));
      p.set_streaming_width(static_cast<unsigned>(4 * words.size()));
      return rf.transport(p);
    };
    FrameConfigPtr started;
    for (const regs::Write& w2 : regs::frame_writes(cfg)) {
      if (w2.addr == regs::csr_addr(csr::kTileWords)) CHECK(w2.words.at(0) == 32u);
      const auto r = put(w2.addr, w2.words);
      CHECK(r.status == tlm::TLM_OK_RESPONSE);
      if (r.started) started = r.started;
    }
    REQUIRE(started);
    CHECK(started->depth);
    CHECK(started->tile_size == 4);
    const unsigned per = regs::RegisterFile::dma_bytes_per_pixel(bits) / 4;  // 32-bit words
    CHECK(put(regs::local_tile_addr(1), std::vector<uint32_t>(16 * per)).status ==
          tlm::TLM_BURST_ERROR_RESPONSE);  // one word a pixel: too short
    std::vector<uint32_t> dma(32 * per, 0);
    dma[per] = 0xABCDEF;  // pixel 0's depth word
    const auto r = put(regs::local_tile_addr(1), dma);
    REQUIRE(r.status == tlm::TLM_OK_RESPONSE);
    REQUIRE(r.local_tile);
    CHECK(r.local_tile->px.size() == 16);
    REQUIRE(r.local_tile->z.size() == 16);
    CHECK(r.local_tile->z[0] == 0xABCDEFu);
    // TILE_WORDS 32 with over: no square tile
    FrameConfig over = cfg;
    over.op = BlendOp::kOver;
    std::string err;
    for (regs::Write w2 : regs::frame_writes(over)) {
      if (w2.addr == regs::csr_addr(csr::kTileWords)) w2.words[0] = 32;
      const auto rr = put(w2.addr, w2.words);
      if (rr.status != tlm::TLM_OK_RESPONSE) err = rr.error;
    }
    CHECK(err.find("TILE_WORDS: 32") != std::string::npos);
    // and a frame that is no depth frame keeps its TILE_WORDS and its one word a pixel
    FrameConfig plain_cfg = cfg;
    plain_cfg.depth = false;
    for (const regs::Write& w2 : regs::frame_writes(plain_cfg)) {
      if (w2.addr == regs::csr_addr(csr::kTileWords)) CHECK(w2.words.at(0) == 16u);
    }
  }
}

// One SystemC simulation: model clusters in lockstep, each with its own frames.
TEST_CASE("depth: model = golden, switched 7 and chain 5 nodes, 8, 12 and 16 bits", "[sc][depth]") {
  std::vector<DepthCase> cases;
  for (unsigned bits : {8u, 12u, 16u}) {
    DepthCase sw;
    sw.bits = bits;
    sw.seed = 40 + bits;
    cases.push_back(sw);
    DepthCase ch;
    ch.bits = bits;
    ch.chain = true;
    ch.nodes = 5;
    ch.frames = 4;
    ch.seed = 70 + bits;
    cases.push_back(ch);
  }
  std::vector<DepthFrames> frames;
  std::vector<std::vector<DepthImage>> goldens;
  for (const DepthCase& c : cases) {
    frames.push_back(depth_frames(c));
    goldens.push_back(check_goldens(frames.back()));
  }
  std::vector<ClusterJob> jobs;
  for (size_t i = 0; i < cases.size(); ++i) {
    jobs.push_back({&frames[i].scenes, &frames[i].plans, depth_config(cases[i], false)});
  }
  const std::vector<ClusterResult> res = run_clusters_lockstep(jobs, false);
  REQUIRE(res.size() == cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    INFO(cases[i].bits << " bits, " << (cases[i].chain ? "chain" : "switched"));
    check_run(res[i], goldens[i]);
  }
}

// The doubled payload costs its time: the same frames without depth (over, the same
// tiles) move half the pixel words through the links and the boards.
TEST_CASE("depth: a depth frame's packets take twice the pixel words on links and boards",
          "[sc][depth]") {
  DepthCase c;
  c.frames = 2;
  const DepthFrames d = depth_frames(c);
  DepthFrames plain = d;
  for (auto& s : plain.scenes) s.depth = false;
  for (auto& p : plain.plans) p.op = BlendOp::kOver;
  ClusterConfig cz = depth_config(c, false), co = depth_config(c, false);
  co.board_ops = board_ops(BlendOp::kOver);
  const auto res =
      run_clusters_lockstep({{&d.scenes, &d.plans, cz}, {&plain.scenes, &plain.plans, co}}, false);
  REQUIRE(res.size() == 2);
  CHECK(res[0].packets == res[1].packets);
  CHECK(res[1].depth_sbps.empty());
  // a board's busy time per tile: words + overhead, so nearly twice
  CHECK(res[0].board_busy_cycles > res[1].board_busy_cycles * 17 / 10);
  CHECK(res[0].link_utilization_max > res[1].link_utilization_max * 17 / 10);
}

TEST_CASE("depth: faults in depth frames: damaged packets resent, every frame golden",
          "[sc][depth][faults]") {
  DepthCase c;
  c.frames = 6;
  c.seed = 9;
  const DepthFrames d = depth_frames(c);
  const std::vector<DepthImage> golden = check_goldens(d);
  ClusterConfig cfg = depth_config(c, false);
  cfg.network.faults.link_ber = 2e-5;
  cfg.network.faults.drop = 1e-2;
  cfg.network.faults.seed = 5;
  const ClusterResult r = run_cluster(d.scenes, d.plans, cfg, false);
  CHECK(r.delivery.crc_errors > 0);
  CHECK(r.delivery.lost_tiles == 0);
  REQUIRE(r.depth_sbps.size() == golden.size());
  for (size_t f = 0; f < golden.size(); ++f) {
    INFO("frame " << f);
    CHECK(r.sbps[f].px == to_rgba8(golden[f].rgba).px);
    CHECK(r.depth_sbps[f] == golden[f].depth);
  }
}

// One SystemC simulation: each case at rtl and at model side by side, each with its own
// frames. The Verilated board top pairs the words into its core (rtl/README.md); its
// tiles equal the model's and golden's, colour and depth.
void rtl_model_golden(const std::vector<DepthCase>& cases) {
  std::vector<DepthFrames> frames;
  std::vector<std::vector<DepthImage>> goldens;
  for (const DepthCase& c : cases) {
    frames.push_back(depth_frames(c));
    goldens.push_back(check_goldens(frames.back()));
  }
  std::vector<ClusterJob> jobs;
  for (size_t i = 0; i < cases.size(); ++i) {
    // rtl at quantum 1, where the model's time is the rtl's (README: busy cycles within 0.1%)
    ClusterConfig rtl = depth_config(cases[i], true);
    rtl.board.quantum_cycles = 1;
    jobs.push_back({&frames[i].scenes, &frames[i].plans, rtl});
    jobs.push_back({&frames[i].scenes, &frames[i].plans, depth_config(cases[i], false)});
  }
  const std::vector<ClusterResult> res = run_clusters_lockstep(jobs, false);
  REQUIRE(res.size() == jobs.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    INFO(cases[i].bits << " bits, " << (cases[i].chain ? "chain" : "switched") << ", "
                       << cases[i].nodes << " nodes");
    const ClusterResult& rtl = res[2 * i];
    const ClusterResult& model = res[2 * i + 1];
    CHECK(rtl.rtl_board_cycles == rtl.board_cycles);
    CHECK(rtl.rtl_board_cycles > 0);
    CHECK(rtl.handshake_violations == 0);
    check_run(rtl, goldens[i]);
    check_run(model, goldens[i]);
    // the model's time is the rtl's, two words a pixel: busy cycles within 0.1%
    const double b_rtl = static_cast<double>(rtl.board_busy_cycles);
    const double b_model = static_cast<double>(model.board_busy_cycles);
    CHECK(std::abs(b_rtl - b_model) <= 0.001 * b_rtl);
  }
}

TEST_CASE("depth: rtl = model = golden, 8 bits, switched 7 and chain 5 nodes", "[sc][depth][rtl]") {
  DepthCase sw;
  sw.seed = 3;
  DepthCase ch;
  ch.chain = true;
  ch.nodes = 5;
  ch.frames = 4;
  ch.seed = 4;
  rtl_model_golden({sw, ch});
}

TEST_CASE("depth: rtl = model = golden, 12 and 16 bits, switched 3 and chain 5 nodes",
          "[sc][depth][rtl]") {
  std::vector<DepthCase> cases;
  for (unsigned bits : {12u, 16u}) {
    DepthCase sw;
    sw.bits = bits;
    sw.nodes = 3;
    sw.seed = 5 + bits;
    DepthCase ch;
    ch.bits = bits;
    ch.chain = true;
    ch.nodes = 5;
    ch.seed = 6 + bits;
    cases.push_back(sw);
    cases.push_back(ch);
  }
  rtl_model_golden(cases);
}

TEST_CASE("depth: faults at rtl: the board drops every damaged depth packet, frames golden",
          "[sc][depth][rtl][faults]") {
  DepthCase c;
  c.nodes = 5;
  c.frames = 4;
  c.seed = 12;
  const DepthFrames d = depth_frames(c);
  const std::vector<DepthImage> golden = check_goldens(d);
  std::vector<ClusterConfig> cfgs = {depth_config(c, true), depth_config(c, false)};
  for (auto& cfg : cfgs) {
    cfg.network.faults.link_ber = 2e-5;
    cfg.network.faults.seed = 8;
  }
  const auto res = run_clusters_lockstep(d.scenes, d.plans, cfgs, false);
  REQUIRE(res.size() == 2);
  for (const ClusterResult& r : res) {
    CHECK(r.delivery.crc_errors > 0);
    CHECK(r.delivery.lost_tiles == 0);
    REQUIRE(r.depth_sbps.size() == golden.size());
    for (size_t f = 0; f < golden.size(); ++f) {
      INFO("frame " << f);
      CHECK(r.sbps[f].px == to_rgba8(golden[f].rgba).px);
      CHECK(r.depth_sbps[f] == golden[f].depth);
    }
  }
  // the same faults at both levels; the rtl's receivers dropped each damaged packet
  CHECK(res[0].delivery.crc_errors == res[1].delivery.crc_errors);
  CHECK(res[0].rtl_damaged > 0);  // of them, those to a board (the rest went to the display)
  CHECK(res[0].rtl_rx_errors == res[0].rtl_damaged);
}
