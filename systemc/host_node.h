// A rendering PC: at each frame tick it sends its local SBP, tile by tile, to its board.
//
// In this skeleton the frame is a precomputed layer; the same module also serves as the
// chain head's network source (a fully transparent frame).
#pragma once

#include <systemc>
#include <vector>

#include "tile.h"

namespace sepia {

class HostNode : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_out<TilePtr> local_out;

  // frames[f] is sent at f * frame_period.
  HostNode(sc_core::sc_module_name name, std::vector<ImageRgba8> frames, TileGrid grid,
           sc_core::sc_time frame_period);

 private:
  void run();

  std::vector<ImageRgba8> frames_;
  TileGrid grid_;
  sc_core::sc_time frame_period_;
};

}  // namespace sepia
