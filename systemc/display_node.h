// The display node: collects the last board's tiles into the final SBP of each frame,
// hands it to the sink as the frame completes (nothing is kept), and records when each
// frame completed.
#pragma once

#include <map>
#include <string>
#include <systemc>
#include <vector>

#include "frame_log.h"
#include "frame_source.h"
#include "interfaces.h"
#include "timeline.h"

namespace sepia {

class DisplayNode : public sc_core::sc_module {
 public:
  sc_core::sc_port<tile_inbox_if> in;  // the display's network endpoint
  sc_core::sc_port<FrameSource> frames;
  sc_core::sc_port<FrameSink> sink;
  // The cluster manager, told of each frame the watchdog ended; unbound: no one is.
  sc_core::sc_port<board_health_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> health;

  // A frame is never complete before its own tick, f x frame_period (an empty one is then).
  DisplayNode(sc_core::sc_module_name name, const sc_core::sc_time& frame_period);

  int completed() const { return static_cast<int>(latency_ms_.size()); }
  bool complete() const { return completed() == frames->frame_count(); }
  // Per frame: its tick to its last tile here, in ms (8 bytes a frame: all a run keeps).
  FrameLog<double>& latency_ms() { return latency_ms_; }
  // When the first and the last completed frame completed.
  const sc_core::sc_time& first_done() const { return first_done_; }
  const sc_core::sc_time& last_done() const { return last_done_; }
  // Record each frame, its tick to its last tile here (--timeline); null: none.
  void set_timeline(Timeline* t);
  // The watchdog: frame f's deadline is `periods` frame periods after its tick, or after
  // frame f-1 ended if that is later. A frame whose
  // tiles have not all arrived by then is ended there, lost (its missing tiles stay
  // transparent): no fault can hang the display. 0: no deadline.
  void set_watchdog(int periods) { watchdog_periods_ = periods; }
  // The frames the watchdog ended, and how many active tiles each was missing.
  const std::map<int, int>& missing_tiles() const { return missing_tiles_; }
  // Frames aborted (a tile given up on the way), by frame: why, for the first such tile.
  const std::map<int, std::string>& aborted() const { return aborted_; }

 private:
  void run();

  sc_core::sc_time period_;
  FrameLog<double> latency_ms_;
  sc_core::sc_time first_done_, last_done_;
  Timeline* timeline_ = nullptr;
  int track_ = 0;
  int watchdog_periods_ = 4;
  std::map<int, int> missing_tiles_;
  std::map<int, std::string> aborted_;
};

}  // namespace sepia
