#include "host_node.h"

namespace sepia {

HostNode::HostNode(sc_core::sc_module_name name, std::vector<ImageRgba8> frames, TileGrid grid,
                   sc_core::sc_time frame_period)
    : sc_module(name),
      local_out("local_out"),
      frames_(std::move(frames)),
      grid_(grid),
      frame_period_(frame_period) {
  SC_HAS_PROCESS(HostNode);
  SC_THREAD(run);
}

void HostNode::run() {
  for (size_t f = 0; f < frames_.size(); ++f) {
    const sc_core::sc_time tick = frame_period_ * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    for (int t = 0; t < grid_.count(); ++t) {
      local_out.write(cut_tile(frames_[f], grid_, static_cast<int>(f), t));
    }
  }
}

}  // namespace sepia
