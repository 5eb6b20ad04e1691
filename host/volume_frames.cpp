#include "volume_frames.h"

namespace sepia {

ViewParams orbit_view(const OrbitSpec& orbit, int f) {
  ViewParams v = orbit.first_view;
  v.yaw_deg += orbit.orbit_deg * f;
  return v;
}

std::vector<VolumeFrame> render_volume_frames(const PreparedScene& scene, const OrbitSpec& orbit,
                                              const PartitionSpec& partition,
                                              const RenderSettings& rs, int tile_size,
                                              const std::function<void(int)>& progress) {
  const Partition p = make_partition(scene.volume.dims(), partition);
  const ShearWarpOptions opt = shear_warp_options(rs);
  std::vector<VolumeFrame> frames;
  for (int f = 0; f < orbit.frames; ++f) {
    VolumeFrame vf;
    vf.view = orbit_view(orbit, f);
    vf.geometry = factorize(scene, vf.view, rs);
    vf.scene.frame = f;
    vf.scene.grid = TileGrid{vf.geometry.sbp_width, vf.geometry.sbp_height, tile_size};
    for (const VoxelBox& b : p.boxes) {
      // The VolumePro resamples every voxel of its subvolume once per frame.
      const glm::ivec3 size = b.hi - b.lo;
      const uint64_t samples =
          static_cast<uint64_t>(size.x) * size.y * size.z * static_cast<uint64_t>(rs.supersample);
      vf.scene.nodes.push_back(crop_to_content(
          render_sbp(scene.classified, vf.geometry, b, scene.shading, opt), samples));
    }
    vf.scene.order = visibility_order(p, vf.geometry);
    frames.push_back(std::move(vf));
    if (progress) progress(f);
  }
  return frames;
}

}  // namespace sepia
