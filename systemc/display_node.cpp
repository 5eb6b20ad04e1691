#include "display_node.h"

namespace sepia {

DisplayNode::DisplayNode(sc_core::sc_module_name name, int frames, TileGrid grid)
    : sc_module(name),
      net_in("net_in"),
      grid_(grid),
      frames_(static_cast<size_t>(frames), ImageRgba8(grid.width, grid.height)),
      tiles_seen_(static_cast<size_t>(frames), 0) {
  SC_HAS_PROCESS(DisplayNode);
  SC_THREAD(run);
}

void DisplayNode::run() {
  for (;;) {
    const TilePtr t = net_in.read();
    if (t->frame < 0 || t->frame >= static_cast<int>(frames_.size()) || t->tile_id < 0 ||
        t->tile_id >= grid_.count()) {
      ++bad_tiles_;
      continue;
    }
    paste_tile(frames_[static_cast<size_t>(t->frame)], *t);
    if (++tiles_seen_[static_cast<size_t>(t->frame)] == grid_.count()) {
      done_at_.push_back(sc_core::sc_time_stamp());
    }
  }
}

}  // namespace sepia
