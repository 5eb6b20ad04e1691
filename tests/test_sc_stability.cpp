// Edge scenes through the cluster: rtl and model boards, in lockstep, give the golden
// composition bit for bit: an empty volume (no active tile at all), a fully opaque one,
// one-voxel subvolumes, and a 1024-stage pipeline.
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

// rtl_every: every how many boards is rtl in the first cluster (1: all).
void levels_agree(const PreparedScene& scene, PartitionSpec part, int image, int rtl_every = 1) {
  RenderSettings rs;
  rs.image_width = rs.image_height = image;
  rs.threads = 1;
  OrbitSpec orbit{ViewParams{30.0, 20.0}, 40.0, 3};
  std::vector<FrameScene> scenes;
  for (auto& vf : render_volume_frames(scene, orbit, part, rs, 16)) scenes.push_back(vf.scene);
  const PlannedFrames p = plan_frames(std::move(scenes), false);
  const auto& golden = p.golden;
  ClusterConfig rtl, model;
  // The least a frame with a tile can take: the CSR writes, one DMA set-up, one tile
  // through a board (CSR cycles, then decision, core latency, the tile's pixels padded to
  // 16x16 and the CRC trailer) and a switch's set-up to the display.
  const double min_ms =
      (rtl.host.csr_write + rtl.host.dma_setup + rtl.network.switch_latency).to_seconds() * 1e3 +
      (rtl.board.csr_config_cycles + rtl.board.decision_cycles + rtl.board.pipeline_latency_cycles +
       16 * 16 + 1) *
          rtl.board.clock_period.to_seconds() * 1e3;
  for (int n = 0; n < part.nodes; ++n) rtl.board_is_rtl.push_back(n % rtl_every == 0);
  rtl.board.quantum_cycles = 1;
  const auto r = run_clusters_lockstep(p.frames, p.plans, {rtl, model}, false);
  for (size_t f = 0; f < golden.size(); ++f) {
    INFO("frame " << f);
    CHECK(r[0].sbps[f].px == golden[f].px);
    CHECK(r[1].sbps[f].px == golden[f].px);
    // No tile at all: the frame is complete at its tick.
    if (active_tiles(p.frames[f]).empty()) {
      CHECK(r[0].latency_ms[f] == 0.0);
    } else {
      CHECK(r[0].latency_ms[f] >= min_ms);
    }
    // As in test_sc_end_to_end: within a clock a node (plus one) of the rtl; with model
    // boards in the rtl cluster too, that holds all the more.
    CHECK(std::abs(r[0].latency_ms[f] - r[1].latency_ms[f]) <=
          (part.nodes + 1) * rtl.board.clock_period.to_seconds() * 1e3);
  }
}

PreparedScene uniform_scene(int n, uint16_t value, double alpha) {
  Volume v(n, n, n);
  std::fill(v.data.begin(), v.data.end(), value);
  auto tf = make_piecewise_linear({{0.0, {0.8, 0.8, 0.8, alpha}}, {1.0, {0.8, 0.8, 0.8, alpha}}});
  RenderSettings rs;
  return prepare_scene(std::move(v), tf, rs);
}

}  // namespace

TEST_CASE("cluster stability: empty volume, no active tile", "[sc][stability]") {
  const PreparedScene scene = uniform_scene(16, 0, 0.0);
  const PartitionSpec part{PartitionKind::Bricks, 8};
  {  // the frames levels_agree runs: no node touches a tile, so no tile is active
    RenderSettings rs;
    rs.image_width = rs.image_height = 48;
    rs.threads = 1;
    const auto frames =
        render_volume_frames(scene, {ViewParams{30.0, 20.0}, 40.0, 3}, part, rs, 16);
    REQUIRE(frames.size() == 3);
    for (const auto& vf : frames) {
      INFO("frame " << vf.scene.frame);
      CHECK(vf.scene.grid.count() > 0);
      CHECK(active_tiles(vf.scene).empty());
    }
  }
  levels_agree(scene, part, 48);
}

TEST_CASE("cluster stability: fully opaque volume", "[sc][stability]") {
  levels_agree(uniform_scene(16, 255, 1.0), {PartitionKind::Bricks, 8}, 48);
}

TEST_CASE("cluster stability: one-voxel subvolumes", "[sc][stability]") {
  RenderSettings rs;
  levels_agree(prepare_builtin_scene("phantom", 4, rs), {PartitionKind::Bricks, 64}, 32);
}

TEST_CASE("cluster stability: a 1024-stage pipeline, every 64th board rtl", "[sc][stability]") {
  RenderSettings rs;
  levels_agree(prepare_builtin_scene("phantom", 16, rs), {PartitionKind::Bricks, 1024}, 48, 64);
}
