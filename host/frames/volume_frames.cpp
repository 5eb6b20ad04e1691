#include "volume_frames.h"

namespace sepia {

ViewParams orbit_view(const OrbitSpec& orbit, int f) {
  ViewParams v = orbit.first_view;
  v.yaw_deg += orbit.orbit_deg * f;
  return v;
}

VolumeFrame render_volume_frame(const PreparedScene& scene, const Partition& p,
                                const ViewParams& view, int frame, const RenderSettings& rs,
                                int tile_size) {
  VolumeFrame vf;
  vf.view = view;
  vf.composite = rs.composite;
  vf.geometry = factorize(scene, vf.view, rs);
  vf.scene.frame = frame;
  vf.scene.grid = TileGrid{vf.geometry.sbp_width, vf.geometry.sbp_height, tile_size};
  vf.scene.channel_bits = rs.channel_bits;
  // At 8 bits the renderer's own RGBA8; wider, its float render quantized to the width.
  std::vector<ImageRgba8> sbps;
  std::vector<ImageWide> wide;
  if (rs.channel_bits == 8) {
    sbps = render_node_sbps(scene, vf.geometry, p, rs);
  } else {
    wide = render_node_sbps_wide(scene, vf.geometry, p, rs);
  }
  for (size_t n = 0; n < p.boxes.size(); ++n) {
    // The VolumePro resamples every voxel of its subvolume once per frame.
    const glm::ivec3 size = p.boxes[n].hi - p.boxes[n].lo;
    const uint64_t samples =
        static_cast<uint64_t>(size.x) * size.y * size.z * static_cast<uint64_t>(rs.supersample);
    vf.scene.nodes.push_back(
        rs.channel_bits == 8
            ? crop_to_content(sbps[n], samples, composite_identity(rs.composite))
            : crop_to_content(wide[n], samples, composite_identity(rs.composite, rs.channel_bits)));
  }
  vf.scene.order = visibility_order(p, vf.geometry);
  return vf;
}

std::vector<VolumeFrame> render_volume_frames(const PreparedScene& scene, const OrbitSpec& orbit,
                                              const PartitionSpec& partition,
                                              const RenderSettings& rs, int tile_size,
                                              const std::function<void(int)>& progress) {
  const Partition p = make_partition(scene.volume.dims(), partition);
  std::vector<VolumeFrame> frames;
  for (int f = 0; f < orbit.frames; ++f) {
    frames.push_back(render_volume_frame(scene, p, orbit_view(orbit, f), f, rs, tile_size));
    if (progress) progress(f);
  }
  return frames;
}

}  // namespace sepia
