// The display node: collects the last board's tiles into final SBP frames and records
// when each frame completed.
#pragma once

#include <systemc>
#include <vector>

#include "tile.h"

namespace sepia {

class DisplayNode : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_in<TilePtr> net_in;

  DisplayNode(sc_core::sc_module_name name, int frames, TileGrid grid);

  const std::vector<ImageRgba8>& frames() const { return frames_; }
  const std::vector<sc_core::sc_time>& completion_times() const { return done_at_; }
  bool complete() const { return static_cast<int>(done_at_.size()) == static_cast<int>(frames_.size()); }
  uint64_t bad_tiles() const { return bad_tiles_; }

 private:
  void run();

  TileGrid grid_;
  std::vector<ImageRgba8> frames_;
  std::vector<int> tiles_seen_;
  std::vector<sc_core::sc_time> done_at_;
  uint64_t bad_tiles_ = 0;
};

}  // namespace sepia
