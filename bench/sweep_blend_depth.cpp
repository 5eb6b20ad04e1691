// Sweep 2 of scripts/sweep.sh: how deep a blending pipeline each channel width survives.
// A column of translucent fog, 48 x 48 x 1024 voxels, seen along its length and split into
// N slabs, N = 1 .. 1024, so that every ray crosses all N stages (bricks of a cube would
// put only a few stages on any one ray). Each node's base plane is rendered in float,
// quantized to W bits and composed with the golden operator at W bits in visibility order
// (what an N-stage Sepia-2 pipeline of width W computes); the result, rounded to 8 bits,
// against the float one-volume base plane rounded to 8 bits (through 16).
// CSV on stdout:  nodes,width,psnr_db,max_abs_err
#include <cmath>
#include <cstdio>
#include <vector>

#include "golden_blend.h"
#include "scene_render.h"

using namespace sepia;

namespace {

std::vector<uint64_t> quantize(const ImageRgbaF& img, unsigned w) {
  const double m = golden::channel_max(w);
  std::vector<uint64_t> out(img.px.size());
  for (size_t i = 0; i < img.px.size(); ++i) {
    const glm::vec4 p = glm::clamp(img.px[i], 0.0f, 1.0f);
    auto q = [&](float v) { return static_cast<uint32_t>(std::lround(v * m)); };
    const uint32_t a = q(p.a);
    out[i] = golden::pack(std::min(q(p.r), a), std::min(q(p.g), a), std::min(q(p.b), a), a, w);
  }
  return out;
}

ImageRgba8 to8(const std::vector<uint64_t>& px, int width, int height, unsigned w) {
  ImageRgba8 out(width, height);
  const double m = golden::channel_max(w);
  for (size_t i = 0; i < px.size(); ++i) {
    uint32_t c[4];
    for (int k = 0; k < 4; ++k) {
      c[k] = static_cast<uint32_t>(std::lround(golden::channel(px[i], k, w) * 255.0 / m));
    }
    out.px[i] = pack_rgba8(c[0], c[1], c[2], c[3]);
  }
  return out;
}

// Density varies across and along the column, so colour and opacity vary per sample.
Volume fog_column() {
  Volume v(48, 48, 1024);
  for (int z = 0; z < v.nz; ++z) {
    for (int y = 0; y < v.ny; ++y) {
      for (int x = 0; x < v.nx; ++x) {
        const double r = std::hypot(x - 23.5, y - 23.5) / 24.0;
        const double d = r < 1.0 ? (1.0 - r) * (0.6 + 0.4 * std::sin(z * 0.05 + x * 0.2)) : 0.0;
        v.at(x, y, z) = static_cast<uint16_t>(std::lround(255.0 * d));
      }
    }
  }
  return v;
}

}  // namespace

int main() {
  RenderSettings rs;
  rs.image_width = rs.image_height = 96;
  rs.early_termination = 1.0;  // every node sees its whole ray: only blending differs
  rs.shading = false;
  // Opacity about 0.003 a voxel: some 95% over the whole column, a fraction of an 8-bit
  // LSB a slab.
  const TransferFunction tf = make_piecewise_linear(
      {{0.0, {0.0, 0.0, 0.0, 0.0}}, {0.3, {0.9, 0.5, 0.2, 0.002}}, {1.0, {0.3, 0.6, 1.0, 0.006}}});
  const PreparedScene scene = prepare_scene(fog_column(), tf, rs);
  const ViewParams view{0.0, 0.0};
  const FrameGeometry g = factorize(scene, view, rs);
  const ShearWarpOptions opt = shear_warp_options(rs);
  const ImageRgbaF whole =
      render_sbp_float(scene.classified, g, whole_volume(g.dims), scene.shading, opt);
  const ImageRgba8 truth = to8(quantize(whole, 16), whole.width, whole.height, 16);
  std::printf("nodes,width,psnr_db,max_abs_err\n");
  for (int nodes = 1; nodes <= 1024; nodes *= 2) {
    const Partition p = make_partition(scene.volume.dims(), {PartitionKind::Slabs, nodes});
    const std::vector<int> order = visibility_order(p, g);
    std::vector<ImageRgbaF> parts;
    for (const VoxelBox& b : p.boxes) {
      parts.push_back(render_sbp_float(scene.classified, g, b, scene.shading, opt));
    }
    for (unsigned w : {8u, 12u, 16u}) {
      std::vector<uint64_t> acc(whole.px.size(), 0);
      for (int n : order) {
        const auto q = quantize(parts[static_cast<size_t>(n)], w);
        for (size_t i = 0; i < acc.size(); ++i) acc[i] = golden::over(acc[i], q[i], w);
      }
      const ImageRgba8 img = to8(acc, whole.width, whole.height, w);
      std::printf("%d,%u,%.3f,%d\n", nodes, w, psnr(img, truth), max_abs_diff(img, truth));
      std::fflush(stdout);
    }
  }
  return 0;
}
