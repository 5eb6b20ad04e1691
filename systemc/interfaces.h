// The interfaces at which the SystemC modules meet, bound with sc_port/sc_export so that
// elaboration sees (and checks) every connection:
//  - network_if: the network channel a board sends its packets through;
//  - tile_inbox_if: an endpoint's buffer of arrived tiles, which its receiver (a board's
//    network input, the display) takes from by (frame, tile id).
// Host to board is TLM-2.0 instead (a board's `host` target socket: board_regs.h).
#pragma once

#include <systemc>

#include "tile.h"

namespace sepia {

class network_if : public virtual sc_core::sc_interface {
 public:
  // Called from the sender's thread: returns when the packet has left the sender (the
  // link's flow control holds a sender whose route is busy).
  virtual void send(int src, int dst, TilePtr tile) = 0;
};

class tile_inbox_if : public virtual sc_core::sc_interface {
 public:
  // Blocks the calling thread until tile (frame, id) has arrived, then removes it; its
  // arrival time goes to *arrival if given (a taker that was busy may take it later).
  virtual TilePtr take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) = 0;
  // The tile if it has arrived (and removes it), else null; never blocks.
  virtual TilePtr try_take(int frame, int tile_id, sc_core::sc_time* arrival = nullptr) = 0;
  // Notified whenever a posted tile arrives.
  virtual const sc_core::sc_event& arrival_event() const = 0;
};

}  // namespace sepia
