// Where a cluster's frames come from and where the display's go: the host side renders
// frame f when the cluster first asks for it (at f's tick, in the loop), and forgets it
// once every host and the display have taken it, so a run holds a bounded number of
// frames however long it is. Host nodes and the display reach these through sc_ports.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <systemc>
#include <thread>
#include <vector>

#include "frame_scene.h"

namespace sepia {

// One frame as the cluster runs it: the boards' view of it (golden_sbp.h), its pipeline,
// and what the host side keeps with it (the app: the view and its factorization).
struct ClusterFrame {
  FrameScene scene;
  PipelinePlan plan;
  std::vector<PipelineStage> stages;                    // plan_stages(scene, plan)
  std::vector<int> stage_of_node;                       // node id -> index into stages
  std::shared_ptr<const std::vector<int>> tile_pixels;  // by tile id: pixels in the tile
  std::shared_ptr<const std::vector<int>> active;       // active_tiles(scene)
  std::shared_ptr<const void> host_data;
};
using ClusterFramePtr = std::shared_ptr<const ClusterFrame>;

// The stage lists, tile sizes and active tiles of a planned frame.
ClusterFramePtr make_cluster_frame(FrameScene scene, PipelinePlan plan,
                                   std::shared_ptr<const void> host_data = nullptr);

class FrameSource : public virtual sc_core::sc_interface {
 public:
  virtual int frame_count() const = 0;
  virtual int node_count() const = 0;
  // Frame f; blocks the caller (in wall time, never in simulated time) until it is ready.
  virtual ClusterFramePtr frame(int f) = 0;
};

class FrameSink : public virtual sc_core::sc_interface {
 public:
  // Frame f's SBP as the display assembled it, at `done` in simulated time.
  virtual void frame_done(const ClusterFrame& f, ImageRgba8 sbp, const sc_core::sc_time& done) = 0;
  // The same for a frame at scene.channel_bits > 8 (at 8 the display calls frame_done).
  // By default its 8-bit rounding (to_rgba8) goes to frame_done.
  virtual void frame_done_wide(const ClusterFrame& f, ImageWide sbp, const sc_core::sc_time& done) {
    frame_done(f, to_rgba8(sbp), done);
  }
  // The same for a depth frame (scene.depth): its colour at scene.channel_bits and each SBP
  // pixel's depth (row-major; kDepthFar where no tile brought a surface). By default the
  // colour goes on as any frame's.
  virtual void frame_done_depth(const ClusterFrame& f, ImageWide sbp, std::vector<uint32_t> depth,
                                const sc_core::sc_time& done) {
    (void)depth;
    if (sbp.bits == 8) {
      frame_done(f, to_rgba8(sbp), done);
    } else {
      frame_done_wide(f, std::move(sbp), done);
    }
  }
  // A frame the display's watchdog ended (display_node.h): `sbp` holds the tiles that
  // arrived, the tiles in `missing` (ascending) are transparent. By default, as any frame.
  virtual void frame_lost(const ClusterFrame& f, ImageRgba8 sbp, const std::vector<int>& missing,
                          const sc_core::sc_time& done) {
    (void)missing;
    frame_done(f, std::move(sbp), done);
  }
};

// Frames made beforehand (tests): all of them held, none rendered in the loop.
class FrameList final : public FrameSource {
 public:
  FrameList(const std::vector<FrameScene>& scenes, const std::vector<PipelinePlan>& plans);
  int frame_count() const override { return static_cast<int>(frames_.size()); }
  int node_count() const override;
  ClusterFramePtr frame(int f) override { return frames_.at(static_cast<size_t>(f)); }

 private:
  std::vector<ClusterFramePtr> frames_;
};

// Frames rendered in the loop: make(f) renders and plans frame f, on one worker thread
// (so the renderer's per-thread scratch lasts from frame to frame), in frame order, at
// most kAhead frames ahead of the latest one asked for, so the next ticks need not wait.
// A frame is dropped once `takers` requests (every host and the display) have had it.
class RenderedFrames final : public FrameSource {
 public:
  using Make = std::function<ClusterFramePtr(int f)>;
  static constexpr int kAhead = 4;
  RenderedFrames(int frames, int nodes, int takers, Make make);
  ~RenderedFrames() override;
  int frame_count() const override { return frames_; }
  int node_count() const override { return nodes_; }
  ClusterFramePtr frame(int f) override;
  size_t held() const;  // frames rendered and not yet dropped
  // Wall time callers spent waiting for frames to be rendered (the simulation's own time
  // is the run's wall time less this).
  double wait_seconds() const;

 private:
  struct Entry {
    ClusterFramePtr frame;
    int taken = 0;
  };
  void render_loop();

  const int frames_, nodes_, takers_;
  Make make_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::map<int, Entry> cache_;
  int wanted_ = -1;     // the latest frame asked for
  int next_ = 0;        // the next frame to render
  int rendering_ = -1;  // the frame the worker is rendering, if any
  bool stop_ = false;
  std::exception_ptr error_;  // what rendering error_frame_ threw
  int error_frame_ = 0;
  double waited_ = 0;
  std::thread worker_;
};

// Keeps every SBP in frame order (tests compare them with golden).
class FrameCollector final : public FrameSink {
 public:
  void frame_done(const ClusterFrame& f, ImageRgba8 sbp, const sc_core::sc_time&) override;
  // Wide frames are kept as they are (take_wide); take() has their 8-bit rounding.
  void frame_done_wide(const ClusterFrame& f, ImageWide sbp, const sc_core::sc_time& t) override {
    wide_.push_back(sbp);
    frame_done(f, to_rgba8(sbp), t);
  }
  // Depth frames: their depths kept (take_depth), their colour as any frame's.
  void frame_done_depth(const ClusterFrame& f, ImageWide sbp, std::vector<uint32_t> depth,
                        const sc_core::sc_time& t) override {
    depth_.push_back(std::move(depth));
    FrameSink::frame_done_depth(f, std::move(sbp), {}, t);
  }
  std::vector<ImageRgba8> take() { return std::move(sbps_); }
  std::vector<ImageWide> take_wide() { return std::move(wide_); }
  std::vector<std::vector<uint32_t>> take_depth() { return std::move(depth_); }

 private:
  std::vector<ImageRgba8> sbps_;
  std::vector<ImageWide> wide_;
  std::vector<std::vector<uint32_t>> depth_;
};

}  // namespace sepia
