// The built-in 'layers' scene: one translucent RGBA layer per node, no volume.
#pragma once

#include <vector>

#include "frame_scene.h"
#include "image.h"

namespace sepia {

// Layer i is a soft-edged translucent disc of its own colour and place, premultiplied,
// transparent elsewhere. Deterministic. The discs sit on a circle about the image centre
// and turn 10 degrees about it a frame, so that every frame of a run is a different
// image (and the discs stay inside the image).
std::vector<ImageRgba8> make_layer_scene(int layers, int width, int height, int frame = 0);

// The layers of `frame` as one frame of the cluster: layer i is node i's base plane
// (cropped to its disc), the visibility order 0, 1, 2, ... (node 0 in front); each node's
// modeled render is a slab `depth` voxels deep behind its base plane.
FrameScene layer_frame_scene(int nodes, int width, int height, int tile_size, int frame,
                             int depth = 128);

}  // namespace sepia
