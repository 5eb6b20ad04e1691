// Edge scenes through the cluster: rtl and model boards, in lockstep, give the golden
// composition bit for bit: an empty volume (no active tile at all), a fully opaque one,
// one-voxel subvolumes, and a 1024-stage pipeline.
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

void levels_agree(const PreparedScene& scene, PartitionSpec part, int image) {
  RenderSettings rs;
  rs.image_width = rs.image_height = image;
  rs.threads = 1;
  OrbitSpec orbit{ViewParams{30.0, 20.0}, 40.0, 3};
  std::vector<FrameScene> frames;
  std::vector<PipelinePlan> plans;
  std::vector<ImageRgba8> golden;
  for (auto& vf : render_volume_frames(scene, orbit, part, rs, 16)) {
    plans.push_back(plan_pipeline(vf.scene, false));
    golden.push_back(golden_compose_sbp(vf.scene, plans.back()));
    frames.push_back(std::move(vf.scene));
  }
  ClusterConfig rtl, model;
  rtl.board_is_rtl.assign(static_cast<size_t>(part.nodes), true);
  const auto r = run_clusters_lockstep(frames, plans, {rtl, model}, false);
  for (size_t f = 0; f < golden.size(); ++f) {
    INFO("frame " << f);
    CHECK(r[0].sbps[f].px == golden[f].px);
    CHECK(r[1].sbps[f].px == golden[f].px);
    CHECK(r[0].latency_ms[f] >= 0.0);
    CHECK(std::abs(r[0].latency_ms[f] - r[1].latency_ms[f]) < 1e-6);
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
  levels_agree(uniform_scene(16, 0, 0.0), {PartitionKind::Bricks, 8}, 48);
}

TEST_CASE("cluster stability: fully opaque volume", "[sc][stability]") {
  levels_agree(uniform_scene(16, 255, 1.0), {PartitionKind::Bricks, 8}, 48);
}

TEST_CASE("cluster stability: one-voxel subvolumes", "[sc][stability]") {
  RenderSettings rs;
  levels_agree(prepare_builtin_scene("phantom", 4, rs), {PartitionKind::Bricks, 64}, 32);
}

TEST_CASE("cluster stability: a 1024-stage pipeline", "[sc][stability]") {
  RenderSettings rs;
  levels_agree(prepare_builtin_scene("phantom", 16, rs), {PartitionKind::Bricks, 1024}, 48);
}
