// sepia-sim's frames: the host side of a run, from the command line's scene to each of
// the cluster's frames, made when the cluster asks for it (the renderer in the loop).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "frame_source.h"
#include "rank_exchange.h"
#include "sim_options.h"
#include "volume_frames.h"

namespace sepia {

// What the host side keeps with a volume's frame (ClusterFrame::host_data): the display
// warps with its factorization and renders the reference from its view.
struct VolumeView {
  ViewParams view;
  FrameGeometry geometry;
};

// The run's scene, loaded and classified once; its frames are made one at a time.
class RunScene {
 public:
  // Throws on a bad volume file, transfer function or partition.
  explicit RunScene(const SimOptions& opt);

  const std::string& name() const { return name_; }
  bool is_volume() const { return prepared_ != nullptr; }
  const PreparedScene& prepared() const { return *prepared_; }
  const RenderSettings& settings() const { return rs_; }

  // Frame f rendered (or, for 'layers', drawn), widened to the whole SBP when
  // sends_full_sbp(), and planned for the topology with --blend's operator (max and min,
  // order-free: on a chain, nodes 0 -> N-1 whatever the view; on the switched network,
  // the visibility order, which they do not depend on). Throws when the topology cannot
  // composite it. Thread-safe.
  ClusterFramePtr make_frame(int f) const;
  // Across ranks: make_frame renders only this rank's nodes and shares them over `ranks`
  // (sim_rank_frames.h), which makes it collective: every rank makes every frame, in frame
  // order, on one thread (the renderer's: `ranks` is that thread's channel). 'layers' frames,
  // drawn rather than rendered, are drawn whole on every rank.
  void render_across(RankExchange* ranks);
  // Base planes this process rendered so far (volumes: a node's brick a frame).
  uint64_t base_planes_rendered() const { return rendered_; }
  // Frames 0..n-1, each made as make_frame does, all held (tests, lockstep runs).
  struct Frames {
    std::vector<FrameScene> scenes;
    std::vector<PipelinePlan> plans;
  };
  Frames make_frames(int n) const;

 private:
  SimOptions opt_;
  std::string name_;
  std::unique_ptr<PreparedScene> prepared_;
  RenderSettings rs_;
  Partition partition_;
  OrbitSpec orbit_;
  RankExchange* ranks_ = nullptr;
  std::vector<bool> mine_;  // across ranks: the nodes this rank renders
  mutable std::atomic<uint64_t> rendered_{0};
};

// Every node's base plane widened to the whole SBP with its empty pixel (transparent; min's
// identity for MINIP): each node then sends, and each board blends, every tile (--full-sbp,
// for measuring what the touched region saves). The rendering, done before, is unchanged.
void widen_to_full_sbp(FrameScene& scene);
void widen_to_full_sbp(NodeBasePlane& bp, const FrameScene& scene);  // one node's

}  // namespace sepia
