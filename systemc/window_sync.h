// Conservative synchronisation of a network replicated on every rank (mpirun): each rank
// simulates its own boards and hosts (rank_exchange.h: owner_of) with its own SystemC
// kernel, and holds the whole Network, which books every link of a path at once.
//
// Time goes in windows [S, S + L). L, the lookahead, is the smallest time from a send to
// anything it changes: its sender's release (the packet has left) or, later, its delivery
// and its answer (Network::lookahead: the smallest packet's serialisation). Every packet
// is one of a frame's active tiles, sent once a host has configured its board for the
// frame, at the frame's tick or later. So a window starting at S is as long as the
// smallest active tile of every frame whose tick is at or before its end (bound_by):
// each rank reads those frames from its frame source as its hosts do, and every rank has
// the same frames' tiles, so every rank sizes every window alike. Without a frame source,
// the smallest packet's (min_tile_pixels). Within a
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

#include "frame_source.h"
#include "network.h"
#include "rank_exchange.h"

namespace sepia {

// The fewest pixels of a frame's active tiles (0: it has none).
int smallest_active_tile(const ClusterFrame& cf);

class WindowSync : public sc_core::sc_module {
 public:
  // min_tile_pixels: no packet of the run is smaller than a tile of that many pixels.
  WindowSync(sc_core::sc_module_name name, Network& net, int boards, RankExchange& ranks,
             int min_tile_pixels = 1);
  // Windows sized by the frames' tiles (above): frame f ticks at f * period. The window
  // takes each frame once from `frames` (one more taker of it on this rank).
  void bound_by(FrameSource& frames, const sc_core::sc_time& period);
  // The lookahead so far: the smallest a window has had.
  const sc_core::sc_time& lookahead() const { return lookahead_; }

  bool owns(int endpoint) const;
  // From a sender's thread: returns when its packet has left, with its booking (its answer,
  // or what the sender must still wait for: Network::Resolved::rtl_nack).
  Network::Resolved transfer(TransferRequest q);
  // A frame-abort marker to an endpoint of another rank.
  void absent(int src, int dst, TilePtr marker);
  uint64_t windows() const { return windows_; }  // synchronisations so far
  // What the windows' exchanges cost this rank: MPI collectives, the bytes it put into
  // them, and the wall time in them (waiting for the other ranks included) and in the rest
  // of the window's end (recording, decoding and booking every rank's sends).
  struct Cost {
    uint64_t collectives = 0, bytes_sent = 0;
    double collective_seconds = 0, booking_seconds = 0;
  };
  const Cost& cost() const { return cost_; }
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
  // The length of the window that starts at `start` (bound_by's frames read up to its end).
  sc_core::sc_time length_from(const sc_core::sc_time& start);

  Network& net_;
  int boards_;
  RankExchange& ranks_;
  sc_core::sc_time lookahead_;
  FrameSource* frames_ = nullptr;
  sc_core::sc_time period_;
  int frames_read_ = 0;  // frames 0 .. frames_read_ - 1 are in lookahead_
  std::vector<std::shared_ptr<Local>> pending_;
  std::vector<Absent> absent_;
  uint64_t windows_ = 0, remote_absent_ = 0;
  Cost cost_;
};

}  // namespace sepia
