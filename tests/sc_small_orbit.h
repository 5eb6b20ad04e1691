// The frames the cluster-identity tests (test_sc_threads.cpp, test_sc_idle.cpp) run: a
// 32^3 phantom at 80x80, two frames with a 35-degree orbit between them, on `nodes` bricks
// (switched) or slabs (a chain needs a monotone visibility order), planned with golden.
#pragma once

#include <utility>
#include <vector>

#include "volume_frames.h"

namespace sepia {

inline PlannedFrames small_orbit(int nodes, bool switched) {
  static const PreparedScene scene = [] {
    RenderSettings rs;
    rs.image_width = rs.image_height = 80;
    return prepare_builtin_scene("phantom", 32, rs);
  }();
  RenderSettings rs;
  rs.image_width = rs.image_height = 80;
  rs.threads = 1;
  const PartitionSpec part{switched ? PartitionKind::Bricks : PartitionKind::Slabs, nodes};
  std::vector<FrameScene> scenes;
  for (auto& vf : render_volume_frames(scene, {ViewParams{25.0, 15.0}, 35.0, 2}, part, rs, 16)) {
    scenes.push_back(std::move(vf.scene));
  }
  return plan_frames(std::move(scenes), !switched);
}

}  // namespace sepia
