// Partition invariance: N subvolumes rendered with their ghost layers into the common
// SBP and blended with golden::over8 in visibility order reproduce the one-volume SBP.
//
// Bound (asserted): with early ray termination off, every channel of the composed SBP is
// within kMaxLsb = 3 of the one-volume render for N = 1, 2, 7, 8, slabs and bricks,
// float and fixed mode, with a mean absolute error (all pixels, all four channels) below
// kMeanLsb = 0.35; N = 1 is bit-identical. The samples are bit-identical by construction;
// the difference is the 8-bit rounding of each node's partial SBP before the board blends
// it (at most half an LSB per node a ray crosses, plus over8's own rounding). Measured on
// these views: max 3, mean <= 0.28 (8 slabs), 1 and 0.17 for 2 nodes.
#include <catch2/catch.hpp>
#include <set>

#include "image_metrics.h"
#include "scene_render.h"

using namespace sepia;

namespace {

constexpr int kMaxLsb = 3;
constexpr double kMeanLsb = 0.35;

struct Diff {
  int max = 0;
  double mean = 0.0;
};

Diff diff(const ImageRgba8& a, const ImageRgba8& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  Diff d;
  double sum = 0.0;
  for (size_t i = 0; i < a.px.size(); ++i)
    for (int c = 0; c < 4; ++c) {
      const int e =
          std::abs(static_cast<int>(channel8(a.px[i], c)) - static_cast<int>(channel8(b.px[i], c)));
      d.max = std::max(d.max, e);
      sum += e;
    }
  d.mean = sum / (4.0 * a.px.size());
  return d;
}

const PreparedScene& phantom_scene() {
  static const PreparedScene s = prepare_builtin_scene("phantom", 48, RenderSettings{});
  return s;
}

}  // namespace

TEST_CASE("partition boxes tile the volume", "[partition]") {
  const glm::ivec3 dims(37, 29, 41);
  for (PartitionKind kind : {PartitionKind::Slabs, PartitionKind::Bricks})
    for (int n : {1, 2, 3, 7, 8, 12, 27}) {
      const Partition p = make_partition(dims, {kind, n});
      REQUIRE(static_cast<int>(p.boxes.size()) == n);
      REQUIRE(p.grid.x * p.grid.y * p.grid.z == n);
      if (kind == PartitionKind::Slabs) CHECK(p.grid == glm::ivec3(1, 1, n));
      int64_t total = 0;
      for (const auto& b : p.boxes) {
        CHECK(glm::all(glm::lessThan(b.lo, b.hi)));
        total += static_cast<int64_t>(b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
      }
      CHECK(total == static_cast<int64_t>(dims.x) * dims.y * dims.z);
    }
  CHECK(make_partition(dims, {PartitionKind::Bricks, 8}).grid == glm::ivec3(2, 2, 2));
  CHECK_THROWS_AS(make_partition(dims, {PartitionKind::Slabs, 0}), std::invalid_argument);
  CHECK_THROWS_AS(make_partition(dims, {PartitionKind::Slabs, 42}), std::invalid_argument);
  CHECK_THROWS_AS(parse_partition_kind("cubes"), std::invalid_argument);
  CHECK(parse_partition_kind("bricks") == PartitionKind::Bricks);
}

TEST_CASE("visibility order: a brick is never behind one that comes later", "[partition]") {
  // For every view and every pair of bricks, if a ray can go from brick A into brick B
  // (B lies beyond A along the ray direction on an axis where they are separated), A must
  // come first.
  const glm::ivec3 dims(40, 40, 40);
  const Partition p = make_partition(dims, {PartitionKind::Bricks, 27});
  for (double yaw = 0; yaw < 360; yaw += 37)
    for (double pitch = -80; pitch <= 80; pitch += 40) {
      const FrameGeometry g = factorize(dims, glm::dvec3(1), {yaw, pitch}, 64, 64);
      const auto order = visibility_order(p, g);
      REQUIRE(std::set<int>(order.begin(), order.end()).size() == p.boxes.size());
      std::vector<int> rank(order.size());
      for (size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<int>(r);
      for (size_t a = 0; a < p.boxes.size(); ++a)
        for (size_t b = 0; b < p.boxes.size(); ++b) {
          if (a == b) continue;
          // face neighbours: B directly beyond A along one axis
          const auto& A = p.boxes[a];
          const auto& B = p.boxes[b];
          for (int ax = 0; ax < 3; ++ax) {
            const bool same_other = (A.lo[(ax + 1) % 3] == B.lo[(ax + 1) % 3]) &&
                                    (A.lo[(ax + 2) % 3] == B.lo[(ax + 2) % 3]);
            if (!same_other) continue;
            const double d = g.ray_dir_object[ax];
            if (d > 0 && A.hi[ax] <= B.lo[ax]) CHECK(rank[a] < rank[b]);
            if (d < 0 && B.hi[ax] <= A.lo[ax]) CHECK(rank[a] < rank[b]);
          }
        }
    }
}

TEST_CASE("partition invariance: 1, 2, 7, 8 subvolumes, slabs and bricks", "[partition]") {
  const PreparedScene& scene = phantom_scene();
  // includes views within 1 degree of principal-axis switches
  const ViewParams views[] = {{0, 0},       {30, 20},    {44.6, 5}, {45.4, 5},
                              {134.5, -30}, {200, 44.4}, {290, -60}};
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    RenderSettings rs;
    rs.mode = mode;
    rs.early_termination = 1.0;
    for (const ViewParams& view : views) {
      const FrameGeometry g = factorize(scene, view, rs);
      const ImageRgba8 whole = render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading,
                                          shear_warp_options(rs));
      for (PartitionKind kind : {PartitionKind::Slabs, PartitionKind::Bricks})
        for (int n : {1, 2, 7, 8}) {
          std::vector<int> order;
          const auto sbps = render_node_sbps(scene, view, {kind, n}, rs, &order);
          const ImageRgba8 composed = compose_front_to_back(sbps, order);
          const Diff d = diff(composed, whole);
          INFO("mode " << (mode == RenderMode::Float ? "float" : "fixed") << " view "
                       << view.yaw_deg << "," << view.pitch_deg << " " << to_string(kind) << " "
                       << n << ": max " << d.max << " mean " << d.mean);
          if (n == 1) CHECK(d.max == 0);
          CHECK(d.max <= kMaxLsb);
          CHECK(d.mean < kMeanLsb);
        }
    }
  }
}

TEST_CASE("partition with early ray termination stays within (1 - t) of full scale",
          "[partition]") {
  const PreparedScene& scene = phantom_scene();
  RenderSettings rs;
  rs.early_termination = 0.95;
  const ViewParams view{60, 25};
  const FrameGeometry g = factorize(scene, view, rs);
  const ImageRgba8 whole =
      render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, shear_warp_options(rs));
  std::vector<int> order;
  const auto sbps = render_node_sbps(scene, view, {PartitionKind::Bricks, 8}, rs, &order);
  const int max = max_abs_diff(compose_front_to_back(sbps, order), whole);
  INFO("max " << max);
  CHECK(max <= kMaxLsb + static_cast<int>(std::ceil(0.05 * 255)));
}
