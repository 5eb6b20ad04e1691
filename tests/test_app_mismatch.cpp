// The mismatch locator (app/sim_mismatch.h) at every operator and channel width: fed the
// tiles each board sent, with one board's output wrong in one pixel, it names that board,
// stage, tile and pixel; with every board right it blames the display's SBP.
#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "sim_display.h"
#include "sim_mismatch.h"

using namespace sepia;

namespace {

// Three nodes, each with a random BP over the whole 32x32 SBP (16x16 tiles), at `bits`.
FrameScene random_scene(unsigned bits, uint32_t seed) {
  std::mt19937 rng(seed);
  FrameScene s;
  s.grid = TileGrid{32, 32, 16};
  s.channel_bits = bits;
  const uint32_t max = (1u << bits) - 1;
  for (int n = 0; n < 3; ++n) {
    NodeBasePlane bp;
    bp.img = ImageRgba8(32, 32);
    bp.wide.resize(bp.img.px.size());
    for (size_t i = 0; i < bp.wide.size(); ++i) {
      // Premultiplied: colour at most alpha.
      const uint32_t a = rng() % (max + 1);
      uint64_t p = static_cast<uint64_t>(a) << (3 * bits);
      for (int c = 0; c < 3; ++c) p |= static_cast<uint64_t>(rng() % (a + 1)) << (c * bits);
      bp.wide[i] = p;
      bp.img.px[i] = to_rgba8(p, bits);
    }
    if (bits == 8) bp.wide.clear();  // at 8 bits img is the BP
    s.nodes.push_back(std::move(bp));
  }
  s.order = {0, 1, 2};
  return s;
}

// Each stage's output tiles, folded here from the BPs (every node touches every tile, so a
// tile starts as the first stage's local tile and each later stage blends in).
std::vector<std::vector<std::vector<uint64_t>>> stage_outputs(const ClusterFrame& cf) {
  const unsigned bits = cf.scene.channel_bits;
  std::vector<std::vector<std::vector<uint64_t>>> out;
  std::vector<std::vector<uint64_t>> acc;
  for (size_t k = 0; k < cf.stages.size(); ++k) {
    const NodeBasePlane& bp = cf.scene.nodes[static_cast<size_t>(cf.stages[k].node)];
    for (int id = 0; id < cf.scene.grid.count(); ++id) {
      const std::vector<uint64_t> local = bp_tile_words(bp, cf.scene.grid, id);
      if (k == 0) {
        acc.push_back(local);
        continue;
      }
      for (size_t i = 0; i < local.size(); ++i) {
        uint64_t& a = acc[static_cast<size_t>(id)][i];
        a = cf.plan.local_front ? golden::blend(cf.plan.op, local[i], a, bits)
                                : golden::blend(cf.plan.op, a, local[i], bits);
      }
    }
    out.push_back(acc);
  }
  return out;
}

ImageWide assemble(const ClusterFrame& cf, const std::vector<std::vector<uint64_t>>& tiles) {
  ImageWide sbp(cf.scene.grid.width, cf.scene.grid.height, cf.scene.channel_bits);
  for (size_t id = 0; id < tiles.size(); ++id) {
    paste_tile_pixels(sbp, cf.scene.grid, static_cast<int>(id), tiles[id]);
  }
  return sbp;
}

}  // namespace

TEST_CASE("the locator names the board that first went wrong, at every operator and width",
          "[mismatch]") {
  // Non-commutative operators on both sides, and the order-free ones.
  const golden::BlendOp ops[] = {golden::BlendOp::kOver, golden::BlendOp::kAtop,
                                 golden::BlendOp::kXor,  golden::BlendOp::kSaturate,
                                 golden::BlendOp::kMax,  golden::BlendOp::kMin};
  for (unsigned bits : {8u, 12u, 16u}) {
    for (golden::BlendOp op : ops) {
      for (bool front : {false, true}) {
        CAPTURE(bits, golden::blend_op_name(op), front);
        const PipelinePlan plan{{2, 0, 1}, front, op};
        const ClusterFramePtr cf =
            make_cluster_frame(random_scene(bits, bits * 100 + static_cast<unsigned>(op)), plan);
        const auto outputs = stage_outputs(*cf);
        // The fold above is golden's composition: the last stage's tiles make golden's SBP.
        const ImageWide golden = golden_compose_sbp_wide(cf->scene, cf->plan);
        REQUIRE(assemble(*cf, outputs.back()).px == golden.px);

        for (int bad_stage : {1, 2}) {
          CAPTURE(bad_stage);
          MismatchLocator loc;
          auto wrong = outputs;
          const int bad_tile = 3, bad_pixel = 37;
          uint64_t& p = wrong[static_cast<size_t>(bad_stage)][bad_tile][bad_pixel];
          const uint64_t right = p;
          p ^= uint64_t{1} << (3 * bits);  // alpha's low bit
          // Later stages carry the error on (whatever the operator makes of it).
          for (size_t k = 0; k < cf->stages.size(); ++k) {
            for (size_t id = 0; id < wrong[k].size(); ++id) {
              auto t = std::make_shared<Tile>();
              t->frame = cf->scene.frame;
              t->tile_id = static_cast<int>(id);
              t->px = wrong[k][id];
              t->bits = bits;
              loc.tile_sent(cf->stages[k].node, t, TileLeft{100 + k, sc_core::SC_ZERO_TIME});
            }
          }
          const Mismatch m = loc.locate(*cf, assemble(*cf, wrong.back()), golden);
          CHECK(m.board == plan.chain[static_cast<size_t>(bad_stage)]);
          CHECK(m.stage == bad_stage);
          CHECK(m.tile == bad_tile);
          CHECK(m.pixel_index == bad_pixel);
          CHECK(m.bits == bits);
          CHECK(m.expected == right);
          CHECK(m.actual == (right ^ (uint64_t{1} << (3 * bits))));
          CHECK(m.cycle == 100u + static_cast<unsigned>(bad_stage));
        }

        // Every board right, the display's SBP wrong: no board is blamed.
        MismatchLocator loc;
        for (size_t k = 0; k < cf->stages.size(); ++k) {
          for (size_t id = 0; id < outputs[k].size(); ++id) {
            auto t = std::make_shared<Tile>();
            t->frame = cf->scene.frame;
            t->tile_id = static_cast<int>(id);
            t->px = outputs[k][id];
            t->bits = bits;
            loc.tile_sent(cf->stages[k].node, t, TileLeft{});
          }
        }
        ImageWide shown = golden;
        shown.at(20, 5) ^= 1;
        const Mismatch m = loc.locate(*cf, shown, golden);
        CHECK(m.board == -1);
        CHECK(m.x == 20);
        CHECK(m.y == 5);
        CHECK(m.tile == 1);
      }
    }
  }
}

TEST_CASE("the locator names the board whose depth went wrong, in a depth frame", "[mismatch]") {
  for (bool front : {false, true}) {
    CAPTURE(front);
    FrameScene s = random_scene(8, 7);
    s.depth = true;
    std::mt19937 rng(11);
    for (NodeBasePlane& bp : s.nodes) {
      bp.depth.resize(bp.img.px.size());
      for (uint32_t& z : bp.depth) z = rng() % 4;  // few values: many ties
    }
    const PipelinePlan plan{{1, 2, 0}, front, golden::BlendOp::kDepth};
    const ClusterFramePtr cf = make_cluster_frame(std::move(s), plan);
    // Each stage's colour and depth, folded here with the tie rule (src wins).
    std::vector<std::vector<std::vector<uint64_t>>> px;
    std::vector<std::vector<std::vector<uint32_t>>> zs;
    std::vector<std::vector<uint64_t>> acc;
    std::vector<std::vector<uint32_t>> acc_z;
    const TileGrid& g = cf->scene.grid;
    for (size_t k = 0; k < cf->stages.size(); ++k) {
      const NodeBasePlane& bp = cf->scene.nodes[static_cast<size_t>(cf->stages[k].node)];
      for (int id = 0; id < g.count(); ++id) {
        const auto local = bp_tile_words(bp, g, id);
        const auto local_z = bp_tile_depth(bp, g, id);
        if (k == 0) {
          acc.push_back(local);
          acc_z.push_back(local_z);
          continue;
        }
        for (size_t i = 0; i < local.size(); ++i) {
          const golden::DepthPixel l{local[i], local_z[i]},
              st{acc[static_cast<size_t>(id)][i], acc_z[static_cast<size_t>(id)][i]};
          const golden::DepthPixel o = front ? golden::blend_depth(plan.op, l, st, 8)
                                             : golden::blend_depth(plan.op, st, l, 8);
          acc[static_cast<size_t>(id)][i] = o.rgba;
          acc_z[static_cast<size_t>(id)][i] = o.depth;
        }
      }
      px.push_back(acc);
      zs.push_back(acc_z);
    }
    std::vector<uint32_t> golden_z;
    const ImageWide golden = golden_compose_sbp_wide(cf->scene, cf->plan, &golden_z);
    REQUIRE(assemble(*cf, px.back()).px == golden.px);

    MismatchLocator loc;
    const int bad_stage = 1, bad_tile = 2, bad_pixel = 200;
    uint32_t& z = zs[bad_stage][bad_tile][bad_pixel];
    const uint32_t right = z;
    z ^= 0x800000;  // the colour stays right: only the depth is wrong
    for (size_t k = 0; k < cf->stages.size(); ++k) {
      for (size_t id = 0; id < px[k].size(); ++id) {
        auto t = std::make_shared<Tile>();
        t->frame = cf->scene.frame;
        t->tile_id = static_cast<int>(id);
        t->px = px[k][id];
        t->z = zs[k][id];
        loc.tile_sent(cf->stages[k].node, t, TileLeft{});
      }
    }
    const Mismatch m = loc.locate(*cf, golden, golden, golden_z, golden_z);
    CHECK(m.depth);
    CHECK(m.board == plan.chain[bad_stage]);
    CHECK(m.stage == bad_stage);
    CHECK(m.tile == bad_tile);
    CHECK(m.pixel_index == bad_pixel);
    CHECK(m.expected == m.actual);
    CHECK(m.expected_depth == right);
    CHECK(m.actual_depth == (right ^ 0x800000));
    CHECK(describe(m).find("at depth " + std::to_string(right)) != std::string::npos);
  }
}

TEST_CASE("the display holds a depth frame's depths to golden, not only its colours",
          "[mismatch]") {
  SimOptions opt;
  opt.scene = "phantom";
  opt.volume_size = 32;
  opt.width = opt.height = 64;
  opt.nodes = 3;
  opt.reference = false;
  opt.save_first = 1;  // no PNGs
  opt.save_last = 0;
  opt.blend = "depth";
  opt.blend_op = golden::BlendOp::kDepth;
  const RunScene scene(opt);
  const ClusterFramePtr cf = scene.make_frame(0);
  REQUIRE(cf->scene.depth);
  std::vector<uint32_t> z;
  const ImageWide golden = golden_compose_sbp_wide(cf->scene, cf->plan, &z);
  const auto near =
      std::find_if(z.begin(), z.end(), [](uint32_t d) { return d != golden::kDepthFar; });
  REQUIRE(near != z.end());  // the surface is in view

  FrameDisplay right(opt, scene);
  right.frame_done_depth(*cf, golden, z, sc_core::SC_ZERO_TIME);
  CHECK(right.result().bitexact);
  CHECK_FALSE(right.result().first_mismatch);

  FrameDisplay wrong(opt, scene);
  const size_t p = static_cast<size_t>(near - z.begin());
  std::vector<uint32_t> off = z;
  off[p] += 1;
  wrong.frame_done_depth(*cf, golden, off, sc_core::SC_ZERO_TIME);
  CHECK_FALSE(wrong.result().bitexact);
  REQUIRE(wrong.result().first_mismatch);
  const Mismatch& m = *wrong.result().first_mismatch;
  CHECK(m.board == -1);  // no board's tiles were seen: the display's SBP is what differs
  CHECK(static_cast<size_t>(m.y * golden.width + m.x) == p);
  CHECK(m.actual_depth == z[p] + 1);
}
