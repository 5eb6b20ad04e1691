// The frames of a cluster with dead boards (--fail board:N@F): from frame F on, board N's
// brick is left out (its base plane emptied, its node taken out of the pipeline), so the
// boards around it stream past it and the frame is degraded, naming the brick. Wraps the
// cluster's FrameSource; every other frame is passed through as it is.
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

 private:
  struct Entry {
    ClusterFramePtr frame;
    int taken = 0;
  };
  FrameSource& inner_;
  std::vector<Failure> failures_;
  int takers_;
  std::map<int, Entry> cache_;
};

}  // namespace sepia
