// Frame planning: which pipeline a frame's visibility order allows, and a node's render
// cut down to the tiles it touches.
#pragma once

#include <cstdint>
#include <vector>

#include "golden_sbp.h"

namespace sepia {

// Throws std::invalid_argument (naming the reason) when a chain cannot composite the
// frame's visibility order.
PipelinePlan plan_pipeline(const FrameScene& scene, bool daisy_chain);

// Frames planned for a topology, each with the golden composition it is held against: the
// setup every cluster run shares.
struct PlannedFrames {
  std::vector<FrameScene> frames;
  std::vector<PipelinePlan> plans;
  std::vector<ImageRgba8> golden;
};
PlannedFrames plan_frames(std::vector<FrameScene> scenes, bool daisy_chain);

// A node's full-SBP render cropped to the bounding box of its pixels other than `empty`
// (transparent; for MINIP, min's identity): tiles outside it are neither sent nor blended
// (the scene's touched region); the BP's `empty` is `empty`, what pads its tiles.
NodeBasePlane crop_to_content(const ImageRgba8& sbp, uint64_t samples, uint32_t empty = 0);
// The same for a base plane wider than 8 bits: the BP's `wide` pixels, its img their
// 8-bit rounding (to_rgba8).
NodeBasePlane crop_to_content(const ImageWide& sbp, uint64_t samples, uint64_t empty = 0);

}  // namespace sepia
