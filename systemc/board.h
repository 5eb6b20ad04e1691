// A Sepia-2 board: the per-frame tile protocol shared by every fidelity level.
//
// Per frame the host driver writes the board's CSRs (a FrameConfig), then DMAs the local
// tiles it has. The board merges the two ascending streams of tiles: a network tile and
// the local tile of the same frame and id are blended (local in front or behind), a tile
// only one stream has passes through, and each result goes to the next hop. How that
// happens, and how long it takes, is the fidelity level's: BoardModel (the merge below,
// golden pixels, modeled cycles) or BoardRtl (the Verilated board top, clocked in
// batches).
#pragma once

#include <systemc>
#include <vector>

#include "network.h"
#include "tile.h"
#include "tile_mailbox.h"

namespace sepia {

struct BoardTiming {
  sc_core::sc_time clock_period = sc_core::sc_time(15152, sc_core::SC_PS);  // 66 MHz
  uint64_t pipeline_latency_cycles = 10;  // sepia_blend_core at 8 bits: width + 2 stages
  uint64_t packet_overhead_cycles = packet::kHeaderWords + 1;  // the header and CRC trailer
  uint64_t quantum_cycles = 256;          // rtl only: cycles between synchronisations
};

class Board : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_in<FrameConfigPtr> csr_in;

  Board(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing);

  TileMailbox& local_inbox() { return local_; }
  int id() const { return id_; }
  virtual const char* fidelity() const = 0;
  uint64_t cycles() const { return cycles_; }
  // AXI-Stream and credit rules the RTL broke (always 0 for the model).
  virtual uint64_t handshake_violations() const { return 0; }

 protected:
  // One frame, from the CSR writes to the last tile sent.
  virtual void run_frame(const FrameConfig& cfg) = 0;
  TilePtr take_net(int frame, int id) { return net_.inbox(id_).take(frame, id); }
  TilePtr take_local(int frame, int id) { return local_.take(frame, id); }
  TilePtr take_local_if_arrived(int frame, int id) { return local_.try_take(frame, id); }
  // Queues a tile for the next hop, to leave no earlier than `ready` (when the board has
  // finished transmitting it); blocks while kTxCredits tiles wait behind the one being
  // sent (kTxCredits + 1 not yet on the wire: the board's output credits).
  void send(const FrameConfig& cfg, TilePtr t,
            const sc_core::sc_time& ready = sc_core::SC_ZERO_TIME) {
    tx_.write({cfg.next_hop, std::move(t), ready});
  }
  static constexpr int kTxCredits = 2;
  TileMailbox& net_inbox() { return net_.inbox(id_); }

  BoardTiming timing_;
  uint64_t cycles_ = 0;

 private:
  void run();
  void transmit();

  struct Outgoing {
    int dst = 0;
    TilePtr tile;
    sc_core::sc_time ready;
  };
  friend std::ostream& operator<<(std::ostream& os, const Outgoing& o) { return os << o.tile; }

  int id_;
  Network& net_;
  TileMailbox local_;
  sc_core::sc_fifo<Outgoing> tx_;
};

// The merge with golden pixels, timed as the board top streams it, in three store-and-
// forward stages that overlap from tile to tile: receive (a full tile framed as a packet,
// one word a clock; the CRC is checked before any pixel is used), blend (a pixel a clock
// plus the core's latency, into the transmit buffer), transmit (one word a clock). The RTL's own
// timing is measured against this (tests/test_sc_end_to_end.cpp bounds the difference).
class BoardModel final : public Board {
 public:
  using Board::Board;
  const char* fidelity() const override { return "model"; }

 protected:
  void run_frame(const FrameConfig& cfg) override;

 private:
  sc_core::sc_time rx_free_, blend_free_, tx_free_;  // when each stage can take a tile
};

}  // namespace sepia
