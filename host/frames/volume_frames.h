// A volume scene as the cluster's sequence of frames: per frame, the view of an orbit,
// its shear-warp factorization, every node's base plane (its subvolume's render, cropped
// to the pixels it touches) and the visibility order of the subvolumes.
#pragma once

#include <functional>
#include <vector>

#include "frame_scene.h"
#include "scene_render.h"

namespace sepia {

struct OrbitSpec {
  ViewParams first_view;
  double orbit_deg = 0.0;  // yaw added per frame
  int frames = 1;
};

struct VolumeFrame {
  FrameScene scene;
  FrameGeometry geometry;
  ViewParams view;
  // rs.composite: the boards compose the nodes with board_op(composite), starting from
  // composite_identity(composite), and the display applies finish_sbp() before the warp.
  // For minip each node's base plane is cropped to its pixels that differ from the
  // identity (0xFFFFFFFF), and the pixels outside a crop count as the identity.
  Composite composite = Composite::Over;
};

// The view of frame f.
ViewParams orbit_view(const OrbitSpec& orbit, int f);

// Frame `frame` of the view: every node's subvolume rendered into its base plane (cropped
// to the pixels it touches) and the visibility order of the subvolumes (which only over
// needs; mip and minip give the same SBP in any order).
// `renders`, given (a flag by node), leaves the nodes it does not flag unrendered: empty
// base planes, for the caller to fill in (a run across ranks renders each node on its
// owner's rank: app/sim_rank_frames.h).
VolumeFrame render_volume_frame(const PreparedScene& scene, const Partition& partition,
                                const ViewParams& view, int frame, const RenderSettings& rs,
                                int tile_size, const std::vector<bool>* renders = nullptr);

// Renders every node's subvolume for every frame. `progress(f)` is called after frame f.
// Throws std::invalid_argument on a bad partition.
std::vector<VolumeFrame> render_volume_frames(const PreparedScene& scene, const OrbitSpec& orbit,
                                              const PartitionSpec& partition,
                                              const RenderSettings& rs, int tile_size,
                                              const std::function<void(int)>& progress = {});

}  // namespace sepia
