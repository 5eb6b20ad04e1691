#include "volume.h"

#include <stdexcept>

namespace sepia {

void check_volume_dims(int64_t nx, int64_t ny, int64_t nz, const std::string& what) {
  if (nx <= 0 || ny <= 0 || nz <= 0) {
    throw std::runtime_error(what + ": bad volume dimensions " + std::to_string(nx) + "x" +
                             std::to_string(ny) + "x" + std::to_string(nz) +
                             " (every dimension must be at least 1)");
  }
  constexpr int64_t kMaxDim = 1 << 16;
  if (nx > kMaxDim || ny > kMaxDim || nz > kMaxDim ||
      static_cast<uint64_t>(nx) * static_cast<uint64_t>(ny) * static_cast<uint64_t>(nz) >
          kMaxVoxels) {
    throw std::runtime_error(what + ": absurd volume dimensions " + std::to_string(nx) + "x" +
                             std::to_string(ny) + "x" + std::to_string(nz) +
                             " (limit 65536 a side and 2^31 voxels)");
  }
}

Volume extract_subvolume(const Volume& v, glm::ivec3 lo, glm::ivec3 hi) {
  if (glm::any(glm::lessThan(lo, glm::ivec3(0))) || glm::any(glm::greaterThan(hi, v.dims())) ||
      glm::any(glm::lessThanEqual(hi, lo))) {
    throw std::runtime_error("extract_subvolume: box outside the volume or empty");
  }
  Volume out(hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, v.bits);
  out.spacing = v.spacing;
  out.name = v.name;
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) out.at(x - lo.x, y - lo.y, z - lo.z) = v.at(x, y, z);
  return out;
}

}  // namespace sepia
