// Chart 2's composition in one process, with no cluster: scripts/sweep_blend_depth.sh
// holds sepia-sim's figures (the same scene through the simulated cluster) to these.
// Chart 2's fog column (fog_column.h), seen along its length and split into N slabs,
// N = 1 .. 1024, so that every ray crosses all N stages. Each node's base plane is
// rendered in float, quantized to W bits (quantize_sbp, as sepia-sim --channel-bits W)
// and composed with the golden operator at W bits in visibility order (what an N-stage
// Sepia-2 pipeline of width W computes); the result, rounded to 8 bits, against the float
// one-volume base plane quantized to 16 bits and rounded to 8 (sbp_accuracy).
// CSV on stdout:  nodes,width,psnr_db,max_abs_err
#include <cstdio>
#include <vector>

#include "fog_column.h"
#include "golden_blend.h"

using namespace sepia;

int main() {
  RenderSettings rs;
  rs.image_width = rs.image_height = 96;
  rs.early_termination = 1.0;  // every node sees its whole ray: only blending differs
  rs.shading = false;
  rs.threads = 1;
  const PreparedScene scene =
      prepare_scene(fog_column_volume(), fog_column_transfer_function(), rs);
  const ViewParams view{0.0, 0.0};
  const FrameGeometry g = factorize(scene, view, rs);
  const ShearWarpOptions opt = shear_warp_options(rs);
  const ImageRgba8 truth = float_truth_sbp(scene, g, rs);
  std::printf("nodes,width,psnr_db,max_abs_err\n");
  for (int nodes = 1; nodes <= 1024; nodes *= 2) {
    const Partition p = make_partition(scene.volume.dims(), {PartitionKind::Slabs, nodes});
    const std::vector<int> order = visibility_order(p, g);
    std::vector<ImageRgbaF> parts;
    for (const VoxelBox& b : p.boxes) {
      parts.push_back(render_sbp_float(scene.classified, g, b, scene.shading, opt));
    }
    for (unsigned w : {8u, 12u, 16u}) {
      ImageWide acc(truth.width, truth.height, w, 0);
      for (int n : order) {
        const ImageWide q = quantize_sbp(parts[static_cast<size_t>(n)], w);
        for (size_t i = 0; i < acc.px.size(); ++i) acc.px[i] = golden::over(acc.px[i], q.px[i], w);
      }
      const SbpAccuracy a = sbp_accuracy(to_rgba8(acc), truth);
      std::printf("%d,%u,%.3f,%d\n", nodes, w, a.psnr_db, a.max_abs_err);
      std::fflush(stdout);
    }
  }
  return 0;
}
