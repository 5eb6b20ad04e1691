// The Sepia-2 board at rtl fidelity: the Verilated blend core, clocked in batches.
//
// For each tile it takes the stream tile from the network and the local tile from its
// host, blends them in the RTL (local in front or behind, per the frame's visibility
// order) and sends the result on. The core is clocked by a plain C++ loop for `quantum`
// cycles at a time, and the SystemC clock advances by that many periods between batches
// (temporal decoupling): one synchronisation per quantum, not one event per cycle.
#pragma once

#include <systemc>

#include "blend_rtl.h"
#include "tile.h"

namespace sepia {

struct BoardConfig {
  bool local_front = false;            // local tile in front of the network stream
  sc_core::sc_time clock_period = sc_core::sc_time(15152, sc_core::SC_PS);  // 66 MHz
  uint64_t quantum_cycles = 256;
  uint64_t tile_cycle_limit = 1u << 24;  // a tile that takes longer is a hang
};

class BoardRtl : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_in<TilePtr> net_in;
  sc_core::sc_fifo_in<TilePtr> local_in;
  sc_core::sc_fifo_out<TilePtr> net_out;

  BoardRtl(sc_core::sc_module_name name, const BoardConfig& cfg);

  uint64_t cycles() const { return driver_->cycles(); }
  uint64_t tiles_blended() const { return tiles_; }
  uint64_t handshake_violations() const { return driver_->handshake_violations(); }

 private:
  void run();

  BoardConfig cfg_;
  std::unique_ptr<BlendRtl> driver_;
  uint64_t tiles_ = 0;
};

}  // namespace sepia
