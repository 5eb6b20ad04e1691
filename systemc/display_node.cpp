#include "display_node.h"

#include <algorithm>

namespace sepia {

DisplayNode::DisplayNode(sc_core::sc_module_name name, const sc_core::sc_time& frame_period)
    : sc_module(name), in("in"), frames("frames"), sink("sink"), period_(frame_period) {
  SC_HAS_PROCESS(DisplayNode);
  SC_THREAD(run);
}

void DisplayNode::set_timeline(Timeline* t) {
  timeline_ = t;
  if (t) track_ = t->track(Timeline::kDisplay, "display (tick to last tile)");
}

void DisplayNode::run() {
  latency_ms_.reserve(static_cast<size_t>(frames->frame_count()));
  for (int f = 0; f < frames->frame_count(); ++f) {
    const sc_core::sc_time tick = period_ * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    const ClusterFramePtr cf = frames->frame(f);
    const TileGrid& grid = cf->scene.grid;
    ImageWide sbp(grid.width, grid.height, cf->scene.channel_bits, 0);
    for (int id : *cf->active) {
      const TilePtr t = in->take(cf->scene.frame, id);
      paste_tile_pixels(sbp, grid, id, t->px);
    }
    const sc_core::sc_time done = sc_core::sc_time_stamp();
    if (f == 0) first_done_ = done;
    last_done_ = done;
    latency_ms_.push_back((done.to_seconds() - period_.to_seconds() * f) * 1e3);
    if (timeline_) timeline_->span(track_, "frame", tick, done, cf->scene.frame);
    if (sbp.bits == 8) {
      ImageRgba8 sbp8(grid.width, grid.height);
      std::copy(sbp.px.begin(), sbp.px.end(), sbp8.px.begin());  // the low 32 bits: RGBA8
      sink->frame_done(*cf, std::move(sbp8), done);
    } else {
      sink->frame_done_wide(*cf, std::move(sbp), done);
    }
  }
}

}  // namespace sepia
