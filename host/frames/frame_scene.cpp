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

NodeBasePlane crop_to_content(const ImageRgba8& sbp, uint64_t samples, uint32_t empty) {
  int x_lo = sbp.width, y_lo = sbp.height, x_hi = -1, y_hi = -1;
  for (int y = 0; y < sbp.height; ++y) {
    for (int x = 0; x < sbp.width; ++x) {
      if (sbp.at(x, y) == empty) continue;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  }
  NodeBasePlane bp;
  bp.samples = samples;
  if (x_hi < 0) return bp;
  bp.x0 = x_lo;
  bp.y0 = y_lo;
  bp.img = ImageRgba8(x_hi - x_lo + 1, y_hi - y_lo + 1);
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) bp.img.at(x - x_lo, y - y_lo) = sbp.at(x, y);
  }
  return bp;
}

NodeBasePlane crop_to_content(const ImageWide& sbp, uint64_t samples, uint64_t empty) {
  int x_lo = sbp.width, y_lo = sbp.height, x_hi = -1, y_hi = -1;
  for (int y = 0; y < sbp.height; ++y) {
    for (int x = 0; x < sbp.width; ++x) {
      if (sbp.at(x, y) == empty) continue;
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  }
  NodeBasePlane bp;
  bp.samples = samples;
  if (x_hi < 0) return bp;
  bp.x0 = x_lo;
  bp.y0 = y_lo;
  const int w = x_hi - x_lo + 1, h = y_hi - y_lo + 1;
  bp.img = ImageRgba8(w, h);
  bp.wide.resize(static_cast<size_t>(w) * h);
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) {
      const size_t i = static_cast<size_t>(y - y_lo) * w + (x - x_lo);
      bp.wide[i] = sbp.at(x, y);
      bp.img.px[i] = to_rgba8(sbp.at(x, y), sbp.bits);
    }
  }
  return bp;
}

}  // namespace sepia
