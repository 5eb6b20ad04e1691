#include "classified_volume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "shading.h"

namespace sepia {

namespace {

// The octahedral map's fold of the lower hemisphere (z < 0) onto the square's corners.
std::pair<double, double> octahedral_fold(double px, double py) {
  return {(1.0 - std::abs(py)) * (px >= 0.0 ? 1.0 : -1.0),
          (1.0 - std::abs(px)) * (py >= 0.0 ? 1.0 : -1.0)};
}

}  // namespace

uint16_t encode_normal(const glm::dvec3& n) {
  const double l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 0.0)) return kNoNormal;
  double px = n.x / l1, py = n.y / l1;
  if (n.z < 0.0) std::tie(px, py) = octahedral_fold(px, py);
  constexpr double kMax = (1 << kNormalBits) - 1;
  const int qx = static_cast<int>(std::lround((px * 0.5 + 0.5) * kMax));
  const int qy = static_cast<int>(std::lround((py * 0.5 + 0.5) * kMax));
  return static_cast<uint16_t>(qx | (qy << kNormalBits));
}

glm::dvec3 decode_normal(uint16_t code) {
  if (code == kNoNormal) return glm::dvec3(0.0);
  constexpr double kMax = (1 << kNormalBits) - 1;
  const double px = (code & ((1 << kNormalBits) - 1)) / kMax * 2.0 - 1.0;
  const double py = (code >> kNormalBits) / kMax * 2.0 - 1.0;
  glm::dvec3 n(px, py, 1.0 - std::abs(px) - std::abs(py));
  if (n.z < 0.0) std::tie(n.x, n.y) = octahedral_fold(px, py);
  return glm::normalize(n);
}

double classified_alpha(const Volume& v, const TransferFunction& tf, int x, int y, int z,
                        const glm::dvec3& gradient) {
  double a = tf.lut[tf_index(v.at(x, y, z), v.bits)].a;
  if (tf.gradient_modulation) {
    const double gm = glm::length(gradient);
    a *= std::clamp((gm - tf.gradient_low) / (tf.gradient_high - tf.gradient_low), 0.0, 1.0);
  }
  return a < tf.min_opacity ? 0.0 : a;
}

ClassifiedVolume classify(const Volume& v, const TransferFunction& tf, int threads) {
  if (std::max({v.nx, v.ny, v.nz}) > kMaxRowVoxels)
    throw std::length_error("classify: a dimension of " + std::to_string(std::max({v.nx, v.ny, v.nz})) +
                            " voxels is more than the " + std::to_string(kMaxRowVoxels) +
                            " a voxel row's runs hold");
  if (v.voxel_count() > kMaxPackedVoxels)
    throw std::length_error("classify: " + std::to_string(v.voxel_count()) +
                            " voxels is more than the " + std::to_string(kMaxPackedVoxels) +
                            " a slice order's 32-bit voxel offsets hold");
  ClassifiedVolume cv;
  cv.dims = v.dims();
  cv.spacing = normalized_spacing(v.spacing);
  const glm::dvec3 inv_spacing = 1.0 / cv.spacing;
  std::vector<ClassifiedVoxel> obj(v.voxel_count());
  parallel_tasks(v.nz, threads, nullptr, [&](int z) {
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) {
        const glm::vec4 e = tf.lut[tf_index(v.at(x, y, z), v.bits)];
        ClassifiedVoxel& c = obj[v.index(x, y, z)];
        if (e.a <= 0.0f) continue;
        const glm::dvec3 g = central_difference_gradient(v, x, y, z, inv_spacing);
        const double a = classified_alpha(v, tf, x, y, z, g);
        c.alpha = static_cast<uint16_t>(std::lround(a * 4095.0));
        if (c.alpha == 0) continue;
        c.normal = encode_normal(-g);
        c.r = static_cast<uint8_t>(std::lround(e.r * 255.0f));
        c.g = static_cast<uint8_t>(std::lround(e.g * 255.0f));
        c.b = static_cast<uint8_t>(std::lround(e.b * 255.0f));
      }
  });
  for (int c = 0; c < 3; ++c) {
    const glm::ivec3 perm((c + 1) % 3, (c + 2) % 3, c);
    ClassifiedAxis& ax = cv.axes[c];
    ax.n = glm::ivec3(cv.dims[perm[0]], cv.dims[perm[1]], cv.dims[perm[2]]);
    const size_t stride[3] = {1, static_cast<size_t>(v.nx), static_cast<size_t>(v.nx) * v.ny};
    const size_t si = stride[perm[0]], sj = stride[perm[1]], sk = stride[perm[2]];
    const size_t rows = static_cast<size_t>(ax.n.y) * ax.n.z;
    ax.row_first_run.assign(rows + 1, 0);
    ax.row_first_voxel.assign(rows + 1, 0);
    ax.runs.clear();
    ax.packed.clear();
    for (int k = 0; k < ax.n.z; ++k)
      for (int j = 0; j < ax.n.y; ++j) {
        const size_t row = static_cast<size_t>(j) + static_cast<size_t>(ax.n.y) * k;
        ax.row_first_run[row] = static_cast<uint32_t>(ax.runs.size());
        ax.row_first_voxel[row] = static_cast<uint32_t>(ax.packed.size());
        const ClassifiedVoxel* src = obj.data() + j * sj + k * sk;
        int i = 0;
        while (i < ax.n.x) {
          while (i < ax.n.x && src[i * si].alpha == 0) ++i;
          if (i == ax.n.x) break;
          const int b = i;
          for (;;) {
            while (i < ax.n.x && src[i * si].alpha != 0) ax.packed.push_back(src[i++ * si]);
            // a gap of up to kRunBridge transparent voxels joins the run (stored as such)
            int gap = 0;
            while (gap <= kRunBridge && i + gap < ax.n.x && src[(i + gap) * si].alpha == 0) ++gap;
            if (gap > kRunBridge || i + gap == ax.n.x) break;
            for (; gap > 0; --gap) ax.packed.push_back(src[i++ * si]);
          }
          ax.runs.push_back({static_cast<uint16_t>(b), static_cast<uint16_t>(i)});
        }
      }
    ax.row_first_run[rows] = static_cast<uint32_t>(ax.runs.size());
    ax.row_first_voxel[rows] = static_cast<uint32_t>(ax.packed.size());
  }
  return cv;
}

}  // namespace sepia
