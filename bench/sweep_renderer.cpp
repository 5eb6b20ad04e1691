// Sweep 1 of scripts/sweep.sh: the software VolumePro's speed against its accuracy.
// For each renderer mode, on the phantom and on the MRI head (brainsmall.den): the median
// time per frame over a set of views, and the mean PSNR of the final image against the
// float64 reference of the same view. CSV on stdout:
//   scene,mode,ms_per_frame,psnr_db
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "scene_render.h"

using namespace sepia;

namespace {

struct Mode {
  std::string name;
  RenderSettings rs;
};

std::vector<Mode> modes(int size) {
  RenderSettings base;
  base.image_width = base.image_height = size;
  std::vector<Mode> m;
  for (double ert : {0.9, 0.95, 0.99, 1.0}) {
    Mode x{"float ert=" + std::to_string(ert).substr(0, 4), base};
    x.rs.early_termination = ert;
    m.push_back(x);
  }
  Mode noskip{"float ert=0.95 no-skip", base};
  noskip.rs.empty_space_skipping = false;
  m.push_back(noskip);
  Mode tri{"float ert=0.95 trilinear x2", base};
  tri.rs.supersample = 2;
  m.push_back(tri);
  Mode tri4{"float ert=0.95 trilinear x4", base};
  tri4.rs.supersample = 4;
  m.push_back(tri4);
  for (double ert : {0.95, 1.0}) {
    Mode f{"fixed ert=" + std::to_string(ert).substr(0, 4), base};
    f.rs.mode = RenderMode::Fixed;
    f.rs.early_termination = ert;
    m.push_back(f);
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string brain =
      argc > 1 ? argv[1] : "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
  const int size = 256;
  const std::vector<ViewParams> views = {{20, 10}, {60, 25}, {130, -15}, {200, 40}, {290, 5}};
  std::printf("scene,mode,ms_per_frame,psnr_db\n");
  for (const std::string scene_name : {"phantom", "brainsmall"}) {
    RenderSettings rs0;
    rs0.image_width = rs0.image_height = size;
    const PreparedScene scene =
        scene_name == "phantom"
            ? prepare_builtin_scene("phantom", 128, rs0)
            : prepare_scene(load_volume(brain), default_transfer_function("brainsmall"), rs0);
    std::vector<ImageRgba8> truth;
    for (const auto& v : views) truth.push_back(reference_image(scene, v, rs0));
    for (const Mode& m : modes(size)) {
      // The modes differ only in how they render: the classified volume is the same.
      const PreparedScene& s = scene;
      std::vector<double> ms;
      double psnr_sum = 0;
      for (size_t i = 0; i < views.size(); ++i) {
        ImageRgba8 img;
        for (int rep = 0; rep < 3; ++rep) {
          const auto t0 = std::chrono::steady_clock::now();
          img = render_final(s, views[i], m.rs);
          ms.push_back(
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                  .count());
        }
        psnr_sum += psnr(img, truth[i]);
      }
      std::sort(ms.begin(), ms.end());
      std::printf("%s,%s,%.3f,%.3f\n", scene_name.c_str(), m.name.c_str(), ms[ms.size() / 2],
                  psnr_sum / views.size());
      std::fflush(stdout);
    }
  }
  return 0;
}
