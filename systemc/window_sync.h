// Conservative synchronisation of a network replicated on every rank (mpirun): each rank
// simulates its own boards and hosts (rank_exchange.h: owner_of) with its own SystemC
// kernel, and holds the whole Network, which books every link of a path at once.
//
// Time goes in windows [S, S + L). L, the lookahead, is the smallest time from a send to
// anything it changes: its sender's release (the packet has left) or, later, its delivery
// and its answer (Network::lookahead: the smallest packet's serialisation). Every packet
// is a tile of some frame's grid, so the smallest is the smallest tile of every frame the
// run may send (smallest_tile_pixels, over the run's frames; 1 pixel if unknown). Within a
// window each sender's transfer() is recorded, not booked; at the window's end the ranks
// exchange their records (one allgather) and every rank books all of them in one order,
// (time, sender, the sender's call order), so every replica books the links, draws the
// faults and counts the deliveries alike; then each rank schedules what reaches its own
// endpoints (all at or after the window's end, because of L) and releases its senders.
// Idle time is skipped (YAWNS): a window starts at the earliest pending activity of any
// rank, which each rank sends with its records (one allgather a window), so empty windows
// are never stepped through.
//
// Results equal the unwindowed run's when that run books same-time sends in the same
// order (tests hold a one-rank windowed run, LocalExchange, against it). One exception,
// said in the README: a frame-abort marker (tile_absent, "out of band, at once") to a board
// on another rank reaches it at the window's end, up to L late.
#pragma once

#include <memory>
#include <systemc>
#include <vector>

#include "golden_sbp.h"
#include "network.h"
#include "rank_exchange.h"

namespace sepia {

// A grid's fewest pixels in a tile: its last (bottom-right) tile's, the narrowest column's
// and the shortest row's.
int smallest_tile_pixels(const TileGrid& grid);

class WindowSync : public sc_core::sc_module {
 public:
  // min_tile_pixels: no packet of the run is smaller than a tile of that many pixels.
  WindowSync(sc_core::sc_module_name name, Network& net, int boards, RankExchange& ranks,
             int min_tile_pixels = 1);
  const sc_core::sc_time& lookahead() const { return lookahead_; }

  bool owns(int endpoint) const;
  // From a sender's thread: returns when its packet has left, with its booking (its answer,
  // or what the sender must still wait for: Network::Resolved::rtl_nack).
  Network::Resolved transfer(TransferRequest q);
  // A frame-abort marker to an endpoint of another rank.
  void absent(int src, int dst, TilePtr marker);
  uint64_t windows() const { return windows_; }  // synchronisations so far
  // Markers that crossed ranks (each reached its board up to L late: see above).
  uint64_t remote_absent() const { return remote_absent_; }

 private:
  struct Local {
    TransferRequest q;
    sc_core::sc_event done;
    Network::Resolved resolved;
  };
  struct Absent {
    sc_core::sc_time at;
    int src, dst;
    TilePtr marker;
  };
  void run();
  // Books the window ending at `end`; returns when the next starts (in sc_time values;
  // all ones: never).
  uint64_t exchange(const sc_core::sc_time& end);

  Network& net_;
  int boards_;
  RankExchange& ranks_;
  sc_core::sc_time lookahead_;
  std::vector<std::shared_ptr<Local>> pending_;
  std::vector<Absent> absent_;
  uint64_t windows_ = 0, remote_absent_ = 0;
};

}  // namespace sepia
