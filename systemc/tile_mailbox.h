// A receiver's buffer of tiles in flight, a channel: tiles are posted with the simulated
// time at which they arrive, and taken (tile_inbox_if) by (frame, tile id) in whatever
// order the receiver needs them. This is how a board pairs the network tile with the local
// tile of the same frame and tile id, whichever comes first.
#pragma once

#include <map>
#include <systemc>
#include <utility>

#include "interfaces.h"
#include "tile.h"

namespace sepia {

class TileMailbox : public sc_core::sc_module, public tile_inbox_if {
 public:
  explicit TileMailbox(sc_core::sc_module_name name);

  // The tile becomes visible at `arrival` (>= now). Called by the mailbox's owner (the
  // network, a board's DMA port), not through the interface.
  void post(TilePtr tile, const sc_core::sc_time& arrival);
  // Notifies arrival_event at `at` with nothing posted: a packet that is not a tile (a
  // damaged one, network.h) wakes the receiver as a tile would.
  void wake_at(const sc_core::sc_time& at);
  TilePtr take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) override;
  TilePtr try_take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) override;
  const sc_core::sc_event& arrival_event() const override { return arrived_.default_event(); }
  size_t pending() const { return pending_.size(); }  // posted and not yet taken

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
