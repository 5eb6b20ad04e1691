// A tap on the tiles the boards send: each tile as it leaves a board, with when it left.
// Bound (optionally) to every board's `tap` port; sepia-sim's display keeps a frame's
// tiles until it has checked that frame, and on a mismatch holds each board's output
// against the golden output of that board's stage (app/sim_mismatch.h).
#pragma once

#include <cstdint>
#include <systemc>

#include "tile.h"

namespace sepia {

// When a tile left its board: the board's own clock cycle count (rtl: the cycle whose
// rising edge took the packet's last word; model: its board clock, which stops while the
// next hop is full) and that moment in SystemC time (an rtl board's trace shows that
// edge at this time).
struct TileLeft {
  uint64_t cycle = 0;
  sc_core::sc_time time;
};

class tile_tap_if : public virtual sc_core::sc_interface {
 public:
  // Called in the board's SystemC process; must not wait. The tile is shared, not copied.
  virtual void tile_sent(int board, const TilePtr& tile, const TileLeft& left) = 0;
};

}  // namespace sepia
