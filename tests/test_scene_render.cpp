// The entry point sepia-sim uses (scene_render.h), exactly as its header documents it:
// eight bricks composed with golden::over8 in visibility order, warped in 8 bits, against
// the float64 reference. Bar: 35 dB (measured 51-53 dB on this 64^3 phantom). And the
// 'layers' scene, whose frames must differ for multi-frame runs to test anything.
#include <catch2/catch.hpp>

#include "layer_scene.h"
#include "scene_render.h"

using namespace sepia;

TEST_CASE("documented pipeline: nodes, golden composition, warp, reference", "[scene_render]") {
  RenderSettings rs;
  PreparedScene scene =
      prepare_scene(make_builtin_volume("phantom", 64), default_transfer_function("phantom"), rs);
  for (const ViewParams& view : {ViewParams{30.0, 20.0}, ViewParams{135.5, -44.5}}) {
    const FrameGeometry g = factorize(scene, view, rs);
    std::vector<int> order;
    const std::vector<ImageRgba8> sbps =
        render_node_sbps(scene, view, {PartitionKind::Bricks, 8}, rs, &order);
    REQUIRE(sbps.size() == 8);
    REQUIRE(order.size() == 8);
    for (const auto& s : sbps) {
      CHECK(s.width == g.sbp_width);
      CHECK(s.height == g.sbp_height);
    }
    const ImageRgba8 sbp = compose_front_to_back(sbps, order);
    const ImageRgba8 final_image = warp_to_final(sbp, g, rs.image_width, rs.image_height);
    const ImageRgba8 truth = reference_image(scene, view, rs);
    const double db = psnr(final_image, truth);
    INFO("view " << view.yaw_deg << "," << view.pitch_deg << ": " << db << " dB");
    CHECK(db >= 35.0);
    CHECK(psnr(final_image, render_final(scene, view, rs)) >= 40.0);
  }
}

TEST_CASE("entry points reject bad input with clear errors", "[scene_render]") {
  RenderSettings rs;
  CHECK_THROWS_WITH(make_builtin_volume("teapot", 32), Catch::Contains("phantom"));
  CHECK_THROWS_AS(load_volume("/nonexistent/head.nii.gz"), std::runtime_error);
  PreparedScene scene = prepare_builtin_scene("phantom", 16, rs);
  CHECK_THROWS_AS(render_node_sbps(scene, {0, 0}, {PartitionKind::Slabs, 17}, rs),
                  std::invalid_argument);
  rs.supersample = 0;
  CHECK_THROWS_AS(render_final(scene, {0, 0}, rs), std::invalid_argument);
}

TEST_CASE("layers scene: every frame a different image and the discs whole", "[scene_render]") {
  for (int nodes : {1, 4}) {
    std::vector<ImageRgba8> composed;
    for (int f = 0; f < 3; ++f) {
      const FrameScene s = layer_frame_scene(nodes, 67, 45, 16, f);
      CHECK(s.frame == f);
      composed.push_back(golden_compose_sbp(s, plan_pipeline(s, false)));
    }
    INFO(nodes << " nodes");
    CHECK(composed[0].px != composed[1].px);
    CHECK(composed[1].px != composed[2].px);
    CHECK(composed[0].px != composed[2].px);
    // The discs turn about the image centre and stay inside it: each layer keeps its
    // coverage (the sum of its alpha) from frame to frame, up to resampling.
    const auto a = make_layer_scene(nodes, 67, 45, 0);
    const auto b = make_layer_scene(nodes, 67, 45, 5);
    for (int i = 0; i < nodes; ++i) {
      double sa = 0, sb = 0;
      for (uint32_t p : a[static_cast<size_t>(i)].px) sa += channel8(p, 3);
      for (uint32_t p : b[static_cast<size_t>(i)].px) sb += channel8(p, 3);
      INFO("layer " << i << ": alpha sum " << sa << " at frame 0, " << sb << " at frame 5");
      CHECK(sa > 0);
      CHECK(sb == Approx(sa).epsilon(0.03));
    }
  }
}
