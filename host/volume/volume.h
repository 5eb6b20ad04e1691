// A 3D rectilinear grid of scalar voxels, the input of every renderer in host/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace sepia {

// Scalars are stored as uint16 whatever the source type: `bits` is 8 (values 0..255),
// 12 (0..4095) or 16 (0..65535). Voxel (x, y, z) is at data[x + nx * (y + ny * z)], x
// fastest. `spacing` is the voxel size along x, y, z in any unit (only ratios matter).
struct Volume {
  int nx = 0;
  int ny = 0;
  int nz = 0;
  int bits = 8;
  glm::dvec3 spacing{1.0, 1.0, 1.0};
  std::string name;
  std::vector<uint16_t> data;

  Volume() = default;
  Volume(int x, int y, int z, int b = 8)
      : nx(x), ny(y), nz(z), bits(b), data(static_cast<size_t>(x) * y * z, 0) {}

  size_t voxel_count() const { return static_cast<size_t>(nx) * ny * nz; }
  size_t index(int x, int y, int z) const {
    return static_cast<size_t>(x) + static_cast<size_t>(nx) * (y + static_cast<size_t>(ny) * z);
  }
  uint16_t& at(int x, int y, int z) { return data[index(x, y, z)]; }
  uint16_t at(int x, int y, int z) const { return data[index(x, y, z)]; }
  uint32_t max_value() const { return (1u << bits) - 1u; }
  glm::ivec3 dims() const { return {nx, ny, nz}; }
};

// Largest number of voxels any loader or generator accepts (2^31: 2 GiB of 8-bit data);
// larger headers are treated as corrupt.
constexpr uint64_t kMaxVoxels = uint64_t{1} << 31;

// Throws std::runtime_error naming `what` if the dimensions are zero, negative or absurd.
void check_volume_dims(int64_t nx, int64_t ny, int64_t nz, const std::string& what);

// A box of voxels [lo, hi) of a volume: a node's subvolume, or the whole volume.
struct VoxelBox {
  glm::ivec3 lo{0};
  glm::ivec3 hi{0};  // exclusive
};

inline VoxelBox whole_volume(glm::ivec3 dims) { return {glm::ivec3(0), dims}; }

// The axis-aligned sub-box [lo, hi) of a volume (a copy; spacing and bits kept).
Volume extract_subvolume(const Volume& v, glm::ivec3 lo, glm::ivec3 hi);

}  // namespace sepia
