// The paper's claim: pipelined, the cluster's throughput stays at the renderer's frame
// rate as nodes are added, while the latency grows with the pipeline's depth. Every
// node count of a case runs in one SystemC simulation (lockstep), on one fixed volume.
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

using Scaled = PlannedFrames;

Scaled make(int nodes) {
  static const PreparedScene scene = [] {
    RenderSettings rs;
    rs.image_width = rs.image_height = 128;
    return prepare_builtin_scene("phantom", 64, rs);
  }();
  RenderSettings rs;
  rs.image_width = rs.image_height = 128;
  rs.threads = 1;
  OrbitSpec orbit{ViewParams{20.0, 15.0}, 10.0, 4};
  std::vector<FrameScene> scenes;
  for (auto& vf : render_volume_frames(scene, orbit, {PartitionKind::Bricks, nodes}, rs, 16)) {
    scenes.push_back(std::move(vf.scene));
  }
  return plan_frames(std::move(scenes), false);
}

std::vector<ClusterResult> run_all(const std::vector<int>& counts, bool rtl,
                                   std::vector<Scaled>& scaled) {
  std::vector<ClusterJob> jobs;
  for (int n : counts) scaled.push_back(make(n));
  for (size_t i = 0; i < counts.size(); ++i) {
    ClusterConfig cfg;
    cfg.board_is_rtl.assign(static_cast<size_t>(counts[i]), rtl);
    jobs.push_back(ClusterJob{&scaled[i].frames, &scaled[i].plans, cfg});
  }
  auto results = run_clusters_lockstep(jobs, false);
  for (size_t i = 0; i < counts.size(); ++i) {
    INFO(counts[i] << " nodes");
    for (size_t f = 0; f < scaled[i].golden.size(); ++f) {
      CHECK(results[i].sbps[f].px == scaled[i].golden[f].px);
    }
    CHECK(results[i].simulated_fps == Approx(30.0).epsilon(0.01));
  }
  return results;
}

}  // namespace

TEST_CASE("scaling at rtl: 1 to 16 nodes hold 30 frames/s", "[sc][scaling]") {
  std::vector<Scaled> scaled;
  const auto r = run_all({1, 2, 4, 8, 16}, true, scaled);
  CHECK(r.back().rtl_board_cycles > 0);
}

TEST_CASE("scaling at model level: 64 to 1024 nodes hold 30 frames/s, latency grows with depth",
          "[sc][scaling]") {
  std::vector<Scaled> scaled;
  const auto r = run_all({64, 256, 1024}, false, scaled);
  // Rendering a 64^3 volume's brick takes microseconds at these counts: what is left of
  // the latency is the pipeline, one tile transfer per stage.
  CHECK(r[1].latency_ms[0] > 2.0 * r[0].latency_ms[0]);
  CHECK(r[2].latency_ms[0] > 2.0 * r[1].latency_ms[0]);
  CHECK(r[2].network_levels > r[0].network_levels);
}
