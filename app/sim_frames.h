// sepia-sim's frames: the host side of a run, from the command line's scene to the
// cluster's frames (and, for a volume, what the display needs to warp and check them).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "frame_scene.h"
#include "sim_options.h"
#include "volume_frames.h"

namespace sepia {

// What the host side produces for the run: the cluster's frames and, for a volume, what
// the display needs to warp them and the reference to hold them against.
struct SceneFrames {
  std::string name;
  std::vector<FrameScene> scenes;
  // A volume's frames only (empty for 'layers'): each frame's view and factorization.
  std::vector<ViewParams> views;
  std::vector<FrameGeometry> geometry;
  std::unique_ptr<PreparedScene> prepared;
  RenderSettings rs;
};

// Renders (or, for 'layers', draws) every frame of the run. Throws on a bad volume file,
// transfer function or partition.
SceneFrames build_frames(const SimOptions& opt);

// Every node's base plane widened to the whole SBP with transparent pixels: each node
// then sends, and each board blends, every tile (--full-sbp, for measuring what the
// touched region saves). The rendering, done before, is unchanged.
void widen_to_full_sbp(std::vector<FrameScene>& scenes);

}  // namespace sepia
