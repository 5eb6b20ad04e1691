// Static partition of a volume into one axis-aligned subvolume per node, the visibility
// order of the subvolumes for a view, and the composition of their SBPs.
#pragma once

#include <string>
#include <vector>

#include "golden_compose.h"
#include "image.h"
#include "shear_warp.h"
#include "shear_warp_renderer.h"

namespace sepia {

enum class PartitionKind { Slabs, Bricks };

struct PartitionSpec {
  PartitionKind kind = PartitionKind::Slabs;
  int nodes = 1;
};

// Node n's box is boxes[n]; grid cell (x, y, z) is node x + grid.x * (y + grid.y * z).
// Slabs cut the volume along z; bricks factor the node count into a grid, each prime
// factor (largest first) going to the axis whose bricks are currently longest. Cuts are
// at floor(dim * c / cells), so boxes differ in size by at most one voxel.
struct Partition {
  glm::ivec3 grid{1};
  std::vector<VoxelBox> boxes;
};

// Throws std::invalid_argument if nodes < 1 or a grid axis would get empty boxes.
Partition make_partition(glm::ivec3 dims, const PartitionSpec& spec);

// "slabs" or "bricks"; throws std::invalid_argument naming the valid values otherwise.
PartitionKind parse_partition_kind(const std::string& s);
std::string to_string(PartitionKind k);

// Node indices front to back for the frame's view (parallel projection): nested loops
// over the grid axes, each running in the direction the rays travel along that axis.
std::vector<int> visibility_order(const Partition& p, const FrameGeometry& g);

// Compose node SBPs with compose_front_to_back() from golden_compose.h (golden::over8)
// in this order.

}  // namespace sepia
