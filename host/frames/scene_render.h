// The software VolumePro's entry point: what sepia-sim calls to render a scene.
//
// clang-format off
//   Volume v = load_volume("head.nii.gz");            // volume_io.h: .nii .nii.gz .den .nhdr .nrrd
//   Volume v = make_builtin_volume("phantom", 128);   // procedural_volumes.h; throws on an
//                                                     // unknown name, listing the valid ones
//   RenderSettings rs;                                // 256x256, float mode, ERT 0.95, ...
//   PreparedScene scene = prepare_scene(std::move(v), default_transfer_function("phantom"), rs);
//   ViewParams view{30.0, 20.0};                      // yaw, pitch in degrees
//   FrameGeometry g = factorize(scene, view, rs);     // principal axis, SBP size, warp
//   std::vector<int> order;
//   std::vector<ImageRgba8> sbps =
//       render_node_sbps(scene, view, {PartitionKind::Bricks, 8}, rs, &order);
//   ImageRgba8 sbp = compose_front_to_back(sbps, order);     // golden_compose.h (golden::over8)
//   ImageRgba8 final_image = warp_to_final(sbp, g, rs.image_width, rs.image_height);
//   ImageRgba8 truth = reference_image(scene, view, rs);     // float64 ray caster
//   double db = psnr(final_image, truth);                    // image_metrics.h
// clang-format on
//
// MIP / MINIP: rs.composite = Composite::Mip (or Minip) before render_node_sbps, then
//   ImageRgba8 sbp = compose_sbps(sbps, order, rs.composite);  // golden kMax / kMin
//   finish_sbp(sbp, rs.composite);                             // minip: identity -> 0
//   ImageRgba8 final_image = warp_to_final(sbp, g, rs.image_width, rs.image_height);
// N nodes equal 1 node bit for bit, in any order (tests/test_mip.cpp).
//
// Isosurfaces: rs.composite = Composite::Iso (the first sample of alpha >= rs.iso_threshold
// along each ray, shear_warp_renderer.h), then
//   std::vector<IsoPlane> planes = render_node_isos(scene, g, p, rs);  // colour + depth
//   IsoPlane sbp = compose_isos(planes, order);         // z-composite (golden kDepth)
//   ImageRgba8 final_image = warp_to_final(sbp.rgba, g, rs.image_width, rs.image_height);
// N nodes equal 1 node bit for bit, colour and depth, in any order (tests/test_iso.cpp).
//
// Every SBP is premultiplied RGBA8 in the frame's common SBP coordinates
// (g.sbp_width x g.sbp_height), transparent where its node has no data. `order` is the
// front-to-back visibility order of the nodes (node n = sbps[n], box partition(...).boxes[n]).
// The 8-bit composition of the node SBPs matches the one-volume render (nodes = 1) within
// a few LSB (tests/test_partition.cpp states the bound); with early ray termination at
// threshold t each node stops on its own, which adds at most (1 - t) of full scale.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "classified_volume.h"
#include "golden_blend.h"
#include "golden_compose.h"
#include "golden_sbp.h"
#include "image.h"
#include "image_metrics.h"
#include "partition.h"
#include "procedural_volumes.h"
#include "reference_raycaster.h"
#include "shading.h"
#include "shear_warp.h"
#include "shear_warp_renderer.h"
#include "transfer_function.h"
#include "volume.h"
#include "volume_io.h"
#include "warp2d.h"
#include "worker_pool.h"

namespace sepia {

struct RenderSettings {
  int image_width = 256;
  int image_height = 256;
  RenderMode mode = RenderMode::Float;  // or RenderMode::Fixed (VolumePro-like widths)
  // over (front to back), mip or minip (shear_warp_renderer.h); the boards compose the
  // node SBPs with board_op(composite)
  Composite composite = Composite::Over;
  double minip_threshold = 0.02;  // Minip: the least sample alpha (0..1) that counts
  // Iso: the least sample alpha, in (0, 1], that is the ray's hit. What is thresholded is
  // the resampled classified opacity per unit length (the transfer function's opacity of
  // the scalar, times its gradient modulation), without opacity correction: the classified
  // volume keeps no scalar. 0.06: on brainsmall.den (opacity ramps to 1 at density 24/255,
  // at least 0.05 where not 0) the head's skin; on the phantom the ball inside the faint
  // shell (its opacity ramps 0.03 to 0.08 between scalars 0.35 and 0.45; the shell's is a
  // plateau of 0.05, which a threshold at it would split on rounding).
  double iso_threshold = 0.06;
  double early_termination = 0.95;  // ray opacity that ends a ray; >= 1 disables; over only
  int supersample = 1;              // sample planes per slice (trilinear when > 1)
  bool shading = true;              // Phong with one directional light, else unlit
  bool empty_space_skipping = true;
  int threads = 0;               // 0: all hardware threads
  double reference_step = 0.25;  // the reference ray caster's step, in voxels
  // The base planes' channel width (the boards', --channel-bits): 8, render_sbp's RGBA8;
  // 12 or 16, the float render quantized to it (quantize_sbp; float mode only).
  unsigned channel_bits = 8;
};

// A volume with its transfer function, classified once for many frames.
struct PreparedScene {
  Volume volume;
  TransferFunction tf;
  ShadingParams shading;
  ClassifiedVolume classified;
  // Worker threads for this scene's renders (none when rendering single-threaded); used
  // through shear_warp_options(rs, scene) by render_node_sbps (so render_volume_frames)
  // and render_final.
  std::shared_ptr<WorkerPool> pool;
};

PreparedScene prepare_scene(Volume v, TransferFunction tf, const RenderSettings& rs);
// The built-in volume with its default transfer function.
PreparedScene prepare_builtin_scene(const std::string& name, int size, const RenderSettings& rs);

FrameGeometry factorize(const PreparedScene& scene, const ViewParams& view,
                        const RenderSettings& rs);

ShearWarpOptions shear_warp_options(const RenderSettings& rs);
// The same, with the scene's worker threads (used when they are at least rs.threads).
ShearWarpOptions shear_warp_options(const RenderSettings& rs, const PreparedScene& scene);

// One SBP per node of the partition, each rendered from its box with a one-voxel ghost
// layer. Throws std::invalid_argument on a bad partition (see make_partition).
std::vector<ImageRgba8> render_node_sbps(const PreparedScene& scene, const ViewParams& view,
                                         const PartitionSpec& partition, const RenderSettings& rs,
                                         std::vector<int>* visibility_order = nullptr);
// The same for a frame already factorized and a partition already made.
std::vector<ImageRgba8> render_node_sbps(const PreparedScene& scene, const FrameGeometry& g,
                                         const Partition& p, const RenderSettings& rs);

// The board operator that composes node SBPs in this mode: kOver (front to back, in
// visibility order), kMax (mip), kMin (minip), kDepth (iso, with a depth word per pixel);
// max and min are commutative and associative, so any order gives the same SBP bit for
// bit, and so does the depth compare of iso planes (compose_isos).
golden::BlendOp board_op(Composite c);
// The SBP pixel of a ray without samples, the identity of board_op(c): 0 (transparent) for
// over, mip and iso (whose depth is then kIsoFar), 0xFFFFFFFF (white, opaque) for minip.
// The boards' accumulator starts at it; node SBPs hold it where the node has no samples.
uint32_t composite_identity(Composite c);
// Node SBPs composed as the boards do: over -> compose_front_to_back(sbps, order); mip,
// minip -> golden::blend(board_op(c)) of every SBP into composite_identity(c) (`order`,
// if given, only sets the sequence, which does not change the result). Not finished.
// Iso needs depths: std::invalid_argument (use compose_isos).
ImageRgba8 compose_sbps(const std::vector<ImageRgba8>& sbps, const std::vector<int>& order,
                        Composite c);

// An iso base plane: colour (8-bit premultiplied; opaque where the ray hit, else 0) and
// depth per pixel (row-major, rgba's size; iso_depth of the hit, smaller is nearer,
// kIsoFar = 0xFFFFFF without a hit), in common SBP coordinates.
// At rs.channel_bits > 8 (float mode) `wide` holds the colour at that width (golden::pack
// words, rgba's size; quantize_sbp of the float render) and rgba its 8-bit rounding; empty
// at 8 bits.
struct IsoPlane {
  ImageRgba8 rgba;
  std::vector<uint32_t> depth;
  std::vector<uint64_t> wide;
};
// One iso plane per node of the partition (rs.composite is taken as Iso whatever it is),
// each rendered from its box with a one-voxel ghost layer, the size and offset of
// render_node_sbps's SBPs (the whole SBP; colour 0 and depth kIsoFar where the node has
// no hit).
std::vector<IsoPlane> render_node_isos(const PreparedScene& scene, const FrameGeometry& g,
                                       const Partition& p, const RenderSettings& rs);
// The host's z-composite, as the boards' golden::BlendOp::kDepth (golden::blend_depth):
// (golden compose_depth on the 8-bit colours) the pixel of smaller depth wins whole, the depth is
// the minimum. Tie rule: the plane earlier in `order` wins (it is src, the stream in front; the
// accumulator of the earlier planes is src to each later one). `order` empty: 0, 1, ... Ties
// between two nodes' hits cannot arise (a depth names one sample plane of the ray, owned by one
// node); a node without a hit has colour 0 at kIsoFar, the identity. Throws std::invalid_argument
// on no planes, a bad order, or planes of different sizes.
IsoPlane compose_isos(const std::vector<IsoPlane>& planes, const std::vector<int>& order);
// After the last composition, before the warp: minip pixels still at the identity (no
// sample on the ray) become transparent; over and mip are left as they are.
void finish_sbp(ImageRgba8& sbp, Composite c);
// The same at the SBP's width (composite_identity(c, sbp.bits) -> 0), before it is rounded
// to 8 bits: a minimum just below the identity stays, though its rounding is all ones.
void finish_sbp(ImageWide& sbp, Composite c);

// A float base plane at W bits: each channel of clamp(x, 0, 1) * (2^W - 1) rounded to
// nearest (half up), colour capped at alpha (a valid premultiplied pixel), as to_rgba8
// does at 8 bits; packed as golden::pack.
ImageWide quantize_sbp(const ImageRgbaF& img, unsigned bits);
// The float renders of the partition's nodes at rs.channel_bits (float mode only).
std::vector<ImageWide> render_node_sbps_wide(const PreparedScene& scene, const FrameGeometry& g,
                                             const Partition& p, const RenderSettings& rs);
// composite_identity at a width: all ones for minip, else 0.
uint64_t composite_identity(Composite c, unsigned bits);

// The one-volume final image (SBP of the whole volume, finished, warped; iso: its colour).
ImageRgba8 render_final(const PreparedScene& scene, const ViewParams& view,
                        const RenderSettings& rs);

// The float64 reference ray caster's image of the same view, rounded to 8 bits (iso: the
// first hit of rs.iso_threshold along each image pixel's ray, reference_raycaster.h).
ImageRgba8 reference_image(const PreparedScene& scene, const ViewParams& view,
                           const RenderSettings& rs);

}  // namespace sepia
