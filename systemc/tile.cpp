#include "tile.h"

#include <algorithm>

namespace sepia {

TilePtr cut_tile(const ImageRgba8& img, const TileGrid& grid, int frame, int tile_id) {
  auto t = std::make_shared<Tile>();
  t->frame = frame;
  t->tile_id = tile_id;
  t->x0 = (tile_id % grid.cols()) * grid.tile_size;
  t->y0 = (tile_id / grid.cols()) * grid.tile_size;
  t->width = std::min(grid.tile_size, grid.width - t->x0);
  t->height = std::min(grid.tile_size, grid.height - t->y0);
  t->px.reserve(static_cast<size_t>(t->width) * t->height);
  for (int y = 0; y < t->height; ++y) {
    for (int x = 0; x < t->width; ++x) t->px.push_back(img.at(t->x0 + x, t->y0 + y));
  }
  return t;
}

void paste_tile(ImageRgba8& img, const Tile& t) {
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      img.at(t.x0 + x, t.y0 + y) = t.px[static_cast<size_t>(y) * t.width + x];
    }
  }
}

}  // namespace sepia
