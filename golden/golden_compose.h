// Whole-image composition with the golden operator: the reference every board path is
// checked against.
#pragma once

#include <cstdint>
#include <vector>

#include "golden_sbp.h"
#include "image.h"

namespace sepia {

// layers[order[0]] is the front-most; empty order means 0, 1, 2, ... All layers must have
// the same size (std::invalid_argument otherwise).
ImageRgba8 compose_front_to_back(const std::vector<ImageRgba8>& layers,
                                 const std::vector<int>& order = {});

// A colour image with a depth a pixel (golden::kDepthFar: no surface, colour 0).
struct DepthImage {
  ImageWide rgba;
  std::vector<uint32_t> depth;  // row-major, rgba's size
};
// The z-composite of whole images (golden::blend_depth with kDepth): at each pixel the
// nearest surface, and of equal depths the layer earlier in `order` (order[0] is src to
// all the rest: the tie rule). Empty order: 0, 1, 2, ... Layers must agree in size and width
// (std::invalid_argument otherwise). With no layer covering a pixel: colour 0, kDepthFar.
DepthImage compose_depth(const std::vector<DepthImage>& layers, const std::vector<int>& order = {});

}  // namespace sepia
