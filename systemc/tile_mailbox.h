// A receiver's buffer of tiles in flight: tiles are posted with the simulated time at
// which they arrive, and taken by (frame, tile id) in whatever order the receiver needs
// them. This is how a board pairs the network tile with the local tile of the same frame
// and tile id, whichever comes first.
#pragma once

#include <map>
#include <systemc>
#include <utility>

#include "tile.h"

namespace sepia {

class TileMailbox : public sc_core::sc_module {
 public:
  explicit TileMailbox(sc_core::sc_module_name name);

  // The tile becomes visible at `arrival` (>= now).
  void post(TilePtr tile, const sc_core::sc_time& arrival);
  // Blocks the calling thread until tile (frame, id) has arrived, then removes it; its
  // arrival time goes to *arrival if given (a taker that was busy may take it later).
  TilePtr take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr);
  // The tile if it has arrived (and removes it), else null; never blocks.
  TilePtr try_take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr);
  // Notified whenever a posted tile arrives.
  const sc_core::sc_event& arrival_event() const { return arrived_.default_event(); }

 private:
  using Key = std::pair<int, int>;
  struct Entry {
    TilePtr tile;
    sc_core::sc_time arrival;
  };
  std::map<Key, Entry> pending_;
  sc_core::sc_event_queue arrived_;
};

}  // namespace sepia
