// The display node: collects the last board's tiles into the final SBP of each frame,
// hands it to the sink as the frame completes (nothing is kept), and records when each
// frame completed.
#pragma once

#include <systemc>
#include <vector>

#include "frame_source.h"
#include "interfaces.h"

namespace sepia {

class DisplayNode : public sc_core::sc_module {
 public:
  sc_core::sc_port<tile_inbox_if> in;  // the display's network endpoint
  sc_core::sc_port<FrameSource> frames;
  sc_core::sc_port<FrameSink> sink;

  // A frame is never complete before its own tick, f x frame_period (an empty one is then).
  DisplayNode(sc_core::sc_module_name name, const sc_core::sc_time& frame_period);

  const std::vector<sc_core::sc_time>& completion_times() const { return done_at_; }
  bool complete() const { return static_cast<int>(done_at_.size()) == frames->frame_count(); }

 private:
  void run();

  sc_core::sc_time period_;
  std::vector<sc_core::sc_time> done_at_;
};

}  // namespace sepia
