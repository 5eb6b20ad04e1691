// sepia-sim's application layer (app/) against the cluster: its default scene, built the
// way the program builds it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "cluster_run.h"
#include "frame_scene.h"
#include "golden_compose.h"
#include "image_metrics.h"
#include "scene_render.h"
#include "sim_frames.h"

using namespace sepia;

// sepia-sim's default run (SimOptions' defaults: rtl boards at quantum 256), the same at
// quantum 1 and at model level name the same busiest resource, from busy cycles (a tile
// in the board), not cycles clocked (which hold drain windows and quantum padding).
TEST_CASE("cluster timing, default scene: rtl and model agree on the busiest resource", "[sc]") {
  const SimOptions opt;
  const RunScene scene(opt);
  const auto [scenes, plans] = scene.make_frames(opt.frames);
  ClusterConfig rtl, rtl1, model;
  rtl.board_is_rtl.assign(static_cast<size_t>(opt.nodes), true);
  rtl1.board_is_rtl = rtl.board_is_rtl;
  rtl.board.quantum_cycles = model.board.quantum_cycles = opt.quantum_cycles;
  rtl1.board.quantum_cycles = 1;
  const auto r = run_clusters_lockstep(scenes, plans, {rtl, rtl1, model}, false);
  const auto busy = [](const ClusterResult& c) {
    return static_cast<double>(c.board_busy_cycles_max);
  };
  INFO("busiest: rtl " << r[0].busiest_resource << ", rtl at quantum 1 " << r[1].busiest_resource
                       << ", model " << r[2].busiest_resource << "; busiest board's busy cycles "
                       << busy(r[0]) << ", " << busy(r[1]) << ", " << busy(r[2]));
  CHECK(r[0].busiest_resource == r[2].busiest_resource);
  CHECK(r[1].busiest_resource == r[2].busiest_resource);
  // Busy cycles are some of the frames' cycles, clocked or gated at rest.
  CHECK(r[0].board_busy_cycles < r[0].board_cycles + r[0].board_gated_cycles);
  // Cycle-exact, busy cycles are the model's within the cycle grid; at quantum 256 a
  // batch clocked while a tile is in the board counts whole (measured 4% more).
  CHECK(std::abs(busy(r[1]) - busy(r[2])) <= 0.001 * busy(r[2]));
  CHECK(std::abs(busy(r[0]) - busy(r[2])) <= 0.1 * busy(r[2]));
  CHECK_FALSE(r[0].simulated_fps_measured);  // one frame: derived from the frame tick
}

// sepia-sim's default renderer settings keep the cluster's image within kMinPsnrDb of the
// one-node image on a real MRI scan at oblique views (issue 11): brainsmall.den, pitch 45
// degrees, 1 node against 7 bricks, the final (warped) images as the display makes them.
// Each brick's rays terminate on their own, so early ray termination is what separates
// them; at the default (0.99) the difference is the 8-bit rounding of each brick's partial
// base plane.
TEST_CASE("default renderer settings: 7 bricks within 45 dB of 1 node, brainsmall, pitch 45",
          "[app][renderer]") {
  constexpr double kMinPsnrDb = 45.0;
  SimOptions opt;
  opt.volume_path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  opt.pitch_deg = 45;
  opt.reference = false;
  auto final_image = [](const SimOptions& o) {
    const RunScene scene(o);
    const ClusterFramePtr cf = scene.make_frame(0);
    const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
    return warp_to_final(golden_compose_sbp(cf->scene, cf->plan), vv.geometry, o.width, o.height);
  };
  for (const double yaw : {30.0, 120.0, 250.0}) {
    opt.yaw_deg = yaw;
    opt.nodes = 1;
    const ImageRgba8 one = final_image(opt);
    opt.nodes = 7;
    const ImageRgba8 seven = final_image(opt);
    const double db = psnr(seven, one);
    INFO("yaw " << yaw << ": 7 bricks vs 1 node " << db << " dB, max " << max_abs_diff(seven, one)
                << " LSB (early termination " << opt.early_termination << ")");
    CHECK(db >= kMinPsnrDb);
  }
}

// --blend mip on a volume: the renderer's per-channel maximum, composited by the boards'
// max, is exact: 7 bricks give the 1-node image bit for bit (the max of the bricks' maxima
// is the ray's), whatever the order; brainsmall.den at pitch 45.
TEST_CASE("mip: 7 bricks equal 1 node bit for bit, brainsmall, pitch 45", "[app][renderer]") {
  SimOptions opt;
  opt.volume_path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  opt.pitch_deg = 45;
  opt.reference = false;
  opt.blend = "mip";
  opt.blend_op = golden::BlendOp::kMax;
  auto final_image = [](const SimOptions& o) {
    const RunScene scene(o);
    const ClusterFramePtr cf = scene.make_frame(0);
    REQUIRE(cf->plan.op == golden::BlendOp::kMax);
    const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
    return warp_to_final(golden_compose_sbp(cf->scene, cf->plan), vv.geometry, o.width, o.height);
  };
  for (const double yaw : {30.0, 250.0}) {
    opt.yaw_deg = yaw;
    opt.nodes = 1;
    const ImageRgba8 one = final_image(opt);
    opt.nodes = 7;
    const ImageRgba8 seven = final_image(opt);
    INFO("yaw " << yaw << ": max " << max_abs_diff(seven, one) << " LSB");
    CHECK(seven.px == one.px);
    CHECK(std::count(one.px.begin(), one.px.end(), 0u) < static_cast<long>(one.px.size()));
  }
}

// --blend minip on a volume: the renderer's per-channel minimum, composited by the boards'
// min, is exact too, once each node's tiles are padded with min's identity (white, opaque)
// where it has no sample: 7 bricks give the 1-node image bit for bit, at 8 and 16 bits,
// with only the touched tiles sent and with --full-sbp (the BPs widened with the
// identity); at 8 bits both are the one-volume image (render_final: the whole volume's
// SBP, finished, warped). The SBP is finished as the display finishes it (finish_sbp at
// the width: pixels no sample reached, still the identity, become transparent), then
// rounded to 8 bits; brainsmall.den at pitch 45.
TEST_CASE("minip: 7 bricks equal 1 node bit for bit, brainsmall, pitch 45", "[app][renderer]") {
  SimOptions opt;
  opt.volume_path = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  opt.pitch_deg = 45;
  opt.reference = false;
  opt.blend = "minip";
  opt.blend_op = golden::BlendOp::kMin;
  auto final_image = [](const SimOptions& o) {
    const RunScene scene(o);
    REQUIRE(scene.settings().composite == Composite::Minip);
    const ClusterFramePtr cf = scene.make_frame(0);
    REQUIRE(cf->plan.op == golden::BlendOp::kMin);
    const uint64_t identity = composite_identity(Composite::Minip, o.channel_bits);
    for (const NodeBasePlane& bp : cf->scene.nodes) REQUIRE(bp.empty == identity);
    // Without --full-sbp the BPs are cropped (not widened to the SBP): the padding of
    // their tiles carries the identity.
    REQUIRE(sends_full_sbp(o) == o.full_sbp);
    if (o.nodes > 1 && !o.full_sbp) REQUIRE(cf->scene.nodes[0].img.width < cf->scene.grid.width);
    const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
    ImageWide sbp = golden_compose_sbp_wide(cf->scene, cf->plan);
    finish_sbp(sbp, Composite::Minip);
    return warp_to_final(to_rgba8(sbp), vv.geometry, o.width, o.height);
  };
  for (const unsigned bits : {8u, 16u}) {
    opt.channel_bits = bits;
    for (const double yaw : {30.0, 250.0}) {
      opt.yaw_deg = yaw;
      opt.nodes = 1;
      opt.full_sbp = false;
      const ImageRgba8 one = final_image(opt);
      opt.nodes = 7;
      const ImageRgba8 seven = final_image(opt);
      opt.full_sbp = true;
      const ImageRgba8 seven_full = final_image(opt);
      INFO(bits << " bits, yaw " << yaw << ": max " << max_abs_diff(seven, one) << " LSB");
      CHECK(seven.px == one.px);
      CHECK(seven_full.px == one.px);
      if (bits == 8) {
        const RunScene scene(opt);
        CHECK(one.px ==
              render_final(scene.prepared(), ViewParams{yaw, opt.pitch_deg}, scene.settings()).px);
      }
      // Some pixels are a minimum (not transparent, not the identity) and some are empty.
      const auto n = static_cast<long>(one.px.size());
      const long empty = std::count(one.px.begin(), one.px.end(), 0u);
      CHECK(empty > 0);
      CHECK(empty < n);
      CHECK(std::count(one.px.begin(), one.px.end(), 0xFFFFFFFFu) == 0);
    }
  }
}
