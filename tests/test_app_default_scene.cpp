// sepia-sim's application layer (app/) against the cluster: its default scene, built the
// way the program builds it.
#include <catch2/catch.hpp>
#include <cmath>

#include "cluster_run.h"
#include "frame_scene.h"
#include "sim_frames.h"

using namespace sepia;

// sepia-sim's default run (SimOptions' defaults: rtl boards at quantum 256), the same at
// quantum 1 and at model level name the same busiest resource, from busy cycles (a tile
// in the board), not cycles clocked (which hold drain windows and quantum padding).
TEST_CASE("cluster timing, default scene: rtl and model agree on the busiest resource", "[sc]") {
  const SimOptions opt;
  const RunScene scene(opt);
  std::vector<FrameScene> scenes;
  std::vector<PipelinePlan> plans;
  for (int f = 0; f < opt.frames; ++f) {
    const ClusterFramePtr cf = scene.make_frame(f);
    scenes.push_back(cf->scene);
    plans.push_back(cf->plan);
  }
  ClusterConfig rtl, rtl1, model;
  rtl.board_is_rtl.assign(static_cast<size_t>(opt.nodes), true);
  rtl1.board_is_rtl = rtl.board_is_rtl;
  rtl.board.quantum_cycles = model.board.quantum_cycles = opt.quantum_cycles;
  rtl1.board.quantum_cycles = 1;
  const auto r = run_clusters_lockstep(scenes, plans, {rtl, rtl1, model}, false);
  const auto busy = [](const ClusterResult& c) {
    return static_cast<double>(c.board_busy_cycles_max);
  };
  INFO("busiest: rtl " << r[0].busiest_resource << ", rtl at quantum 1 " << r[1].busiest_resource
                       << ", model " << r[2].busiest_resource << "; busiest board's busy cycles "
                       << busy(r[0]) << ", " << busy(r[1]) << ", " << busy(r[2]));
  CHECK(r[0].busiest_resource == r[2].busiest_resource);
  CHECK(r[1].busiest_resource == r[2].busiest_resource);
  CHECK(r[0].board_busy_cycles < r[0].board_cycles);
  // Cycle-exact, busy cycles are the model's within the cycle grid; at quantum 256 a
  // batch clocked while a tile is in the board counts whole (measured 4% more).
  CHECK(std::abs(busy(r[1]) - busy(r[2])) <= 0.001 * busy(r[2]));
  CHECK(std::abs(busy(r[0]) - busy(r[2])) <= 0.1 * busy(r[2]));
  CHECK_FALSE(r[0].simulated_fps_measured);  // one frame: derived from the frame tick
}
