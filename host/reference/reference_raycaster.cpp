#include "reference_raycaster.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "classified_volume.h"

namespace sepia {

namespace {

// Shaded, premultiplied voxels in double, padded by one zero voxel on every side, and
// their trilinear interpolation.
struct Grid {
  int nx, ny, nz, px, py, pz;
  std::vector<glm::dvec4> vox;
  size_t pidx(int x, int y, int z) const {
    return static_cast<size_t>(x + 1) +
           static_cast<size_t>(px) * ((y + 1) + static_cast<size_t>(py) * (z + 1));
  }
  glm::dvec4 sample(const glm::dvec3& p) const {
    const glm::dvec3 f = glm::floor(p);
    if (!(f.x >= -2 && f.y >= -2 && f.z >= -2 && f.x <= nx && f.y <= ny && f.z <= nz))
      return glm::dvec4(0.0);  // outside the padded grid (also: no int overflow)
    const glm::ivec3 i(f);
    const glm::dvec3 w = p - f;
    glm::dvec4 acc(0.0);
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int x = i.x + dx, y = i.y + dy, z = i.z + dz;
          if (x < -1 || y < -1 || z < -1 || x > nx || y > ny || z > nz) continue;
          const double wt = (dx ? w.x : 1 - w.x) * (dy ? w.y : 1 - w.y) * (dz ? w.z : 1 - w.z);
          acc += wt * vox[pidx(x, y, z)];
        }
    return acc;
  }
};

Grid make_grid(const Volume& v, const TransferFunction& tf, const ShadingParams& shading,
               const FrameGeometry& g, int threads) {
  const glm::dvec3 inv_spacing = 1.0 / g.spacing;
  Grid gr{v.nx, v.ny, v.nz, v.nx + 2, v.ny + 2, v.nz + 2, {}};
  gr.vox.assign(static_cast<size_t>(gr.px) * gr.py * gr.pz, glm::dvec4(0.0));
  parallel_tasks(v.nz, threads, nullptr, [&](int z) {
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
        gr.vox[gr.pidx(x, y, z)] = glm::dvec4(c * a, a);
      }
  });
  return gr;
}

// Mip / Minip of the samples at(m) for the sample planes m in [-s, n s): (value, any
// sample counted); Minip starts at 1 (its identity).
template <class At>
std::pair<glm::dvec4, bool> extremum(const ReferenceOptions& opt, int nc, At at) {
  const int ss = std::max(1, opt.supersample);
  const bool mip = opt.composite == Composite::Mip;
  glm::dvec4 acc(mip ? 0.0 : 1.0);
  bool any = false;
  for (int m = -ss; m < nc * ss; ++m) {
    const glm::dvec4 s = at(static_cast<double>(m) / ss);
    if (mip) {
      acc = glm::max(acc, s);
      any = true;
    } else if (s.a > 0.0 && s.a >= opt.minip_threshold) {
      acc = glm::min(acc, s);
      any = true;
    }
  }
  return {acc, any};
}

// Iso: the first sample at(m / s) of alpha >= iso_threshold, front to back over the planes
// m in [-s, n s) (increasing m when k_increasing): (colour, m), or (0, none).
template <class At>
std::pair<glm::dvec4, std::optional<int>> first_hit(const ReferenceOptions& opt, int nc,
                                                    bool k_increasing, At at) {
  const int ss = std::max(1, opt.supersample);
  const int count = (nc + 1) * ss;
  for (int step = 0; step < count; ++step) {
    const int m = k_increasing ? -ss + step : nc * ss - 1 - step;
    const glm::dvec4 s = at(static_cast<double>(m) / ss);
    if (s.a > 0.0 && s.a >= opt.iso_threshold)
      return {glm::dvec4(glm::min(glm::dvec3(s) / s.a, glm::dvec3(1.0)), 1.0), m};
  }
  return {glm::dvec4(0.0), std::nullopt};
}

}  // namespace

ImageRgbaF reference_render(const Volume& v, const TransferFunction& tf,
                            const ShadingParams& shading, const ViewParams& view, int width,
                            int height, const ReferenceOptions& opt) {
  const FrameGeometry g = factorize(v.dims(), v.spacing, view, width, height);
  const Grid grid = make_grid(v, tf, shading, g, opt.threads);
  auto sample = [&](const glm::dvec3& p) { return grid.sample(p); };
  const glm::dmat4 inv = glm::inverse(g.object_to_image);
  // Eye z is a length in world units, so a unit of z along the ray is one unit of length.
  const glm::dvec3 dir = glm::dvec3(inv * glm::dvec4(0.0, 0.0, -1.0, 0.0));
  const glm::dvec3 lo(-1.0), hi = glm::dvec3(v.dims());
  const double step = opt.step;
  ImageRgbaF out(width, height);
  if (opt.composite != Composite::Over) {
    const int c = g.axis;
    parallel_tasks(height, opt.threads, nullptr, [&](int y) {
      for (int x = 0; x < width; ++x) {
        const glm::dvec3 o = glm::dvec3(inv * glm::dvec4(x + 0.5, y + 0.5, 0.0, 1.0));
        // the ray's crossing with the plane of object coordinate c = z
        const auto at = [&](double z) { return sample(o + ((z - o[c]) / dir[c]) * dir); };
        if (opt.composite == Composite::Iso) {
          out.at(x, y) = glm::vec4(first_hit(opt, v.dims()[c], g.k_increasing, at).first);
          continue;
        }
        const auto r = extremum(opt, v.dims()[c], at);
        out.at(x, y) = r.second ? glm::vec4(r.first) : glm::vec4(0.0f);
      }
    });
    return out;
  }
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

namespace sepia {

ImageRgbaF reference_sbp(const Volume& v, const TransferFunction& tf, const ShadingParams& shading,
                         const FrameGeometry& g, const ReferenceOptions& opt,
                         std::vector<uint32_t>* depth) {
  if (opt.composite == Composite::Over)
    throw std::invalid_argument("reference_sbp: mip, minip or iso only");
  if (g.dims != v.dims())
    throw std::invalid_argument("reference_sbp: geometry is for another volume");
  const Grid grid = make_grid(v, tf, shading, g, opt.threads);
  ImageRgbaF out(g.sbp_width, g.sbp_height);
  const bool iso = opt.composite == Composite::Iso;
  if (iso && depth) depth->assign(out.px.size(), kIsoFar);
  parallel_tasks(g.sbp_height, opt.threads, nullptr, [&](int y) {
    for (int x = 0; x < g.sbp_width; ++x) {
      const auto at = [&](double k) {
        const glm::dvec3 ijk(x - (g.shear_i * k + g.trans_i), y - (g.shear_j * k + g.trans_j), k);
        glm::dvec3 p;
        for (int t = 0; t < 3; ++t) p[g.perm[t]] = ijk[t];
        return grid.sample(p);
      };
      if (iso) {
        const auto h = first_hit(opt, g.dims[g.axis], g.k_increasing, at);
        out.at(x, y) = glm::vec4(h.first);
        if (depth && h.second)
          (*depth)[static_cast<size_t>(y) * g.sbp_width + x] =
              iso_depth(g, std::max(1, opt.supersample), *h.second);
        continue;
      }
      const auto r = extremum(opt, g.dims[g.axis], at);
      out.at(x, y) = glm::vec4(r.first);  // Minip without samples: the identity, 1
    }
  });
  return out;
}

}  // namespace sepia
