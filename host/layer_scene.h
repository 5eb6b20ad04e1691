// The skeleton's built-in scene: one translucent RGBA layer per node.
#pragma once

#include <vector>

#include "image.h"

namespace sepia {

// Layer i is a soft-edged translucent disc of its own colour and place, premultiplied,
// transparent elsewhere; layer 0 is meant to be the front-most. Deterministic.
std::vector<ImageRgba8> make_layer_scene(int layers, int width, int height);

}  // namespace sepia
