// The float64 reference: a plain ray caster for ground-truth images.
//
// Same camera (shear_warp.h's conventions), same classification (transfer function table,
// gradient modulation, central-difference normals) and same Phong shading as the
// shear-warp renderer, but nothing quantized: per voxel, double opacity per unit length a
// and shaded colour c; along each pixel's ray, samples every `step` units of length of
// the trilinear interpolation of the zero-padded grid of (a c, a); each sample composited
// front to back with opacity 1 - (1 - a)^step and colour c.
//
// Mip and Minip (shear_warp_renderer.h's Composite): the per-channel maximum / minimum of
// the same field's (a c, a), without opacity correction, sampled where the pixel's ray
// crosses the sample planes of the principal axis (object coordinate m / supersample for
// every integer m over the volume and its zero border), the samples the VolumePro's rays
// take. Each sample is the trilinear interpolation of the double grid at the exact
// crossing, so the differences to the renderer are its 12-bit voxels (and 8-bit weights in
// fixed mode), the 8-bit base plane and the 2D warp. Minip takes the samples of alpha at
// least minip_threshold (and above 0); a ray with none is transparent.
//
// Iso: the same samples, front to back; the first of alpha >= iso_threshold is the hit:
// colour (a c) / a capped at 1, opaque; a ray without a hit is transparent.
#pragma once

#include <cstdint>
#include <vector>

#include "image_float.h"
#include "shading.h"
#include "shear_warp.h"
#include "shear_warp_renderer.h"
#include "transfer_function.h"
#include "volume.h"

namespace sepia {

struct ReferenceOptions {
  double step = 0.25;           // units of length (smallest voxel spacing) between samples
  double termination = 0.9999;  // rays end once this opaque (changes pixels < 0.03 LSB)
  int threads = 0;
  Composite composite = Composite::Over;
  double minip_threshold = 0.02;  // Minip: the least sample alpha that counts
  double iso_threshold = 0.06;    // Iso: the least sample alpha of a hit, > 0
  int supersample = 1;            // Mip, Minip, Iso: sample planes per slice
};

ImageRgbaF reference_render(const Volume& v, const TransferFunction& tf,
                            const ShadingParams& shading, const ViewParams& view, int width,
                            int height, const ReferenceOptions& opt = {});

// Mip, Minip and Iso only (std::invalid_argument for Over): the base plane (g.sbp_width x
// g.sbp_height) of the same samples in double. Base-plane pixel (u, v)'s ray takes, at
// sample plane k = m / supersample, the trilinear sample at (i, j, k) = (u - shear_i k -
// trans_i, v - shear_j k - trans_j, k) (shear_warp.h), the sample the renderer takes in
// exact arithmetic. A Minip ray without samples is the identity (1, 1, 1, 1), as in the
// renderer's unfinished base plane. Iso: if depth is given, it receives iso_depth of each
// pixel's hit (kIsoFar without one), as the renderer's.
ImageRgbaF reference_sbp(const Volume& v, const TransferFunction& tf, const ShadingParams& shading,
                         const FrameGeometry& g, const ReferenceOptions& opt,
                         std::vector<uint32_t>* depth = nullptr);

}  // namespace sepia
