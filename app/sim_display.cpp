#include "sim_display.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "png_io.h"
#include "scene_render.h"

namespace sepia {

DisplayResult show_frames(const SimOptions& opt, const SceneFrames& sf,
                          const std::vector<ImageRgba8>& sbps,
                          const std::vector<ImageRgba8>& golden) {
  namespace fs = std::filesystem;
  DisplayResult d;
  auto out_path = [&](const char* stem, int f) {
    char name[40];
    std::snprintf(name, sizeof name, "%s_%04d.png", stem, f);
    return (fs::path(opt.out_dir) / name).string();
  };
  for (int f = 0; f < opt.frames; ++f) {
    const size_t i = static_cast<size_t>(f);
    const ImageRgba8& sbp = sbps[i];
    const bool same = sbp.px == golden[i].px;
    d.bitexact = d.bitexact && same;
    if (!same) std::cerr << "sepia-sim: frame " << f << " differs from the golden model\n";
    const std::string path = out_path("frame", f);
    if (sf.geometry.empty()) {  // 'layers': the SBP is the image
      write_png_over_black(sbp, path);
    } else {
      const ImageRgba8 final_image = warp_to_final(sbp, sf.geometry[i], opt.width, opt.height);
      write_png_over_black(final_image, path);
      if (opt.reference) {
        const ImageRgba8 truth = reference_image(*sf.prepared, sf.views[i], sf.rs);
        const std::string ref_path = out_path("reference", f);
        write_png_over_black(truth, ref_path);
        d.references.push_back(ref_path);
        d.psnr_db.push_back(psnr(final_image, truth));
      }
    }
    d.images.push_back(path);
  }
  return d;
}

}  // namespace sepia
