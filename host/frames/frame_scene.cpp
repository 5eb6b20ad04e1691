#include "frame_scene.h"

#include <algorithm>
#include <stdexcept>

namespace sepia {

PipelinePlan plan_pipeline(const FrameScene& scene, bool daisy_chain) {
  const size_t n = scene.nodes.size();
  std::vector<bool> seen(n, false);
  for (int id : scene.order) {
    if (id < 0 || static_cast<size_t>(id) >= n || seen[static_cast<size_t>(id)]) {
      throw std::invalid_argument("visibility order does not name every node exactly once");
    }
    seen[static_cast<size_t>(id)] = true;
  }
  if (scene.order.size() != n) {
    throw std::invalid_argument("visibility order does not name every node exactly once");
  }
  PipelinePlan plan;
  if (!daisy_chain) {
    plan.chain = scene.order;
    return plan;
  }
  bool ascending = true, descending = true;
  for (size_t i = 0; i < n; ++i) {
    ascending = ascending && scene.order[i] == static_cast<int>(i);
    descending = descending && scene.order[i] == static_cast<int>(n - 1 - i);
  }
  if (!ascending && !descending) {
    throw std::invalid_argument(
        "a daisy chain can only composite a monotone visibility order (slabs along one "
        "axis); use the switched topology for bricks");
  }
  for (size_t i = 0; i < n; ++i) plan.chain.push_back(static_cast<int>(i));
  plan.local_front = descending && n > 1;
  return plan;
}

PlannedFrames plan_frames(std::vector<FrameScene> scenes, bool daisy_chain) {
  PlannedFrames p;
  for (FrameScene& s : scenes) {
    p.plans.push_back(plan_pipeline(s, daisy_chain));
    p.golden.push_back(golden_compose_sbp(s, p.plans.back()));
    p.frames.push_back(std::move(s));
  }
  return p;
}

namespace {

// The smallest rectangle holding every pixel that is not `empty`: x_hi < 0 if none is.
struct ContentBox {
  int x_lo, y_lo, x_hi = -1, y_hi = -1;
};
template <class Image, class Px>
ContentBox content_box(const Image& sbp, Px empty) {
  ContentBox b{sbp.width, sbp.height};
  for (int y = 0; y < sbp.height; ++y) {
    for (int x = 0; x < sbp.width; ++x) {
      if (sbp.at(x, y) == empty) continue;
      b.x_lo = std::min(b.x_lo, x);
      b.x_hi = std::max(b.x_hi, x);
      b.y_lo = std::min(b.y_lo, y);
      b.y_hi = std::max(b.y_hi, y);
    }
  }
  return b;
}

}  // namespace

NodeBasePlane crop_to_content(const ImageRgba8& sbp, uint64_t samples, uint32_t empty) {
  const ContentBox b = content_box(sbp, empty);
  NodeBasePlane bp;
  bp.samples = samples;
  bp.empty = empty;  // pads its tiles (8 bits)
  if (b.x_hi < 0) return bp;
  bp.x0 = b.x_lo;
  bp.y0 = b.y_lo;
  bp.img = ImageRgba8(b.x_hi - b.x_lo + 1, b.y_hi - b.y_lo + 1);
  for (int y = b.y_lo; y <= b.y_hi; ++y) {
    for (int x = b.x_lo; x <= b.x_hi; ++x) bp.img.at(x - b.x_lo, y - b.y_lo) = sbp.at(x, y);
  }
  return bp;
}

NodeBasePlane crop_to_content(const ImageWide& sbp, uint64_t samples, uint64_t empty) {
  const ContentBox b = content_box(sbp, empty);
  NodeBasePlane bp;
  bp.samples = samples;
  bp.empty = empty;  // pads its tiles (at the width)
  if (b.x_hi < 0) return bp;
  bp.x0 = b.x_lo;
  bp.y0 = b.y_lo;
  const int w = b.x_hi - b.x_lo + 1, h = b.y_hi - b.y_lo + 1;
  bp.img = ImageRgba8(w, h);
  bp.wide.resize(static_cast<size_t>(w) * h);
  for (int y = b.y_lo; y <= b.y_hi; ++y) {
    for (int x = b.x_lo; x <= b.x_hi; ++x) {
      const size_t i = static_cast<size_t>(y - b.y_lo) * w + (x - b.x_lo);
      bp.wide[i] = sbp.at(x, y);
      bp.img.px[i] = to_rgba8(sbp.at(x, y), sbp.bits);
    }
  }
  return bp;
}

}  // namespace sepia
