// The display node: collects the last board's tiles into the final SBP of each frame and
// records when each frame completed.
#pragma once

#include <systemc>
#include <vector>

#include "frame_scene.h"
#include "interfaces.h"

namespace sepia {

struct DisplayFrame {
  int frame = 0;
  TileGrid grid;
  std::shared_ptr<const std::vector<int>> active_tiles;
  sc_core::sc_time tick;  // a frame is never complete before its own tick (an empty one is then)
};

class DisplayNode : public sc_core::sc_module {
 public:
  sc_core::sc_port<tile_inbox_if> in;  // the display's network endpoint

  DisplayNode(sc_core::sc_module_name name, std::vector<DisplayFrame> frames);

  const std::vector<ImageRgba8>& sbps() const { return sbps_; }
  const std::vector<sc_core::sc_time>& completion_times() const { return done_at_; }
  bool complete() const { return done_at_.size() == frames_.size(); }

 private:
  void run();

  std::vector<DisplayFrame> frames_;
  std::vector<ImageRgba8> sbps_;
  std::vector<sc_core::sc_time> done_at_;
};

}  // namespace sepia
