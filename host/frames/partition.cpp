#include "partition.h"

#include <algorithm>
#include <stdexcept>

namespace sepia {

Partition make_partition(glm::ivec3 dims, const PartitionSpec& spec) {
  if (spec.nodes < 1) throw std::invalid_argument("partition: node count must be at least 1");
  Partition p;
  if (spec.kind == PartitionKind::Slabs) {
    p.grid = glm::ivec3(1, 1, spec.nodes);
  } else {
    std::vector<int> primes;
    int n = spec.nodes;
    for (int f = 2; f * f <= n; ++f)
      while (n % f == 0) {
        primes.push_back(f);
        n /= f;
      }
    if (n > 1) primes.push_back(n);
    std::sort(primes.rbegin(), primes.rend());
    for (int f : primes) {
      int best = 0;
      for (int a = 1; a < 3; ++a)
        if (static_cast<double>(dims[a]) / p.grid[a] >
            static_cast<double>(dims[best]) / p.grid[best])
          best = a;
      p.grid[best] *= f;
    }
  }
  for (int a = 0; a < 3; ++a)
    if (p.grid[a] > dims[a])
      throw std::invalid_argument("partition: " + std::to_string(spec.nodes) + " " +
                                  to_string(spec.kind) + " need " + std::to_string(p.grid[a]) +
                                  " cells along an axis of only " + std::to_string(dims[a]) +
                                  " voxels");
  auto cut = [&](int a, int c) {
    return static_cast<int>(static_cast<int64_t>(dims[a]) * c / p.grid[a]);
  };
  for (int z = 0; z < p.grid.z; ++z)
    for (int y = 0; y < p.grid.y; ++y)
      for (int x = 0; x < p.grid.x; ++x)
        p.boxes.push_back({glm::ivec3(cut(0, x), cut(1, y), cut(2, z)),
                           glm::ivec3(cut(0, x + 1), cut(1, y + 1), cut(2, z + 1))});
  return p;
}

PartitionKind parse_partition_kind(const std::string& s) {
  if (s == "slabs") return PartitionKind::Slabs;
  if (s == "bricks") return PartitionKind::Bricks;
  throw std::invalid_argument("unknown partition '" + s + "' (valid: slabs, bricks)");
}

std::string to_string(PartitionKind k) { return k == PartitionKind::Slabs ? "slabs" : "bricks"; }

std::vector<int> visibility_order(const Partition& p, const FrameGeometry& g) {
  const glm::dvec3 d = g.ray_dir_object;
  std::vector<int> order;
  order.reserve(p.boxes.size());
  for (int zi = 0; zi < p.grid.z; ++zi) {
    const int z = d.z >= 0 ? zi : p.grid.z - 1 - zi;
    for (int yi = 0; yi < p.grid.y; ++yi) {
      const int y = d.y >= 0 ? yi : p.grid.y - 1 - yi;
      for (int xi = 0; xi < p.grid.x; ++xi) {
        const int x = d.x >= 0 ? xi : p.grid.x - 1 - xi;
        order.push_back(x + p.grid.x * (y + p.grid.y * z));
      }
    }
  }
  return order;
}

}  // namespace sepia
