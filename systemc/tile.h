// The transactions that flow between hosts, boards, the network and the display.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include "golden_blend.h"
#include "sepia_packet.h"

namespace sepia {

// One SBP tile of one frame (its geometry is the frame's TileGrid's).
//
// Pixels: premultiplied RGBA at the run's channel width W (--channel-bits: 8, 12 or 16),
// one 64-bit word a pixel, row-major, packed as the board's pixel bus (golden::pack):
// channel c (0 R, 1 G, 2 B, 3 A) at bits [W*c + W-1 : W*c], the bits above 4W zero. On the
// links a pixel is one packet payload word of 4W bits (golden/sepia_packet.h: 32, 48 or
// 64); the host DMAs it as a 32-bit word at W = 8, else as a 64-bit word (board_regs.h).
struct Tile {
  int frame = 0;
  int tile_id = 0;
  std::vector<uint64_t> px;
  unsigned bits = 8;  // W
  // The packet that carried it (golden/sepia_packet.h): its sender's node and sequence
  // number, stamped by Board::send; -1 before.
  int src = -1, seq = -1;
};
using TilePtr = std::shared_ptr<const Tile>;

// What the host driver writes into a board's CSRs for one frame. The SBP stream carries,
// in ascending tile id order, the tiles the boards before this one touch; the board
// blends a local tile into the network tile of the same id, passes the others through,
// and inserts its own tiles the stream did not carry, in order.
struct FrameConfig {
  int frame = 0;
  std::vector<int> net_tiles;    // ascending: the tiles the network brings (none at the head)
  std::vector<int> local_tiles;  // ascending: the tiles the host DMAs
  std::shared_ptr<const std::vector<int>> tile_pixels;  // by tile id: pixels in the tile
  int tile_size = 32;                                   // edge of a full tile
  bool local_front = false;                             // local tile in front of the stream
  golden::BlendOp op = golden::BlendOp::kOver;          // op(src, dst), src the one in front
  int next_hop = 0;                                     // network node the result goes to
  int node = 0;                                         // the board this config is for
};
using FrameConfigPtr = std::shared_ptr<const FrameConfig>;

// Bytes a tile occupies on the wire: the packet of golden/sepia_packet.h (header words,
// one word a pixel, the CRC-32 trailer word), each word 4W bits.
inline uint64_t wire_bytes(const Tile& t) {
  return packet::word_bytes(t.bits) * (packet::kHeaderWords + t.px.size() + 1);
}

}  // namespace sepia

// sc_fifo<T> prints its contents through operator<<.
inline std::ostream& operator<<(std::ostream& os, const sepia::TilePtr& t) {
  if (!t) return os << "tile(null)";
  return os << "tile(frame " << t->frame << ", id " << t->tile_id << ")";
}
inline std::ostream& operator<<(std::ostream& os, const sepia::FrameConfigPtr& c) {
  if (!c) return os << "frame_config(null)";
  return os << "frame_config(frame " << c->frame << ")";
}
