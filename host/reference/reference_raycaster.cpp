#include "reference_raycaster.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "classified_volume.h"

namespace sepia {

ImageRgbaF reference_render(const Volume& v, const TransferFunction& tf,
                            const ShadingParams& shading, const ViewParams& view, int width,
                            int height, const ReferenceOptions& opt) {
  const FrameGeometry g = factorize(v.dims(), v.spacing, view, width, height);
  const glm::dvec3 inv_spacing = 1.0 / g.spacing;
  // Shaded, premultiplied voxels in double, padded by one zero voxel on every side.
  const int px = v.nx + 2, py = v.ny + 2, pz = v.nz + 2;
  std::vector<glm::dvec4> vox(static_cast<size_t>(px) * py * pz, glm::dvec4(0.0));
  auto pidx = [&](int x, int y, int z) {
    return static_cast<size_t>(x + 1) +
           static_cast<size_t>(px) * ((y + 1) + static_cast<size_t>(py) * (z + 1));
  };
  parallel_tasks(v.nz, opt.threads, nullptr, [&](int z) {
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) {
        const glm::dvec4 e(tf.lut[tf_index(v.at(x, y, z), v.bits)]);
        if (e.a <= 0.0) continue;
        const glm::dvec3 grad = central_difference_gradient(v, x, y, z, inv_spacing);
        const double a = classified_alpha(v, tf, x, y, z, grad);
        if (a <= 0.0) continue;
        const double gl = glm::length(grad);
        const glm::dvec3 n = gl > 0.0 ? g.world_to_eye * (-grad / gl) : glm::dvec3(0.0);
        const glm::dvec2 f = phong_factors(n, shading);
        const glm::dvec3 c = glm::min(glm::dvec3(e) * f.x + f.y, glm::dvec3(1.0));
        vox[pidx(x, y, z)] = glm::dvec4(c * a, a);
      }
  });
  auto sample = [&](const glm::dvec3& p) {
    const glm::dvec3 f = glm::floor(p);
    const glm::ivec3 i(f);
    const glm::dvec3 w = p - f;
    glm::dvec4 acc(0.0);
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int x = i.x + dx, y = i.y + dy, z = i.z + dz;
          if (x < -1 || y < -1 || z < -1 || x > v.nx || y > v.ny || z > v.nz) continue;
          const double wt = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
          acc += wt * vox[pidx(x, y, z)];
        }
    return acc;
  };
  const glm::dmat4 inv = glm::inverse(g.object_to_image);
  // Eye z is a length in world units, so a unit of z along the ray is one unit of length.
  const glm::dvec3 dir = glm::dvec3(inv * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  const glm::dvec3 lo(-1.0), hi = glm::dvec3(v.dims());
  const double step = opt.step;
  ImageRgbaF out(width, height);
  parallel_tasks(height, opt.threads, nullptr, [&](int y) {
      for (int x = 0; x < width; ++x) {
        const glm::dvec3 o = glm::dvec3(inv * glm::dvec4(x + 0.5, y + 0.5, 0.0, 1.0));
        double t0 = -1e30, t1 = 1e30;
        for (int a = 0; a < 3; ++a) {
          if (dir[a] == 0.0) {
            if (o[a] <= lo[a] || o[a] >= hi[a]) t0 = 1e30;
            continue;
          }
          double ta = (lo[a] - o[a]) / dir[a], tb = (hi[a] - o[a]) / dir[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        glm::dvec4 acc(0.0);
        for (double t = t0 + 0.5 * step; t < t1; t += step) {
          const glm::dvec4 s = sample(o + t * dir);
          if (s.a <= 0.0) continue;
          const double as = 1.0 - std::pow(1.0 - std::min(s.a, 1.0), step);
          acc += (1.0 - acc.a) * as * glm::dvec4(glm::dvec3(s) / s.a, 1.0);
          if (acc.a >= opt.termination) break;
        }
        out.at(x, y) = glm::vec4(acc);
      }
  });
  return out;
}

}  // namespace sepia
