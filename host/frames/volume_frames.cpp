#include "volume_frames.h"

namespace sepia {

namespace {

// A node's iso plane as its base plane: cropped to the box of its rays that hit (the rest is
// colour 0 at kDepthFar, what pads its tiles: the depth compare's identity), colour and
// depth alike. A hit's colour is opaque and a miss's is 0, so the colour's content box is
// the hits'.
NodeBasePlane iso_base_plane(const IsoPlane& p, unsigned bits, uint64_t samples) {
  NodeBasePlane bp;
  if (p.wide.empty()) {
    bp = crop_to_content(p.rgba, samples);
  } else {
    ImageWide w(p.rgba.width, p.rgba.height, bits);
    w.px = p.wide;
    bp = crop_to_content(w, samples);
  }
  bp.depth.resize(bp.img.px.size());
  for (int y = 0; y < bp.img.height; ++y) {
    for (int x = 0; x < bp.img.width; ++x) {
      bp.depth[static_cast<size_t>(y) * bp.img.width + x] =
          p.depth[static_cast<size_t>(bp.y0 + y) * p.rgba.width + bp.x0 + x];
    }
  }
  return bp;
}

}  // namespace

ViewParams orbit_view(const OrbitSpec& orbit, int f) {
  ViewParams v = orbit.first_view;
  v.yaw_deg += orbit.orbit_deg * f;
  return v;
}

VolumeFrame render_volume_frame(const PreparedScene& scene, const Partition& p,
                                const ViewParams& view, int frame, const RenderSettings& rs,
                                int tile_size, const std::vector<bool>* renders) {
  // The nodes to render, as a partition of their boxes alone.
  auto rendered = [&](size_t n) { return !renders || renders->at(n); };
  Partition mine{p.grid, {}};
  for (size_t n = 0; n < p.boxes.size(); ++n) {
    if (rendered(n)) mine.boxes.push_back(p.boxes[n]);
  }
  VolumeFrame vf;
  vf.view = view;
  vf.composite = rs.composite;
  vf.geometry = factorize(scene, vf.view, rs);
  vf.scene.frame = frame;
  vf.scene.grid = TileGrid{vf.geometry.sbp_width, vf.geometry.sbp_height, tile_size};
  vf.scene.channel_bits = rs.channel_bits;
  // Iso: each node's isosurface with its depths, a depth frame. Else at 8 bits the
  // renderer's own RGBA8; wider, its float render quantized to the width.
  const bool iso = rs.composite == Composite::Iso;
  vf.scene.depth = iso;
  std::vector<IsoPlane> isos;
  std::vector<ImageRgba8> sbps;
  std::vector<ImageWide> wide;
  if (iso) {
    isos = render_node_isos(scene, vf.geometry, mine, rs);
  } else if (rs.channel_bits == 8) {
    sbps = render_node_sbps(scene, vf.geometry, mine, rs);
  } else {
    wide = render_node_sbps_wide(scene, vf.geometry, mine, rs);
  }
  for (size_t n = 0, k = 0; n < p.boxes.size(); ++n) {
    if (!rendered(n)) {
      vf.scene.nodes.emplace_back();
      continue;
    }
    // The VolumePro resamples every voxel of its subvolume once per frame.
    const glm::ivec3 size = p.boxes[n].hi - p.boxes[n].lo;
    const uint64_t samples =
        static_cast<uint64_t>(size.x) * size.y * size.z * static_cast<uint64_t>(rs.supersample);
    vf.scene.nodes.push_back(
        iso ? iso_base_plane(isos[k], rs.channel_bits, samples)
        : rs.channel_bits == 8
            ? crop_to_content(sbps[k], samples, composite_identity(rs.composite))
            : crop_to_content(wide[k], samples, composite_identity(rs.composite, rs.channel_bits)));
    ++k;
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
