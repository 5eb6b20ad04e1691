#include "sim_display.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "fog_column.h"
#include "png_io.h"
#include "scene_render.h"

namespace sepia {

namespace {

// Adds the wall time from its construction to its destruction to `total`.
struct WallTimer {
  double& total;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~WallTimer() {
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

}  // namespace

FrameDisplay::FrameDisplay(const SimOptions& opt, const RunScene& scene)
    : opt_(opt), scene_(scene) {}

void FrameDisplay::frame_done(const ClusterFrame& cf, ImageRgba8 sbp, const sc_core::sc_time&) {
  const WallTimer timer{d_.wall_seconds};  // the display's time, however it returns
  const int f = cf.scene.frame;
  const auto g0 = std::chrono::steady_clock::now();
  ImageRgba8 golden = golden_compose_sbp(cf.scene, cf.plan);
  if (missing_) {  // a lost frame claims only the tiles that arrived
    for (int id : *missing_) {
      paste_tile_pixels(golden, cf.scene.grid, id,
                        std::vector<uint32_t>(static_cast<size_t>(cf.scene.grid.tile_width(id)) *
                                                  cf.scene.grid.tile_height(id),
                                              0));
    }
  }
  d_.golden_wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
  const bool same = sbp.px == golden.px;
  d_.bitexact = d_.bitexact && same;
  if (!same) std::cerr << "sepia-sim: frame " << f << " differs from the golden model\n";
  if (!same && !d_.first_mismatch) {
    d_.first_mismatch = locator_.locate(cf, to_wide(sbp), to_wide(golden));
    std::cerr << "sepia-sim: " << describe(*d_.first_mismatch) << "\n";
  }
  locator_.forget(f);  // a frame's tiles are kept only until it is checked
  // minip: the pixels no sample reached (still min's identity) become transparent, as in
  // the one-volume image (finish_sbp); over and mip are left as they are.
  finish_sbp(sbp, scene_.settings().composite);  // minip: identity -> transparent
  show(cf, sbp);
}

void FrameDisplay::check_wide(const ClusterFrame& cf, const ImageWide& sbp,
                              const std::vector<uint32_t>* depth) {
  const auto g0 = std::chrono::steady_clock::now();
  std::vector<uint32_t> golden_z;
  const ImageWide golden = golden_compose_sbp_wide(cf.scene, cf.plan, depth ? &golden_z : nullptr);
  d_.golden_wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
  const bool same =
      sbp.bits == golden.bits && sbp.px == golden.px && (!depth || *depth == golden_z);
  d_.bitexact = d_.bitexact && same;
  if (!same) {
    std::cerr << "sepia-sim: frame " << cf.scene.frame << " differs from the golden model at "
              << cf.scene.channel_bits << " bits" << (depth ? " (colour and depth)" : "") << "\n";
  }
  if (!same && !d_.first_mismatch) {
    d_.first_mismatch = depth ? locator_.locate(cf, sbp, golden, *depth, golden_z)
                              : locator_.locate(cf, sbp, golden);
    std::cerr << "sepia-sim: " << describe(*d_.first_mismatch) << "\n";
  }
  locator_.forget(cf.scene.frame);  // a frame's tiles are kept only until it is checked
}

void FrameDisplay::frame_done_wide(const ClusterFrame& cf, ImageWide sbp, const sc_core::sc_time&) {
  const WallTimer timer{d_.wall_seconds};  // the display's time, however it returns
  check_wide(cf, sbp, nullptr);
  finish_sbp(sbp, scene_.settings().composite);  // at the SBP's width, before the rounding
  show(cf, to_rgba8(sbp));
}

void FrameDisplay::frame_done_depth(const ClusterFrame& cf, ImageWide sbp,
                                    std::vector<uint32_t> depth, const sc_core::sc_time&) {
  const WallTimer timer{d_.wall_seconds};  // the display's time, however it returns
  check_wide(cf, sbp, &depth);
  show(cf, to_rgba8(sbp));
}

void FrameDisplay::show(const ClusterFrame& cf, const ImageRgba8& sbp) {
  namespace fs = std::filesystem;
  const int f = cf.scene.frame;
  auto out_path = [&](const char* stem) {
    char name[40];
    std::snprintf(name, sizeof name, "%s_%04d.png", stem, f);
    return (fs::path(opt_.out_dir) / name).string();
  };
  d_.active_tiles.push_back(static_cast<int>(cf.active->size()));
  const bool save = f >= opt_.save_first && f <= opt_.save_last;
  if (!scene_.is_volume()) {  // 'layers': the SBP is the image
    if (save) {
      write_png_over_black(sbp, out_path("frame"));
      d_.images.push_back(out_path("frame"));
    }
    return;
  }
  const auto& vv = *std::static_pointer_cast<const VolumeView>(cf.host_data);
  d_.principal_axis.push_back("xyz"[vv.geometry.axis]);
  if (scene_.name() == "fog-column") {
    const SbpAccuracy a =
        sbp_accuracy(sbp, float_truth_sbp(scene_.prepared(), vv.geometry, scene_.settings()));
    d_.sbp_psnr_db.push_back(a.psnr_db);
    d_.sbp_max_abs_err = std::max(d_.sbp_max_abs_err, a.max_abs_err);
  }
  const ImageRgba8 final_image = warp_to_final(sbp, vv.geometry, opt_.width, opt_.height);
  if (save) {
    write_png_over_black(final_image, out_path("frame"));
    d_.images.push_back(out_path("frame"));
  }
  if (opt_.reference) {
    const ImageRgba8 truth = reference_image(scene_.prepared(), vv.view, scene_.settings());
    if (save) {
      write_png_over_black(truth, out_path("reference"));
      d_.references.push_back(out_path("reference"));
    }
    d_.psnr_db.push_back(psnr(final_image, truth));
  }
}

void FrameDisplay::frame_lost(const ClusterFrame& cf, ImageRgba8 sbp,
                              const std::vector<int>& missing, const sc_core::sc_time& done) {
  missing_ = &missing;
  frame_done(cf, std::move(sbp), done);
  missing_ = nullptr;
}

}  // namespace sepia
