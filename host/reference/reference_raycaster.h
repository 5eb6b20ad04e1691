// The float64 reference: a plain ray caster for ground-truth images.
//
// Same camera (shear_warp.h's conventions), same classification (transfer function table,
// gradient modulation, central-difference normals) and same Phong shading as the
// shear-warp renderer, but nothing quantized: per voxel, double opacity per unit length a
// and shaded colour c; along each pixel's ray, samples every `step` units of length of
// the trilinear interpolation of the zero-padded grid of (a c, a); each sample composited
// front to back with opacity 1 - (1 - a)^step and colour c.
#pragma once

#include "image_float.h"
#include "shading.h"
#include "shear_warp.h"
#include "transfer_function.h"
#include "volume.h"

namespace sepia {

struct ReferenceOptions {
  double step = 0.25;           // units of length (smallest voxel spacing) between samples
  double termination = 0.9999;  // rays end once this opaque (changes pixels < 0.03 LSB)
  int threads = 0;
};

ImageRgbaF reference_render(const Volume& v, const TransferFunction& tf,
                            const ShadingParams& shading, const ViewParams& view, int width,
                            int height, const ReferenceOptions& opt = {});

}  // namespace sepia
