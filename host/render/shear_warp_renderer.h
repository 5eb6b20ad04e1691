// The software VolumePro: shear-warp ray casting of a classified volume into a base plane.
//
// Per frame: a 4096-entry opacity-correction table (1 - (1 - a)^(d / s) for slice
// distance d and s sample planes per slice) and a shade table over the 2^14 encoded
// normals (Phong, lights in eye space). Per sample plane, front to back: the voxel rows
// a band of base-plane rows needs are shaded into a slice buffer (only the runs of
// non-transparent voxels: empty-space skipping), then each base-plane pixel in the span
// of its rows' shaded voxels takes the bilinear sample of that slice at its sheared
// position (the weights are constant over a slice) and composites it with the VolumePro
// operator
//   C_acc += (1 - a_acc) C_s ;  a_acc += (1 - a_acc) a_s   (premultiplied C_s).
// Rays whose opacity reaches the early-termination threshold are skipped through a
// path-compressed "next open pixel" list per row (Lacroute's opaque-pixel links).
// supersample = s > 1 adds s-1 planes between slices, trilinear (lerp of two slices).
// Rows are split into bands shared by threads (parallel_tasks: a WorkerPool's, or threads
// started for the call); each thread keeps its band scratch while it lives, so a pool's
// workers keep theirs from frame to frame.
//
// Float mode: float voxels, weights and accumulators.
// Fixed mode (VolumePro-like widths): shaded, opacity-corrected voxels as 12-bit
// premultiplied RGBA; bilinear weights 8-bit per axis (products sum to 2^16); the
// between-slice weight 8-bit; samples rounded back to 12 bits; accumulators 16-bit per
// channel (65535 = 1), composited with the exact rounding a * b / 65535 (as
// golden::mul_round at width 16) and saturating adds; output rounded to 8 bits.
//
// Subvolumes: a node renders the samples whose sheared position lies in its box of voxels
// [lo, hi) (extended to -1 on a face at the volume's low border; the field is zero
// outside the volume), reading one ghost voxel beyond hi. The ownership test works on the
// integer part of the sample position, so every sample of the frame belongs to exactly
// one node and is computed from the same voxels and weights as in the one-volume render.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "classified_volume.h"
#include "image.h"
#include "image_float.h"
#include "shading.h"
#include "shear_warp.h"
#include "worker_pool.h"

namespace sepia {

enum class RenderMode { Float, Fixed };

// What a ray makes of its samples (each the bilinear, or with supersampling trilinear,
// sample of the classified, shaded, premultiplied RGBA at the ray's crossing with a sample
// plane of the principal axis).
//   Over: front-to-back "over" of the opacity-corrected samples (direct volume rendering).
//   Mip: the per-channel maximum of the samples (colour and alpha each their own maximum),
//     without opacity correction (a projection, not an integral over the ray's length).
//     The base plane of an empty ray is transparent (0), max's identity.
//   Minip: the per-channel minimum of the samples whose alpha is at least
//     minip_threshold (and above 0: transparent samples are not part of the ray), no
//     opacity correction. The base plane of a ray with no such sample is 0xFFFFFFFF (white,
//     opaque), min's identity; finish_sbp() (scene_render.h) turns it back to transparent
//     after the last composition.
// Per channel, so that the boards' golden::BlendOp::kMax / kMin of the nodes' base planes
// is the extremum over the whole ray exactly: each sample belongs to one node and rounding
// to 8 bits is monotone, so it commutes with max and min. Early ray termination does not
// apply to Mip and Minip (every sample counts); empty-space skipping is exact for both
// (skipped samples are transparent: max's identity, and excluded from the minimum).
//   Iso: the isosurface of the classified opacity. Front to back, the first sample whose
//     alpha (the classified opacity per unit length, 0..1, without opacity correction; so
//     a threshold on the transfer function's value of the scalar, times the gradient
//     modulation if the table has it) reaches iso_threshold (> 0) is the ray's hit: the
//     pixel is that sample's shaded colour (its premultiplied colour over its alpha,
//     capped at 1), opaque, and its depth (iso_depth) is the sample plane's position along
//     the ray, the same number in every node's render. A ray without a hit is transparent
//     (0) with depth kIsoFar. The hit ends the ray (the ray's pixel is closed, as for
//     early termination, whatever early_termination says: no later sample changes it, so
//     this is exact), and empty-space skipping is exact (skipped samples have alpha 0,
//     below any threshold above 0). The boards z-composite the nodes' planes
//     (golden::BlendOp::kDepth): the sample of the first hit belongs to exactly one node,
//     whose own first hit it is (its earlier samples are the ray's earlier samples), and
//     the other nodes' hits lie behind it, so N nodes equal 1 node bit for bit; two nodes
//     never hit at the same depth (one sample plane, one owner), so the tie rule only
//     meets rays without a hit, whose colour is 0 in every node.
enum class Composite { Over, Mip, Minip, Iso };

const char* to_string(Composite c);
// "over", "mip", "minip", "iso"; throws std::invalid_argument naming the valid ones
// otherwise.
Composite parse_composite(const std::string& name);

// Iso: the depth of a ray without a hit (far), as golden's kDepthFar (24 bits).
constexpr uint32_t kIsoFar = 0xFFFFFF;
// Iso: the depth of a hit at sample plane m (object coordinate m / supersample along the
// principal axis, m in [-supersample, nk * supersample) over the volume and its zero
// border, nk = g.dims[g.axis]): its index in front-to-back order, 0 the first plane of the
// frame's rays. Smaller is nearer; it is the slice's index front to back times the
// supersample count plus the plane between slices, and the same in every node.
uint32_t iso_depth(const FrameGeometry& g, int supersample, int m);

// What a render did, for tests that show a switch changes the work (skipping, early
// termination, supersampling). A render adds its counts to these.
struct RenderCounters {
  uint64_t samples = 0;        // resampled slice samples composited into rays
  uint64_t voxels_shaded = 0;  // voxels shaded into slice buffers
};

struct ShearWarpOptions {
  RenderMode mode = RenderMode::Float;
  Composite composite = Composite::Over;
  double minip_threshold = 0.02;    // Minip: the least alpha (0..1) of a sample that counts
  double iso_threshold = 0.06;      // Iso: the least sample alpha (0..1], above 0, of a hit
  double early_termination = 0.95;  // ray opacity that ends a ray; >= 1 disables; Over only
  int supersample = 1;              // sample planes per slice, 1..8
  bool empty_space_skipping = true;
  int threads = 0;  // 0: all hardware threads
  // Vector code (AVX2, and float compositing in AVX-512, each chosen at run time where the
  // CPU has it) for shading and compositing; false runs the scalar code, the reference. Both give the same base plane
  // bit for bit in both modes (asserted in tests/test_shear_warp.cpp, "[simd]"). On by
  // default: faster in both modes on the machine of bench/README.md (see there).
  bool simd = true;
  // If set and of at least `threads` threads, its workers run the bands instead of new
  // threads (parallel_tasks).
  WorkerPool* pool = nullptr;
  RenderCounters* counters = nullptr;  // if set, the render adds its counts here
};

// Whether ShearWarpOptions::simd runs vector code on this CPU (else the scalar code).
bool render_simd_available();

// Base plane of the box's samples in common SBP coordinates (g.sbp_width x g.sbp_height),
// transparent where the box has no samples (Minip: the identity, (1, 1, 1, 1)). Float mode
// only. Iso: if depth is given, it receives each pixel's depth (row-major, the base plane's
// size; kIsoFar where the box has no hit); other modes leave it as it is. If spans is
// given, it receives the base plane's RowSpans, for warp_to_final_rgba8: each band finds
// its rows' spans while they are in its cache, so that the warp need not read them again
// on one thread.
ImageRgbaF render_sbp_float(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                            const ShadingParams& shading, const ShearWarpOptions& opt,
                            std::vector<uint32_t>* depth = nullptr, RowSpans* spans = nullptr);

// The same in the options' mode, as 8-bit premultiplied pixels.
ImageRgba8 render_sbp(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                      const ShadingParams& shading, const ShearWarpOptions& opt,
                      std::vector<uint32_t>* depth = nullptr);

}  // namespace sepia
