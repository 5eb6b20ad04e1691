#include "display_node.h"

namespace sepia {

DisplayNode::DisplayNode(sc_core::sc_module_name name, std::vector<DisplayFrame> frames)
    : sc_module(name), in("in"), frames_(std::move(frames)) {
  SC_HAS_PROCESS(DisplayNode);
  SC_THREAD(run);
}

void DisplayNode::run() {
  for (const DisplayFrame& f : frames_) {
    if (sc_core::sc_time_stamp() < f.tick) wait(f.tick - sc_core::sc_time_stamp());
    ImageRgba8 sbp(f.grid.width, f.grid.height, 0);
    for (int id : *f.active_tiles) {
      const TilePtr t = in->take(f.frame, id);
      paste_tile_pixels(sbp, f.grid, id, t->px);
    }
    sbps_.push_back(std::move(sbp));
    done_at_.push_back(sc_core::sc_time_stamp());
  }
}

}  // namespace sepia
