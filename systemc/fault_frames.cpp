#include "fault_frames.h"

#include <algorithm>

namespace sepia {

RemappedFrames::RemappedFrames(FrameSource& inner, std::vector<Failure> failures, int takers)
    : inner_(inner), failures_(std::move(failures)), takers_(takers) {}

ClusterFramePtr RemappedFrames::frame(int f) {
  // Every taker asks the inner source (it counts its takers to forget a frame).
  ClusterFramePtr cf = inner_.frame(f);
  asked_ = std::max(asked_, f);
  const std::vector<int> dead = failed_boards(failures_, f);
  if (dead.empty()) {
    remember(f, cf);
    return cf;
  }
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
  remember(f, out);
  return out;
}

void RemappedFrames::remember(int f, const ClusterFramePtr& cf) {
  recent_[f] = cf;
  while (recent_.size() > kRecent) recent_.erase(recent_.begin());
}

ClusterFramePtr RemappedFrames::recent(int f) const {
  const auto it = recent_.find(f);
  return it == recent_.end() ? nullptr : it->second;
}

int RemappedFrames::declare_dead(int n) {
  for (const Failure& fl : failures_) {
    if (fl.kind == Failure::kBoardFail && fl.index == n) return fl.frame;
  }
  Failure fl;
  fl.kind = Failure::kBoardFail;
  fl.index = n;
  fl.frame = asked_ + 1;
  failures_.push_back(fl);
  return fl.frame;
}

}  // namespace sepia
