// One frame as the boards see it, and its golden composition: each node's base plane (BP)
// at its offset in the common Superimage Base Plane (SBP), the front-to-back visibility
// order of the nodes, the tiling of the SBP, the pipeline's stages, and the two golden
// paths every fidelity level is held against. Plain values; no GLM, PNG or SystemC.
#pragma once

#include <cstdint>
#include <vector>

#include "image.h"

namespace sepia {

// A node's rendered base plane: a rectangle of the SBP.
struct NodeBasePlane {
  int x0 = 0, y0 = 0;    // offset in the SBP
  ImageRgba8 img;        // premultiplied RGBA8; may be empty (0x0): the node sees nothing
  uint64_t samples = 0;  // resampled voxels, for the renderer's modeled time
};

struct TileGrid {
  int width = 0, height = 0, tile_size = 32;
  int cols() const { return (width + tile_size - 1) / tile_size; }
  int rows() const { return (height + tile_size - 1) / tile_size; }
  int count() const { return cols() * rows(); }
  int x0(int id) const { return (id % cols()) * tile_size; }
  int y0(int id) const { return (id / cols()) * tile_size; }
  int tile_width(int id) const;
  int tile_height(int id) const;
};

struct FrameScene {
  int frame = 0;
  TileGrid grid;                     // the SBP and its tiles
  std::vector<NodeBasePlane> nodes;  // index = node id
  std::vector<int> order;            // node ids, front-most first
};

// The tile ids a BP touches, ascending.
std::vector<int> tiles_touched(const NodeBasePlane& bp, const TileGrid& grid);

// The SBP's active tiles: those any node touches, ascending. Only these are rendered,
// sent and blended; the rest of the SBP is transparent.
std::vector<int> active_tiles(const FrameScene& scene);

// Tile `id` of the BP, in SBP coordinates (transparent where the BP has no pixel).
std::vector<uint32_t> bp_tile_pixels(const NodeBasePlane& bp, const TileGrid& grid, int id);

// The order in which the SBP stream visits the nodes, and on which side each node's BP
// goes. A switched network streams in visibility order with the local BP behind; a fixed
// daisy chain 0 -> N-1 can only do that when the visibility order is monotone (slabs),
// streaming back to front with the local BP in front when it is descending.
struct PipelinePlan {
  std::vector<int> chain;    // node ids in stream order
  bool local_front = false;  // every board: local in front of the incoming stream
};

// One stage of the plan: what the node's board gets and where its result goes. The stream
// into stage k carries the tiles that stages 0..k-1 touch.
struct PipelineStage {
  int node = 0;
  std::vector<int> net_tiles;    // ascending: the tiles the network brings (none at the head)
  std::vector<int> local_tiles;  // ascending: the tiles the node's BP touches
  int next_hop = -1;             // the next stage's node; -1 after the last (the display)
};
std::vector<PipelineStage> plan_stages(const FrameScene& scene, const PipelinePlan& plan);

// The golden composition along the plan: acc = acc over bp (local behind) or bp over acc
// (local in front), node by node, with golden::over8, pixel by pixel over the whole SBP.
// The board path must match it bit for bit.
ImageRgba8 golden_compose_sbp(const FrameScene& scene, const PipelinePlan& plan);

// The same frame made as the boards make it, with no time (fidelity `golden`): stage by
// stage, golden::board_frame merges the stream with the node's tiles (padded to full
// tiles, as the boards take them) using the operator table's "over" at 8 bits, and the
// last stage's tiles are pasted into the SBP. It shares no code with golden_compose_sbp
// but the rounding contract, so holding one against the other checks the tile merge,
// the stage lists, the padding and the operator.
ImageRgba8 golden_board_pipeline(const FrameScene& scene, const PipelinePlan& plan);

// Writes a tile's pixels into an SBP image.
void paste_tile_pixels(ImageRgba8& sbp, const TileGrid& grid, int id,
                       const std::vector<uint32_t>& px);

}  // namespace sepia
