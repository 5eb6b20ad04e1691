// --blend through the whole cluster: the 'layers' scene's frames, made and planned as
// sepia-sim makes them (RunScene), run at rtl and at model level with 5 nodes (odd) for
// 3 frames, for every operator the core has, and each displayed SBP checked against
// pixman compositing the same layers in the same sequence (pixman_image_composite32,
// 8-bit premultiplied: PIXMAN_a8b8g8r8 is ImageRgba8's byte order, R in the low byte).
// pixman is then the external reference for the whole pipeline, not only for the core.
//
// The sequence: the plan's first node's layer starts the composition (a tile only one
// stream has passes its board unchanged), then each later node's layer L is composited
// with the operator, src the one in front: L onto the accumulated image when the local BP
// is in front (a descending chain: pixman's painter's order), the accumulated image onto
// L when it is behind (the switched network in visibility order). Both sides are run.
//
// Where pixman has no equal the reference is golden::blend along the same sequence:
// max, min and depth pixman lacks (its LIGHTEN/DARKEN are separable blend modes, not a
// per-channel max/min); saturate pixman 0.42 computes in float, one LSB off the exact
// formula on rounding boundaries (rtl/README.md "Saturate and pixman 0.42"), so each
// saturate step is held to pixman within one LSB, given the same input.
#include <pixman.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <numeric>
#include <random>
#include <tlm>

#include "board_regs.h"
#include "cluster_run.h"
#include "layer_scene.h"
#include "sim_frames.h"
#include "sim_options.h"

using namespace sepia;
using golden::BlendOp;

namespace {

constexpr int kNodes = 5, kFrames = 3, kSize = 48, kTile = 16;

bool pixman_has(BlendOp op) {
  return static_cast<unsigned>(op) <= static_cast<unsigned>(BlendOp::kAdd);
}

// dst = src op dst, by pixman.
void pixman_composite(BlendOp op, const ImageRgba8& src, ImageRgba8& dst) {
  ImageRgba8 s = src;  // pixman takes non-const bits
  pixman_image_t* si =
      pixman_image_create_bits(PIXMAN_a8b8g8r8, s.width, s.height, s.px.data(), s.width * 4);
  pixman_image_t* di = pixman_image_create_bits(PIXMAN_a8b8g8r8, dst.width, dst.height,
                                                dst.px.data(), dst.width * 4);
  pixman_image_composite32(static_cast<pixman_op_t>(op), si, nullptr, di, 0, 0, 0, 0, 0, 0,
                           dst.width, dst.height);
  pixman_image_unref(si);
  pixman_image_unref(di);
}

ImageRgba8 golden_composite(BlendOp op, const ImageRgba8& src, const ImageRgba8& dst) {
  ImageRgba8 out = dst;
  for (size_t i = 0; i < out.px.size(); ++i) {
    out.px[i] = static_cast<uint32_t>(golden::blend(op, src.px[i], dst.px[i], 8));
  }
  return out;
}

int max_diff(const ImageRgba8& a, const ImageRgba8& b) {
  int m = 0;
  for (size_t i = 0; i < a.px.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      m = std::max(m, std::abs(static_cast<int>(channel8(a.px[i], c)) -
                               static_cast<int>(channel8(b.px[i], c))));
    }
  }
  return m;
}

// The layers composited along the plan's sequence: by pixman where it has the operator
// (saturate: each pixman step within one LSB of golden's, checked here), else golden.
ImageRgba8 reference(const std::vector<ImageRgba8>& layers, const PipelinePlan& plan) {
  ImageRgba8 acc = layers.at(static_cast<size_t>(plan.chain.at(0)));
  for (size_t k = 1; k < plan.chain.size(); ++k) {
    const ImageRgba8& l = layers.at(static_cast<size_t>(plan.chain[k]));
    const ImageRgba8& src = plan.local_front ? l : acc;
    ImageRgba8 dst = plan.local_front ? acc : l;
    const ImageRgba8 g = golden_composite(plan.op, src, dst);
    if (pixman_has(plan.op)) {
      pixman_composite(plan.op, src, dst);
      acc = std::move(dst);
    } else {
      if (plan.op == BlendOp::kSaturate) {
        pixman_composite(plan.op, src, dst);
        INFO("saturate step " << k);
        CHECK(max_diff(dst, g) <= 1);
      }
      acc = g;
    }
  }
  return acc;
}

// sepia-sim's options for --scene layers --blend op on this test's cluster.
SimOptions layers_options(BlendOp op, Topology topology) {
  SimOptions opt;
  opt.scene = "layers";
  opt.nodes = kNodes;
  opt.width = opt.height = kSize;
  opt.tile_size = kTile;
  opt.blend_op = op;
  opt.topology = topology;
  return opt;
}

struct Run {
  std::vector<FrameScene> scenes;
  std::vector<PipelinePlan> plans;
  std::vector<ImageRgba8> want;  // the reference of each frame
};

// The frames sepia-sim makes for --scene layers --blend op; `reversed`: the visibility
// order reversed (node 4 in front) and planned for a daisy chain, which then streams
// back to front with the local BP in front.
Run make_run(BlendOp op, bool reversed) {
  const RunScene rs(layers_options(op, reversed ? Topology::Chain : Topology::Switched));
  Run r;
  for (int f = 0; f < kFrames; ++f) {
    const ClusterFramePtr cf = rs.make_frame(f);
    FrameScene s = cf->scene;
    PipelinePlan p = cf->plan;
    CHECK(p.op == op);  // the planner carries --blend's operator
    if (reversed) {
      std::reverse(s.order.begin(), s.order.end());
      p = plan_pipeline(s, true);
      p.op = op;
    }
    r.want.push_back(reference(make_layer_scene(kNodes, kSize, kSize, f), p));
    r.scenes.push_back(std::move(s));
    r.plans.push_back(std::move(p));
  }
  return r;
}

}  // namespace

TEST_CASE("blend names: under is over_reverse, mip max, minip min, and every operator",
          "[app][blend]") {
  std::map<std::string, BlendOp> m(blend_modes().begin(), blend_modes().end());
  CHECK(m.at("over") == BlendOp::kOver);
  CHECK(m.at("under") == BlendOp::kOverReverse);
  CHECK(m.at("mip") == BlendOp::kMax);
  CHECK(m.at("minip") == BlendOp::kMin);
  for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
    const auto op = static_cast<BlendOp>(k);
    CHECK(m.at(golden::blend_op_name(op)) == op);
  }
  CHECK(m.size() == golden::kBlendOpCount + 3);
}

TEST_CASE("transparent_is_identity: op(x, 0) == op(0, x) == x exactly for the ops it names",
          "[app][blend]") {
  std::mt19937 rng(11);
  std::vector<uint32_t> px;
  for (uint32_t a : {0u, 1u, 127u, 128u, 254u, 255u}) {
    for (uint32_t c : {0u, 1u, a / 2, a}) px.push_back(pack_rgba8(c, a - c, c / 3, a));
  }
  for (int i = 0; i < 20000; ++i) {
    const uint32_t a = rng() & 0xff;
    auto ch = [&] { return a ? rng() % (a + 1) : 0u; };
    px.push_back(pack_rgba8(ch(), ch(), ch(), a));
  }
  for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
    const auto op = static_cast<BlendOp>(k);
    bool identity = true;
    for (uint32_t x : px) {
      identity = identity && golden::blend(op, x, 0, 8) == x && golden::blend(op, 0, x, 8) == x;
    }
    INFO(golden::blend_op_name(op));
    CHECK(identity == transparent_is_identity(op));
  }
}

TEST_CASE("planner: an order-free operator streams a chain of bricks 0 -> N-1", "[app][blend]") {
  SimOptions opt;
  opt.scene = "phantom";
  opt.volume_size = 24;
  opt.width = opt.height = 32;
  opt.nodes = 8;
  opt.partition = PartitionKind::Bricks;
  opt.topology = Topology::Chain;
  opt.reference = false;
  // over needs the visibility order, which bricks do not keep monotone on a chain
  CHECK_THROWS_AS(RunScene(opt), std::invalid_argument);
  for (const BlendOp op : {BlendOp::kMax, BlendOp::kMin}) {
    opt.blend_op = op;
    const RunScene rs(opt);
    const ClusterFramePtr cf = rs.make_frame(0);
    CHECK(cf->plan.chain == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
    CHECK_FALSE(cf->plan.local_front);
    CHECK(cf->plan.op == op);
    CHECK(cf->scene.order != cf->plan.chain);  // the view's order is not the chain's
  }
}

TEST_CASE("board build: the over build for over's operators, the full one for any other",
          "[app][blend]") {
  CHECK(BoardRtl::untraced_build(board_ops(BlendOp::kOver)) == BoardBuild::kOver);
  for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
    const auto op = static_cast<BlendOp>(k);
    if (op == BlendOp::kOver || op == BlendOp::kSrc) continue;
    CHECK(BoardRtl::untraced_build(board_ops(op)) == BoardBuild::kFull);
  }
}

TEST_CASE("board registers: OP carries the operator, a code past the last is refused",
          "[app][blend]") {
  auto start = [](uint32_t op_word, std::string* err) {
    FrameConfig cfg;
    cfg.node = 0;
    cfg.tile_size = 4;
    cfg.tile_pixels = std::make_shared<std::vector<int>>(1, 16);
    cfg.local_tiles = {0};
    regs::RegisterFile rf(0);
    FrameConfigPtr started;
    for (regs::Write w : regs::frame_writes(cfg)) {
      if (w.addr == regs::csr_addr(csr::kOp)) w.words[0] = op_word;
      tlm::tlm_generic_payload p;
      p.set_command(tlm::TLM_WRITE_COMMAND);
      p.set_address(w.addr);
      p.set_data_ptr(reinterpret_cast<unsigned char*>(w.words.data()));
      p.set_data_length(static_cast<unsigned>(4 * w.words.size()));
      p.set_streaming_width(static_cast<unsigned>(4 * w.words.size()));
      const auto r = rf.transport(p);
      if (r.status != tlm::TLM_OK_RESPONSE) *err = r.error;
      if (r.started) started = r.started;
    }
    return started;
  };
  for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
    std::string err;
    const FrameConfigPtr c = start(k | 0x100u, &err);
    REQUIRE(c);
    CHECK(c->op == static_cast<BlendOp>(k));
    CHECK(c->local_front);
  }
  std::string err;
  CHECK_FALSE(start(golden::kBlendOpCount, &err));
  CHECK(err.find("OP: code 17 is no operator") != std::string::npos);
  // and the writes carry the config's operator
  FrameConfig cfg;
  cfg.op = BlendOp::kXor;
  cfg.local_front = true;
  bool seen = false;
  for (const regs::Write& w : regs::frame_writes(cfg)) {
    if (w.addr == regs::csr_addr(csr::kOp)) {
      seen = true;
      CHECK(w.words.at(0) == (static_cast<uint32_t>(BlendOp::kXor) | 0x100u));
    }
  }
  CHECK(seen);
}

// One SystemC simulation: 17 operators x 2 sequences x {rtl, model} clusters in lockstep.
TEST_CASE("layers, every operator, 5 nodes, 3 frames: rtl = model = golden = pixman",
          "[app][blend]") {
  std::vector<Run> runs;
  std::vector<ClusterJob> jobs;
  for (unsigned k = 0; k < golden::kBlendOpCount; ++k) {
    for (bool reversed : {false, true}) runs.push_back(make_run(static_cast<BlendOp>(k), reversed));
  }
  for (const Run& r : runs) {
    ClusterConfig rtl, model;
    rtl.network.switched = model.network.switched = !r.plans[0].local_front;
    rtl.board_is_rtl.assign(kNodes, true);
    rtl.board_ops = model.board_ops = board_ops(r.plans[0].op);
    jobs.push_back({&r.scenes, &r.plans, rtl});
    jobs.push_back({&r.scenes, &r.plans, model});
  }
  const std::vector<ClusterResult> res = run_clusters_lockstep(jobs, false);
  REQUIRE(res.size() == jobs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    const ClusterResult& rtl = res[2 * i];
    const ClusterResult& model = res[2 * i + 1];
    REQUIRE(rtl.sbps.size() == kFrames);
    REQUIRE(model.sbps.size() == kFrames);
    CHECK(rtl.rtl_board_cycles == rtl.board_cycles);
    for (int f = 0; f < kFrames; ++f) {
      const PipelinePlan& p = r.plans[static_cast<size_t>(f)];
      INFO(golden::blend_op_name(p.op)
           << (p.local_front ? ", local in front" : ", local behind") << ", frame " << f);
      // every node sends the whole SBP exactly when the operator needs it
      const size_t full = static_cast<size_t>(r.scenes[0].grid.count());
      CHECK((r.scenes[static_cast<size_t>(f)].nodes[1].img.px.size() ==
             static_cast<size_t>(kSize * kSize)) == !transparent_is_identity(p.op));
      CHECK(active_tiles(r.scenes[static_cast<size_t>(f)]).size() <= full);
      const ImageRgba8 g = golden_compose_sbp(r.scenes[static_cast<size_t>(f)], p);
      CHECK(golden_board_pipeline(r.scenes[static_cast<size_t>(f)], p).px == g.px);
      CHECK(rtl.sbps[static_cast<size_t>(f)].px == g.px);
      CHECK(model.sbps[static_cast<size_t>(f)].px == g.px);
      CHECK(g.px == r.want[static_cast<size_t>(f)].px);
      // the frame is not trivially transparent (the operator did something to look at)
      if (p.op != BlendOp::kClear) {
        CHECK(std::any_of(g.px.begin(), g.px.end(), [](uint32_t v) { return v != 0; }));
      }
    }
  }
}

// max and min are commutative and associative exactly: the planner streams an order-free
// operator in any order (a chain: 0 -> N-1 whatever the view), and the result does not
// depend on it. Five orders of the chain (the planner's, reversed, three shuffles), at
// rtl and model, give the same SBP bit for bit; one SystemC simulation.
TEST_CASE("mip and minip: the SBP does not depend on the order of the chain", "[app][blend]") {
  struct Perm {
    BlendOp op;
    std::vector<FrameScene> scenes;
    std::vector<PipelinePlan> plans;
  };
  std::vector<Perm> perms;
  std::mt19937 rng(5);
  for (const BlendOp op : {BlendOp::kMax, BlendOp::kMin}) {
    const RunScene rs(layers_options(op, Topology::Chain));
    for (int variant = 0; variant < 5; ++variant) {
      Perm p{op, {}, {}};
      for (int f = 0; f < kFrames; ++f) {
        const ClusterFramePtr cf = rs.make_frame(f);
        PipelinePlan plan = cf->plan;
        if (variant == 0) {
          std::vector<int> ids(kNodes);
          std::iota(ids.begin(), ids.end(), 0);
          CHECK(plan.chain == ids);  // the planner's chain for an order-free operator
        } else if (variant == 1) {
          std::reverse(plan.chain.begin(), plan.chain.end());
        } else {
          std::shuffle(plan.chain.begin(), plan.chain.end(), rng);
        }
        CHECK(plan.op == op);
        p.scenes.push_back(cf->scene);
        p.plans.push_back(std::move(plan));
      }
      perms.push_back(std::move(p));
    }
  }
  std::vector<ClusterJob> jobs;
  for (const Perm& p : perms) {
    ClusterConfig rtl, model;
    rtl.network.switched = model.network.switched = true;  // any order needs the switch
    rtl.board_is_rtl.assign(kNodes, true);
    rtl.board_ops = model.board_ops = board_ops(p.op);
    jobs.push_back({&p.scenes, &p.plans, rtl});
    jobs.push_back({&p.scenes, &p.plans, model});
  }
  const std::vector<ClusterResult> res = run_clusters_lockstep(jobs, false);
  REQUIRE(res.size() == jobs.size());
  for (size_t i = 0; i < perms.size(); ++i) {
    const size_t first = i / 5 * 5;  // the op's planner order
    for (int f = 0; f < kFrames; ++f) {
      INFO(golden::blend_op_name(perms[i].op) << ", order " << i % 5 << ", frame " << f);
      const ImageRgba8 want = golden_compose_sbp(perms[first].scenes[static_cast<size_t>(f)],
                                                 perms[first].plans[static_cast<size_t>(f)]);
      CHECK(golden_compose_sbp(perms[i].scenes[static_cast<size_t>(f)],
                               perms[i].plans[static_cast<size_t>(f)])
                .px == want.px);
      CHECK(res[2 * i].sbps.at(static_cast<size_t>(f)).px == want.px);
      CHECK(res[2 * i + 1].sbps.at(static_cast<size_t>(f)).px == want.px);
    }
  }
  // the orders did differ
  CHECK(perms[1].plans[0].chain != perms[0].plans[0].chain);
  CHECK(perms[2].plans[0].chain != perms[0].plans[0].chain);
}
