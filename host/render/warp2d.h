// The 2D warp of a (super) base plane into the final image: bilinear resampling of the
// premultiplied SBP through the inverse of the factorization's warp (zero outside).
#pragma once

#include "image.h"
#include "image_float.h"
#include "shear_warp.h"
#include "worker_pool.h"

namespace sepia {

// out_w x out_h may differ from the geometry's image size: the final image is then the
// same view scaled to that size. threads: 0 for all hardware threads (rows are split).
// simd: the inner pixels (all four taps inside the SBP) in vector code (AVX2, and the
// float warp's rows four pixels a step in AVX-512 where the CPU has it, both chosen at run
// time), the same operations in the same order as the scalar code (false), so the same
// image bit for bit (asserted in tests/test_shear_warp.cpp, "[simd]").
// Float SBP to an 8-bit final image: bilinear in float, then to_rgba8 of each pixel.
// spans: the SBP's RowSpans if known (render_sbp_float gives them), one a row (else
// std::invalid_argument); without them the warp finds them itself, one row after another.
ImageRgba8 warp_to_final_rgba8(const ImageRgbaF& sbp, const FrameGeometry& g, int out_w, int out_h,
                               int threads = 0, WorkerPool* pool = nullptr, bool simd = true,
                               const RowSpans* spans = nullptr);
// 8-bit in and out: bilinear in float, rounded to nearest.
ImageRgba8 warp_to_final(const ImageRgba8& sbp, const FrameGeometry& g, int out_w, int out_h,
                         int threads = 0, WorkerPool* pool = nullptr, bool simd = true);

}  // namespace sepia
