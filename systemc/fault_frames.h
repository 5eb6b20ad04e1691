// The frames of a cluster with dead boards (--fail board:N@F, or declared dead during the
// run: declare_dead): from frame F on, board N's brick is left out (its base plane emptied,
// its node taken out of the pipeline), so the boards around it stream past it and the frame
// is degraded, naming the brick. Wraps the cluster's FrameSource; every other frame is
// passed through as it is.
#pragma once

#include <map>
#include <vector>

#include "fault_plan.h"
#include "frame_source.h"

namespace sepia {

class RemappedFrames final : public FrameSource {
 public:
  // takers: how many times each frame is asked for (every host and the display).
  RemappedFrames(FrameSource& inner, std::vector<Failure> failures, int takers);
  int frame_count() const override { return inner_.frame_count(); }
  int node_count() const override { return inner_.node_count(); }
  ClusterFramePtr frame(int f) override;
  // Board n is dead from the first frame no taker has asked for yet (every taker of a frame
  // must see the same pipeline), which is returned; already dead: its first dead frame.
  int declare_dead(int n);
  // A frame asked for lately (the last kRecent), as its takers got it; null if not.
  ClusterFramePtr recent(int f) const;
  const std::vector<Failure>& failures() const { return failures_; }

 private:
  struct Entry {
    ClusterFramePtr frame;
    int taken = 0;
  };
  FrameSource& inner_;
  std::vector<Failure> failures_;
  int takers_;
  std::map<int, Entry> cache_;
  int asked_ = -1;  // the highest frame asked for
  static constexpr size_t kRecent = 16;
  void remember(int f, const ClusterFramePtr& cf);
  std::map<int, ClusterFramePtr> recent_;
};

}  // namespace sepia
