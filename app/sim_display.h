// sepia-sim's display: every frame's SBP checked bit for bit against the golden model,
// warped into the final image (a PNG under --out), and held against the float64
// reference render of the same view.
#pragma once

#include <string>
#include <vector>

#include "image.h"
#include "sim_frames.h"
#include "sim_options.h"

namespace sepia {

struct DisplayResult {
  bool bitexact = true;             // every frame equal to the golden model's
  std::vector<std::string> images;  // frame_NNNN.png
  std::vector<std::string> references;
  std::vector<double> psnr_db;  // per frame, against the reference (empty without one)
};

// Writes the frames (and references) under opt.out_dir; names each frame that differs on
// stderr. Throws if a PNG cannot be written.
DisplayResult show_frames(const SimOptions& opt, const SceneFrames& sf,
                          const std::vector<ImageRgba8>& sbps,
                          const std::vector<ImageRgba8>& golden);

}  // namespace sepia
