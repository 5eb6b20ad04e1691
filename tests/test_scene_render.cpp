// The entry point sepia-sim uses (scene_render.h), exactly as its header documents it:
// eight bricks composed with golden::over8 in visibility order, warped in 8 bits, against
// the float64 reference. Bar: 35 dB (measured 51-53 dB on this 64^3 phantom).
#include <catch2/catch.hpp>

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
