// The renderer in the loop (systemc/frame_source.h): RenderedFrames makes each frame once,
// in order, no more than kAhead frames ahead of the latest asked for, holds only frames
// some taker has not had yet, and hands a renderer's error to the caller.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "frame_source.h"
#include "layer_scene.h"

using namespace sepia;

namespace {

ClusterFramePtr layers_frame(int f) {
  FrameScene s = layer_frame_scene(3, 40, 24, 16, f);
  return make_cluster_frame(s, plan_pipeline(s, false));
}

}  // namespace

TEST_CASE("rendered frames: each made once, in order, dropped after its last taker",
          "[sc][frames]") {
  std::atomic<int> made{0}, highest{-1};
  std::vector<int> order;
  std::mutex mu;
  RenderedFrames frames(50, 3, 2, [&](int f) {
    std::lock_guard<std::mutex> lock(mu);
    order.push_back(f);
    ++made;
    highest = f;
    return layers_frame(f);
  });
  for (int f = 0; f < 50; ++f) {
    const ClusterFramePtr a = frames.frame(f);
    CHECK(a->scene.frame == f);
    // Never further ahead than kAhead frames past the one asked for.
    CHECK(highest <= f + RenderedFrames::kAhead);
    const ClusterFramePtr b = frames.frame(f);  // the second taker: the same frame
    CHECK(a.get() == b.get());
    // Held: at most the frames rendered ahead.
    CHECK(frames.held() <= static_cast<size_t>(RenderedFrames::kAhead) + 1);
    CHECK_THROWS_AS(frames.frame(f), std::logic_error);  // every taker has had it
  }
  CHECK(made == 50);
  std::vector<int> expected(50);
  for (int f = 0; f < 50; ++f) expected[static_cast<size_t>(f)] = f;
  CHECK(order == expected);
  CHECK(frames.held() == 0);
  CHECK_THROWS_AS(frames.frame(50), std::out_of_range);
}

TEST_CASE("rendered frames: the next frame is rendered ahead, while the caller works",
          "[sc][frames]") {
  std::atomic<int> made{0};
  RenderedFrames frames(3, 3, 1, [&](int f) {
    ++made;
    return layers_frame(f);
  });
  frames.frame(0);
  // Frame 1 renders without being asked for.
  for (int i = 0; i < 500 && made < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  CHECK(made >= 2);
}

TEST_CASE("rendered frames: a renderer's error reaches the caller", "[sc][frames]") {
  RenderedFrames frames(4, 3, 1, [](int f) -> ClusterFramePtr {
    if (f == 1) throw std::invalid_argument("frame 1 cannot be planned");
    return layers_frame(f);
  });
  CHECK(frames.frame(0)->scene.frame == 0);
  CHECK_THROWS_WITH(frames.frame(1), Catch::Contains("frame 1 cannot be planned"));
}
