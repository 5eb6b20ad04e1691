#include "layer_scene.h"

#include <cmath>
#include <glm/glm.hpp>

namespace sepia {

std::vector<ImageRgba8> make_layer_scene(int layers, int width, int height, int frame) {
  static const glm::dvec3 kPalette[] = {{0.95, 0.25, 0.20}, {0.20, 0.75, 0.30}, {0.25, 0.40, 0.95},
                                        {0.95, 0.85, 0.20}, {0.80, 0.30, 0.85}, {0.20, 0.85, 0.85}};
  std::vector<ImageRgba8> out;
  const glm::dvec2 size(width, height);
  const double radius = 0.3 * std::min(width, height);
  for (int i = 0; i < layers; ++i) {
    const double phase = 2.0 * M_PI * i / std::max(layers, 1) + M_PI / 18.0 * frame;
    const glm::dvec2 centre =
        size * 0.5 + glm::dvec2(std::cos(phase), std::sin(phase)) * radius * 0.6;
    const glm::dvec3 colour = kPalette[i % 6];
    const double peak_alpha = 0.35 + 0.5 * ((i * 37) % 10) / 10.0;
    ImageRgba8 img(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre) / radius;
        const double alpha = peak_alpha * glm::clamp((1.0 - d) * 6.0, 0.0, 1.0);
        const glm::dvec3 c = colour * alpha;  // premultiplied
        img.at(x, y) = pack_rgba8(static_cast<uint32_t>(std::lround(c.r * 255)),
                                  static_cast<uint32_t>(std::lround(c.g * 255)),
                                  static_cast<uint32_t>(std::lround(c.b * 255)),
                                  static_cast<uint32_t>(std::lround(alpha * 255)));
      }
    }
    out.push_back(std::move(img));
  }
  return out;
}

}  // namespace sepia

namespace sepia {

FrameScene layer_frame_scene(int nodes, int width, int height, int tile_size, int frame,
                             int depth) {
  FrameScene scene;
  scene.frame = frame;
  scene.grid = TileGrid{width, height, tile_size};
  const auto layers = make_layer_scene(nodes, width, height, frame);
  for (int n = 0; n < nodes; ++n) {
    NodeBasePlane bp = crop_to_content(layers[static_cast<size_t>(n)], 0);
    bp.samples = static_cast<uint64_t>(bp.img.width) * bp.img.height * depth;
    scene.nodes.push_back(std::move(bp));
    scene.order.push_back(n);
  }
  return scene;
}

}  // namespace sepia
