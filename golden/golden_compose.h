// Whole-image composition with the golden operator: the reference every board path is
// checked against.
#pragma once

#include <vector>

#include "image.h"

namespace sepia {

// layers[order[0]] is the front-most; empty order means 0, 1, 2, ... All layers must have
// the same size (std::invalid_argument otherwise).
ImageRgba8 compose_front_to_back(const std::vector<ImageRgba8>& layers,
                                 const std::vector<int>& order = {});

}  // namespace sepia
