// The transaction that flows between hosts, boards and the display: one SBP tile.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include "image.h"

namespace sepia {

struct Tile {
  int frame = 0;
  int tile_id = 0;
  int x0 = 0, y0 = 0, width = 0, height = 0;  // in SBP pixels
  std::vector<uint32_t> px;                   // premultiplied RGBA8, row-major
};
using TilePtr = std::shared_ptr<const Tile>;

// The tiling of a width x height SBP into tile_size squares (clipped at the edges), in
// row-major tile order.
struct TileGrid {
  int width = 0, height = 0, tile_size = 32;
  int cols() const { return (width + tile_size - 1) / tile_size; }
  int rows() const { return (height + tile_size - 1) / tile_size; }
  int count() const { return cols() * rows(); }
};

TilePtr cut_tile(const ImageRgba8& img, const TileGrid& grid, int frame, int tile_id);
void paste_tile(ImageRgba8& img, const Tile& t);

}  // namespace sepia

// sc_fifo<T> prints its contents through operator<<.
inline std::ostream& operator<<(std::ostream& os, const sepia::TilePtr& t) {
  if (!t) return os << "tile(null)";
  return os << "tile(frame " << t->frame << ", id " << t->tile_id << ")";
}
