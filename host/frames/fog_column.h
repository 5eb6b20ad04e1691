// Chart 2's scene (README, "How deep a pipeline each width survives"): a column of
// translucent fog, 48 x 48 x 1024 voxels, to be seen along its length (--yaw 0 --pitch 0)
// and split into N slabs, so that every ray crosses all N stages. Density varies across
// and along the column, so colour and opacity vary per sample; the opacity, about 0.003
// a voxel (some 95% over the whole column), is a fraction of an 8-bit LSB a slab.
// sepia-sim --scene fog-column; bench/sweep_blend_depth.cpp and scripts/sweep.sh use it.
#pragma once

#include "scene_render.h"

namespace sepia {

Volume fog_column_volume();
TransferFunction fog_column_transfer_function();

// Chart 2's accuracy measure of a composed SBP: rounded to 8 bits (to_rgba8) against the
// float one-volume base plane quantized to 16 bits and rounded to 8 (truth_sbp below).
struct SbpAccuracy {
  double psnr_db = 0;
  int max_abs_err = 0;
};
ImageRgba8 float_truth_sbp(const PreparedScene& scene, const FrameGeometry& g,
                           const RenderSettings& rs);
SbpAccuracy sbp_accuracy(const ImageRgba8& sbp8, const ImageRgba8& truth);

}  // namespace sepia
