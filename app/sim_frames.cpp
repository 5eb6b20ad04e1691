#include "sim_frames.h"

#include <cstdio>
#include <filesystem>

#include "layer_scene.h"

namespace sepia {

SceneFrames build_frames(const SimOptions& opt) {
  SceneFrames out;
  if (opt.volume_path.empty() && opt.scene == "layers") {
    out.name = "layers";
    for (int f = 0; f < opt.frames; ++f) {
      out.scenes.push_back(layer_frame_scene(opt.nodes, opt.width, opt.height, opt.tile_size, f));
    }
    return out;
  }
  out.rs.image_width = opt.width;
  out.rs.image_height = opt.height;
  out.rs.mode = opt.render_mode;
  // The volume is classified once, with --tf's table or the volume's own.
  const bool builtin = opt.volume_path.empty();
  out.name = builtin ? opt.scene : opt.volume_path;
  Volume v =
      builtin ? make_builtin_volume(opt.scene, opt.volume_size) : load_volume(opt.volume_path);
  TransferFunction tf =
      !opt.transfer_function.empty()
          ? load_transfer_function(opt.transfer_function)
          : default_transfer_function(
                builtin ? opt.scene : std::filesystem::path(opt.volume_path).stem().string());
  out.prepared = std::make_unique<PreparedScene>(prepare_scene(std::move(v), tf, out.rs));
  OrbitSpec orbit;
  orbit.first_view.yaw_deg = opt.yaw_deg;
  orbit.first_view.pitch_deg = opt.pitch_deg;
  orbit.orbit_deg = opt.orbit_deg;
  orbit.frames = opt.frames;
  const PartitionSpec part{opt.partition, opt.nodes};
  auto rendered =
      render_volume_frames(*out.prepared, orbit, part, out.rs, opt.tile_size, [&](int f) {
        if (!opt.quiet && opt.frames > 4) {
          std::fprintf(stderr, "sepia-sim: rendered frame %d/%d\n", f + 1, opt.frames);
        }
      });
  for (auto& vf : rendered) {
    out.scenes.push_back(std::move(vf.scene));
    out.views.push_back(vf.view);
    out.geometry.push_back(vf.geometry);
  }
  return out;
}

void widen_to_full_sbp(std::vector<FrameScene>& scenes) {
  for (auto& s : scenes) {
    for (auto& bp : s.nodes) {
      ImageRgba8 full(s.grid.width, s.grid.height, 0);
      for (int y = 0; y < bp.img.height; ++y) {
        for (int x = 0; x < bp.img.width; ++x) full.at(bp.x0 + x, bp.y0 + y) = bp.img.at(x, y);
      }
      bp.img = std::move(full);
      bp.x0 = bp.y0 = 0;
    }
  }
}

}  // namespace sepia
