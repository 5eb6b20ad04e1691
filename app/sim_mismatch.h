// Where a wrong frame first went wrong. Every board's sent tiles reach the locator through
// the boards' tap (tile_tap.h); it holds a frame's tiles (shared, not copied) only until
// the display has checked that frame. When the frame differs from golden, each stage's
// output, in pipeline order, is held against the golden output of that stage (the golden
// composition of the nodes up to it, tile by tile): the first board whose output differs
// is the one that made the error, since its input (the stage before's output) was right.
#pragma once

#include <cstdint>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "frame_source.h"
#include "golden_sbp.h"
#include "tile_tap.h"

namespace sepia {

struct Mismatch {
  int frame = 0;
  int board = -1;  // the first board whose output differs; -1: every board's was right
  int stage = -1;  // its place in the frame's pipeline (0: the head)
  int stages = 0;
  int tile = 0;
  int x = 0, y = 0;       // the pixel, in SBP coordinates
  int pixel_index = 0;    // the pixel, row-major in the tile
  unsigned bits = 8;      // the frame's channel width
  uint64_t expected = 0;  // premultiplied RGBA at `bits`, packed as golden::pack
  uint64_t actual = 0;
  bool depth = false;  // a depth frame: the depths below are the pixel's too
  uint32_t expected_depth = 0, actual_depth = 0;
  uint64_t cycle = 0;  // the board's clock cycle at which the tile left it (tile_tap.h)
  uint64_t time_ps = 0;
};

// {frame, board, stage, tile, pixel: [x, y], pixel_index, channel_bits, expected, actual,
// (depth frames: expected_depth, actual_depth), cycle, time_ns, time_ps} or null; board (and stage,
// cycle, time) null when every board was right and the display's SBP was not.
nlohmann::json to_json(const std::optional<Mismatch>& m);
// One line: the board, tile, pixel, both values and the cycle.
std::string describe(const Mismatch& m);

class MismatchLocator final : public tile_tap_if {
 public:
  void tile_sent(int board, const TilePtr& tile, const TileLeft& left) override;
  // Frame cf, whose SBP (as the display assembled it) differs from golden: the first
  // divergence, at the frame's operator (cf.plan.op) and channel width (the SBP's). In a
  // depth frame (cf.scene.depth) a pixel is its colour and its depth: `depth` and
  // `golden_depth` are the SBP's. Call before forget(frame).
  Mismatch locate(const ClusterFrame& cf, const ImageWide& sbp, const ImageWide& golden,
                  const std::vector<uint32_t>& depth = {},
                  const std::vector<uint32_t>& golden_depth = {}) const;
  void forget(int frame);  // the display has checked it
  size_t held_tiles() const;

 private:
  struct Sent {
    int board;
    TilePtr tile;
    TileLeft left;
  };
  mutable std::mutex mu_;  // boards may send from more than one thread
  // In the order sent: appending costs no allocation once a frame's worth is reserved,
  // and forget() drops a frame's tiles in one pass over the few frames in flight.
  std::vector<Sent> sent_;
};

}  // namespace sepia
