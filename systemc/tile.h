// The transactions that flow between hosts, boards, the network and the display.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

#include "golden_blend.h"
#include "golden_board.h"
#include "sepia_packet.h"

namespace sepia {

// One SBP tile of one frame (its geometry is the frame's TileGrid's).
//
// Pixels: premultiplied RGBA at the run's channel width W (--channel-bits: 8, 12 or 16),
// one 64-bit word a pixel, row-major, packed as the board's pixel bus (golden::pack):
// channel c (0 R, 1 G, 2 B, 3 A) at bits [W*c + W-1 : W*c], the bits above 4W zero. On the
// links a pixel is one packet payload word of 4W bits (golden/sepia_packet.h: 32, 48 or
// 64); the host DMAs it as a 32-bit word at W = 8, else as a 64-bit word (board_regs.h).
// A depth frame's pixel (FrameConfig::depth) is two such words, its colour then its depth
// word (golden::depth_words): payload_words.
struct Tile {
  int frame = 0;
  int tile_id = 0;
  std::vector<uint64_t> px;
  unsigned bits = 8;        // W
  std::vector<uint32_t> z;  // a depth frame: each pixel's depth (px.size() of them), else empty
  // The packet that carried it (golden/sepia_packet.h): its sender's node and sequence
  // number, stamped by Board::send; -1 before.
  int src = -1, seq = -1;
  // A marker, not a tile (frame abort): the tile will not come, because its transmitter
  // gave it up on the hop absent_from -> absent_to after absent_retries resends. A board
  // that takes one counts the tile as absent and passes the marker on; the display marks
  // the frame lost with that reason.
  bool absent = false;
  int absent_from = -1, absent_to = -1, absent_retries = 0;
};

// The tile's words as a packet's payload and the DMA carry them: px, or in a depth frame
// each pixel's colour and depth words in turn.
inline std::vector<uint64_t> payload_words(const Tile& t) {
  return t.z.empty() ? t.px : golden::depth_words(t.px, t.z);
}
// The inverse: a payload's words into t's pixels (and depths, in a depth frame).
inline void set_payload_words(Tile& t, const std::vector<uint64_t>& words, bool depth) {
  if (depth) {
    golden::split_depth_words(words, &t.px, &t.z);
  } else {
    t.px = words;
    t.z.clear();
  }
}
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
  // A depth frame (FrameScene::depth, op kDepth): two words a pixel (Tile::z), so the
  // board's TILE_WORDS is 2 x tile_size^2.
  bool depth = false;
};
using FrameConfigPtr = std::shared_ptr<const FrameConfig>;

// Bytes a tile occupies on the wire: the packet of golden/sepia_packet.h (header words,
// one word a pixel and in a depth frame one more for its depth, the CRC-32 trailer word),
// each word 4W bits.
inline uint64_t wire_bytes(const Tile& t) {
  return packet::word_bytes(t.bits) * (packet::kHeaderWords + t.px.size() + t.z.size() + 1);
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
