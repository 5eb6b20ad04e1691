// A volume classified once (transfer function, gradient normals) and stored, like
// VolPack's classified volumes, in three slice orders, one per principal axis, each with
// the runs of non-transparent voxels of every voxel row for empty-space skipping.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "transfer_function.h"
#include "volume.h"
#include "worker_pool.h"  // resolve_threads

namespace sepia {

// 8 bytes: 12-bit opacity per unit length (0..4095 = 0..1, after gradient modulation),
// 8-bit unpremultiplied colour, and the gradient direction octahedrally encoded in 7+7
// bits (kNoNormal where the gradient vanishes).
struct ClassifiedVoxel {
  uint16_t alpha = 0;
  uint16_t normal = 0;
  uint8_t r = 0, g = 0, b = 0, pad = 0;
};

constexpr int kNormalBits = 7;
constexpr int kNormalCodes = 1 << (2 * kNormalBits);
// the code after the last normal's, so that a code indexes a table of kNormalCodes + 1
// entries (the renderer's shade table) without a test a voxel
constexpr uint16_t kNoNormal = kNormalCodes;

uint16_t encode_normal(const glm::dvec3& n);  // any non-zero vector
glm::dvec3 decode_normal(uint16_t code);      // unit vector, or 0 for kNoNormal

// A run of non-transparent voxels [begin, end) along i (only the runs are stored, as in
// VolPack's run-length-encoded volumes). A run bridges gaps of up to kRunBridge transparent
// voxels, which it stores (as zero opacity): a frame visits every run of the volume, and a
// visit costs more than shading two voxels (on brainsmall, half its runs are one voxel
// apart). 4 bytes, as VolPack keeps a byte a run length: a frame is bound by its memory
// accesses, and reads every run of the volume's slices in front of the opaque pixels (it
// read 560 KB of 16-byte runs a brainsmall frame for 230 KB of voxels). A run's voxels
// are not addressed by the run: they follow their row's first voxel, the runs before them
// in the row first (ClassifiedAxis::row_first_voxel), which whoever walks a row's runs adds
// up as it goes.
constexpr int kRunBridge = 2;
struct VoxelRun {
  uint16_t begin, end;
};
// what 16-bit run ends and 32-bit voxel offsets hold; classify() refuses larger volumes
constexpr int kMaxRowVoxels = 0xffff;
constexpr uint64_t kMaxPackedVoxels = 0xffffffffull;

// Slice order for principal axis c: i = (c+1)%3, j = (c+2)%3, k = c.
struct ClassifiedAxis {
  glm::ivec3 n{0};                      // (ni, nj, nk)
  std::vector<uint32_t> row_first_run;  // row j + nj * k: runs [first[row], first[row+1])
  // row j + nj * k: its runs' voxels are packed[first[row] .. first[row+1]), run by run
  std::vector<uint32_t> row_first_voxel;
  std::vector<VoxelRun> runs;
  std::vector<ClassifiedVoxel> packed;
};

struct ClassifiedVolume {
  glm::ivec3 dims{0};
  glm::dvec3 spacing{1.0};  // normalized, smallest component 1
  std::array<ClassifiedAxis, 3> axes;
};

// Classifies every voxel: opacity and colour from the table, opacity times the gradient
// modulation if the table asks for it, normal from central differences. Multithreaded.
// Throws std::length_error if a dimension exceeds kMaxRowVoxels or the volume has more
// than kMaxPackedVoxels voxels (above kMaxVoxels: no loader makes such a volume).
ClassifiedVolume classify(const Volume& v, const TransferFunction& tf, int threads = 0);

// Opacity per unit length of voxel (x, y, z) in double precision (table, gradient
// modulation, minimum opacity), exactly as classify() computes it before quantization.
double classified_alpha(const Volume& v, const TransferFunction& tf, int x, int y, int z,
                        const glm::dvec3& gradient);

}  // namespace sepia
