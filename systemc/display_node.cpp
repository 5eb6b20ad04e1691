#include "display_node.h"

namespace sepia {

DisplayNode::DisplayNode(sc_core::sc_module_name name, const sc_core::sc_time& frame_period)
    : sc_module(name),
      in("in"),
      frames("frames"),
      sink("sink"),
      health("health"),
      period_(frame_period) {
  SC_HAS_PROCESS(DisplayNode);
  SC_THREAD(run);
}

void DisplayNode::set_timeline(Timeline* t) {
  timeline_ = t;
  if (t) track_ = t->track(Timeline::kDisplay, "display (tick to last tile)");
}

void DisplayNode::run() {
  for (int f = 0; f < frames->frame_count(); ++f) {
    const sc_core::sc_time tick = period_ * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    const ClusterFramePtr cf = frames->frame(f);
    const TileGrid& grid = cf->scene.grid;
    ImageWide sbp(grid.width, grid.height, cf->scene.channel_bits, 0);
    // A depth frame's depths: kDepthFar (no surface) where no tile brings one.
    std::vector<uint32_t> zbuf(cf->scene.depth ? sbp.px.size() : 0, golden::kDepthFar);
    auto paste = [&](int id, const Tile& t) {
      paste_tile_pixels(sbp, grid, id, t.px);
      if (cf->scene.depth) paste_tile_depth(zbuf, grid, id, t.z);
    };
    // From the tick, or from the previous frame's end if later: a resource-bound run whose
    // frames queue up behind each other is slow, not stuck.
    const sc_core::sc_time from = f > 0 && last_done_ > tick ? last_done_ : tick;
    const sc_core::sc_time deadline = from + period_ * static_cast<double>(watchdog_periods_);
    std::vector<int> missing;
    bool timed_out = false;
    for (int id : *cf->active) {
      TilePtr t;
      if (watchdog_periods_ <= 0) {
        t = in->take(cf->scene.frame, id);
      } else {
        while (!(t = in->try_take(cf->scene.frame, id)) && sc_core::sc_time_stamp() < deadline) {
          wait(deadline - sc_core::sc_time_stamp(), in->arrival_event());
        }
      }
      if (t && t->absent) {
        // Frame abort: the tile will not come; the frame is lost, the others still shown.
        missing.push_back(id);
        if (!aborted_.count(f)) {
          // retries < 0: the cluster manager's marker for a board it declared dead.
          aborted_[f] = t->absent_retries < 0
                            ? "board " + std::to_string(t->absent_from) +
                                  " stopped answering: declared dead, its tiles will not come"
                            : "tile " + std::to_string(id) + " given up between " +
                                  std::to_string(t->absent_from) + " and " +
                                  std::to_string(t->absent_to) + " after " +
                                  std::to_string(t->absent_retries) + " retries";
        }
      } else if (t) {
        paste(id, *t);
      } else {
        missing.push_back(id);
        timed_out = true;
      }
    }
    if (timed_out && health.size() > 0) health->frame_timed_out(f);
    if (!missing.empty()) missing_tiles_[f] = static_cast<int>(missing.size());
    const sc_core::sc_time done = sc_core::sc_time_stamp();
    if (f == 0) first_done_ = done;
    last_done_ = done;
    // In sc_time, exact, then to ms: the difference of two doubles in seconds left noise in
    // the last digits (0.2686172339999987 for 0.268617234), so equal latencies differed.
    latency_ms_.push_back((done - tick).to_seconds() * 1e3);
    if (timeline_) timeline_->span(track_, "frame", tick, done, cf->scene.frame);
    // At 8 bits to_rgba8 is the words' low 32 bits. A frame the watchdog ended is marked
    // lost; above 8 bits it is shown and checked as its 8-bit rounding.
    if (!missing.empty()) {
      sink->frame_lost(*cf, to_rgba8(sbp), missing, done);
    } else if (cf->scene.depth) {
      sink->frame_done_depth(*cf, std::move(sbp), std::move(zbuf), done);
    } else if (sbp.bits == 8) {
      sink->frame_done(*cf, to_rgba8(sbp), done);
    } else {
      sink->frame_done_wide(*cf, std::move(sbp), done);
    }
  }
}

}  // namespace sepia
