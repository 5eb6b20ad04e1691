#include "golden_compose.h"

#include <stdexcept>

#include "golden_blend.h"

namespace sepia {

ImageRgba8 compose_front_to_back(const std::vector<ImageRgba8>& layers,
                                 const std::vector<int>& order) {
  if (layers.empty()) throw std::invalid_argument("compose_front_to_back: no layers");
  std::vector<int> seq = order;
  if (seq.empty()) {
    for (int i = 0; i < static_cast<int>(layers.size()); ++i) seq.push_back(i);
  }
  ImageRgba8 acc(layers[0].width, layers[0].height, 0);
  for (int idx : seq) {
    if (idx < 0 || idx >= static_cast<int>(layers.size())) {
      throw std::invalid_argument("compose_front_to_back: order names a missing layer");
    }
    const ImageRgba8& l = layers[static_cast<size_t>(idx)];
    if (l.width != acc.width || l.height != acc.height) {
      throw std::invalid_argument("compose_front_to_back: layers differ in size");
    }
    for (size_t i = 0; i < acc.px.size(); ++i) acc.px[i] = golden::over8(acc.px[i], l.px[i]);
  }
  return acc;
}

DepthImage compose_depth(const std::vector<DepthImage>& layers, const std::vector<int>& order) {
  if (layers.empty()) throw std::invalid_argument("compose_depth: no layers");
  std::vector<int> seq = order;
  if (seq.empty()) {
    for (int i = 0; i < static_cast<int>(layers.size()); ++i) seq.push_back(i);
  }
  const ImageWide& first = layers[0].rgba;
  DepthImage acc{ImageWide(first.width, first.height, first.bits, 0),
                 std::vector<uint32_t>(first.px.size(), golden::kDepthFar)};
  for (int idx : seq) {
    if (idx < 0 || idx >= static_cast<int>(layers.size())) {
      throw std::invalid_argument("compose_depth: order names a missing layer");
    }
    const DepthImage& l = layers[static_cast<size_t>(idx)];
    if (l.rgba.width != first.width || l.rgba.height != first.height || l.rgba.bits != first.bits ||
        l.depth.size() != l.rgba.px.size()) {
      throw std::invalid_argument("compose_depth: layers differ in size or width");
    }
    // acc holds the layers before this one in order: it is src, and wins ties.
    for (size_t i = 0; i < acc.rgba.px.size(); ++i) {
      const golden::DepthPixel o =
          golden::blend_depth(golden::BlendOp::kDepth, {acc.rgba.px[i], acc.depth[i]},
                              {l.rgba.px[i], l.depth[i]}, first.bits);
      acc.rgba.px[i] = o.rgba;
      acc.depth[i] = o.depth;
    }
  }
  return acc;
}

}  // namespace sepia
