// A Sepia-2 board: the per-frame tile protocol shared by every fidelity level.
//
// Per frame the host driver writes the board's CSRs (a FrameConfig), then DMAs the local
// tiles it has. For each tile of the frame's active list, in order, the board takes the
// network tile (none at the head of the stream), pairs it with the local tile of the same
// frame and tile id if the host has one, blends them (local in front or behind), passes
// the network tile through if not, and sends the result to the next hop. How a tile is
// blended, and how long it takes, is the fidelity level's: BoardModel (golden pixels,
// modeled cycles) or BoardRtl (the Verilated core, clocked in batches).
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
  uint64_t quantum_cycles = 256;         // rtl only: cycles between synchronisations
};

class Board : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_in<FrameConfigPtr> csr_in;

  Board(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing);

  TileMailbox& local_inbox() { return local_; }
  int id() const { return id_; }
  virtual const char* fidelity() const = 0;
  uint64_t cycles() const { return cycles_; }
  uint64_t tiles_blended() const { return blended_; }
  uint64_t tiles_passed() const { return passed_; }

 protected:
  // Blends n pixels: out = front over back. Advances simulated time by the cycles spent
  // and adds them to cycles_.
  virtual void blend(const uint32_t* front, const uint32_t* back, uint32_t* out, size_t n) = 0;
  // Called when the host's CSR writes for a frame take effect.
  virtual void on_frame(int frame) { (void)frame; }

  BoardTiming timing_;
  uint64_t cycles_ = 0;

 private:
  void run();

  int id_;
  Network& net_;
  TileMailbox local_;
  uint64_t blended_ = 0, passed_ = 0;
};

// Golden pixels; cycles as the RTL takes them stall-free (n + pipeline latency a tile).
class BoardModel final : public Board {
 public:
  using Board::Board;
  const char* fidelity() const override { return "model"; }

 protected:
  void blend(const uint32_t* front, const uint32_t* back, uint32_t* out, size_t n) override;
};

}  // namespace sepia
