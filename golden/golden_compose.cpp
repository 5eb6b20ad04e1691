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

}  // namespace sepia
