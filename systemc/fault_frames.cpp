#include "fault_frames.h"

#include <algorithm>

namespace sepia {

RemappedFrames::RemappedFrames(FrameSource& inner, std::vector<Failure> failures, int takers)
    : inner_(inner), failures_(std::move(failures)), takers_(takers) {}

ClusterFramePtr RemappedFrames::frame(int f) {
  // Every taker asks the inner source (it counts its takers to forget a frame).
  ClusterFramePtr cf = inner_.frame(f);
  const std::vector<int> dead = failed_boards(failures_, f);
  if (dead.empty()) return cf;
  Entry& e = cache_[f];
  if (!e.frame) {
    FrameScene scene = cf->scene;
    PipelinePlan plan = cf->plan;
    for (int n : dead) {
      if (n < static_cast<int>(scene.nodes.size())) {
        scene.nodes[static_cast<size_t>(n)].img = ImageRgba8();
        scene.nodes[static_cast<size_t>(n)].samples = 0;
      }
      plan.chain.erase(std::remove(plan.chain.begin(), plan.chain.end(), n), plan.chain.end());
    }
    e.frame = make_cluster_frame(std::move(scene), std::move(plan), cf->host_data);
  }
  ClusterFramePtr out = e.frame;
  if (++e.taken >= takers_) cache_.erase(f);
  return out;
}

}  // namespace sepia
