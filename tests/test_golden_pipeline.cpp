// Fidelity `golden`: the boards' path with no time (golden::board_frame stage by stage over
// plan_stages' tile lists) against the pixel-wise composition (golden_compose_sbp). The two
// share only the rounding contract, so these tests fail if the stage lists, the padding,
// the stream merge or the local-front side go wrong in either.
#include <algorithm>
#include <catch2/catch.hpp>

#include "frame_scene.h"
#include "layer_scene.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

void check_paths_agree(const FrameScene& s, bool chain) {
  const PipelinePlan plan = plan_pipeline(s, chain);
  const ImageRgba8 boards = golden_board_pipeline(s, plan);
  const ImageRgba8 pixels = golden_compose_sbp(s, plan);
  REQUIRE(boards.width == pixels.width);
  REQUIRE(boards.height == pixels.height);
  CHECK(boards.px == pixels.px);
  // Something was composed: a frame of transparent pixels agrees trivially.
  CHECK(std::count(pixels.px.begin(), pixels.px.end(), 0u) <
        static_cast<std::ptrdiff_t>(pixels.px.size()));
}

}  // namespace

TEST_CASE("plan_stages: each stage's stream is what the stages before it touch",
          "[golden][pipeline]") {
  const FrameScene s = layer_frame_scene(5, 67, 45, 16, 0);
  const PipelinePlan plan = plan_pipeline(s, false);
  const auto stages = plan_stages(s, plan);
  REQUIRE(stages.size() == 5);
  std::vector<int> carried;
  for (size_t k = 0; k < stages.size(); ++k) {
    CHECK(stages[k].node == plan.chain[k]);
    CHECK(stages[k].net_tiles == carried);
    CHECK(stages[k].local_tiles ==
          tiles_touched(s.nodes[static_cast<size_t>(plan.chain[k])], s.grid));
    CHECK(stages[k].next_hop == (k + 1 < stages.size() ? plan.chain[k + 1] : -1));
    std::vector<int> u;
    std::set_union(carried.begin(), carried.end(), stages[k].local_tiles.begin(),
                   stages[k].local_tiles.end(), std::back_inserter(u));
    carried = u;
  }
  CHECK(carried == active_tiles(s));
}

TEST_CASE("golden board pipeline = pixel-wise composition: layers, switched and chain",
          "[golden][pipeline]") {
  for (int nodes : {1, 2, 5, 8}) {
    for (int f = 0; f < 3; ++f) {
      INFO(nodes << " nodes, frame " << f);
      FrameScene s = layer_frame_scene(nodes, 67, 45, 16, f);
      check_paths_agree(s, false);
      check_paths_agree(s, true);  // ascending order: local behind
      std::reverse(s.order.begin(), s.order.end());
      check_paths_agree(s, true);  // descending: the chain puts the local BP in front
      check_paths_agree(s, false);
    }
  }
}

TEST_CASE("golden board pipeline = pixel-wise composition: rendered bricks and slabs",
          "[golden][pipeline]") {
  RenderSettings rs;
  rs.image_width = rs.image_height = 64;
  rs.threads = 1;
  const PreparedScene scene = prepare_builtin_scene("phantom", 32, rs);
  for (PartitionKind kind : {PartitionKind::Bricks, PartitionKind::Slabs}) {
    for (int nodes : {2, 7}) {
      const auto frames = render_volume_frames(scene, OrbitSpec{ViewParams{30.0, 20.0}, 120.0, 3},
                                               PartitionSpec{kind, nodes}, rs, 16);
      for (const auto& vf : frames) {
        INFO(nodes << " nodes, yaw " << vf.view.yaw_deg);
        check_paths_agree(vf.scene, false);
        if (kind == PartitionKind::Slabs) check_paths_agree(vf.scene, true);
      }
    }
  }
}
