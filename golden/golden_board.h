// The golden model of one Sepia-2 board's frame (rtl/sepia_board_top.v, fidelity level
// "golden"): given the frame's configuration, the tiles that arrive intact from the network
// (in arrival order) and the local tiles from the host (in DMA order), the tiles the board
// sends on, in order, with the operator applied. No time. The RTL and every other level
// must give the same tiles bit for bit.
//
// The rules (rtl/sepia_tile_align.v): both streams are in ascending tile id order; equal
// ids blend (src = local if local_front, else the network tile); the smaller id, or the
// only unfinished stream's tile, passes through alone. A stream is finished after its
// configured tile count. Dropped and counted, never paired: network tiles of an older frame
// (stale); network tiles of this frame whose id is out of range, not above the last one
// taken, or beyond the count; local tiles out of range or not above the last one taken.
// A network tile of a later frame ends this frame's network stream (the board waits).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "golden_blend.h"

namespace sepia::golden {

struct BoardFrameConfig {
  BlendOp op = BlendOp::kOver;
  bool local_front = false;  // local tile is src (in front for over)
  uint8_t node = 0;          // this board's id (packets must be addressed to it)
  uint8_t next_hop = 0;      // destination of the packets it sends
  uint32_t frame = 0;
  uint16_t tile_words = 0;  // words a tile: its pixels, twice that in a depth frame
  // A depth frame (FrameScene::depth, op kDepth): each pixel is two words, its colour and
  // its depth word (depth_words), and a blend takes them in pairs (blend_depth); a tile
  // passed through keeps its words, depth included.
  bool depth = false;
  uint16_t tile_ids = 0;     // ids 0 .. tile_ids-1
  uint16_t net_tiles = 0;    // network tiles expected this frame
  uint16_t local_tiles = 0;  // local tiles expected this frame
};

struct BoardTile {
  uint32_t frame = 0;
  uint16_t tile = 0;
  std::vector<uint64_t> px;
  friend bool operator==(const BoardTile& a, const BoardTile& b) {
    return a.frame == b.frame && a.tile == b.tile && a.px == b.px;
  }
};

struct BoardCounts {
  uint64_t blended = 0, pass_net = 0, pass_local = 0, stale = 0, net_bad = 0, local_bad = 0;
  friend bool operator==(const BoardCounts& a, const BoardCounts& b) {
    return a.blended == b.blended && a.pass_net == b.pass_net && a.pass_local == b.pass_local &&
           a.stale == b.stale && a.net_bad == b.net_bad && a.local_bad == b.local_bad;
  }
};

struct BoardResult {
  std::vector<BoardTile> out;  // frame = the configured frame
  BoardCounts counts;
  bool done = false;  // both streams finished (the board's STATUS.frame_done)
};

// A depth frame's tile as words: colour, depth word, colour, depth word ... (px.size() ==
// z.size()), and back (an odd count of words: std::invalid_argument).
std::vector<uint64_t> depth_words(const std::vector<uint64_t>& px, const std::vector<uint32_t>& z);
void split_depth_words(const std::vector<uint64_t>& words, std::vector<uint64_t>* px,
                       std::vector<uint32_t>* z);

BoardResult board_frame(const BoardFrameConfig& cfg, const std::vector<BoardTile>& net,
                        const std::vector<BoardTile>& local, unsigned width);

}  // namespace sepia::golden
