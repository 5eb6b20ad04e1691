// One frame as the boards see it, and its golden composition: each node's base plane (BP)
// at its offset in the common Superimage Base Plane (SBP), the front-to-back visibility
// order of the nodes, the tiling of the SBP, the pipeline's stages, and the two golden
// paths every fidelity level is held against. Plain values; no GLM, PNG or SystemC.
#pragma once

#include <cstdint>
#include <vector>

#include "golden_blend.h"
#include "image.h"

namespace sepia {

// Premultiplied RGBA at a channel width W of 8, 12 or 16 bits, each pixel a 64-bit word
// packed as the RTL's pixel bus and the link's payload words (golden::pack: channel c,
// 0 R .. 3 A, at bits [W*c + W-1 : W*c], the bits above 4W zero). At W = 8 a word's low
// 32 bits are ImageRgba8's pixel.
struct ImageWide {
  int width = 0, height = 0;
  unsigned bits = 8;
  std::vector<uint64_t> px;  // row-major
  ImageWide() = default;
  ImageWide(int w, int h, unsigned b, uint64_t fill = 0)
      : width(w), height(h), bits(b), px(static_cast<size_t>(w) * static_cast<size_t>(h), fill) {}
  uint64_t& at(int x, int y) { return px[static_cast<size_t>(y) * width + x]; }
  uint64_t at(int x, int y) const { return px[static_cast<size_t>(y) * width + x]; }
};

// The channel widths the boards are built at (rtl/CMakeLists.txt).
constexpr bool valid_channel_bits(unsigned bits) { return bits == 8 || bits == 12 || bits == 16; }

// Each channel of a W-bit pixel to 8 bits, rounded to nearest (c * 255 / M): the display's
// 8-bit image of a wider SBP. At W = 8 the pixels as they are.
uint32_t to_rgba8(uint64_t px, unsigned bits);
ImageRgba8 to_rgba8(const ImageWide& img);
ImageWide to_wide(const ImageRgba8& img);  // the same pixels at W = 8

// A node's rendered base plane: a rectangle of the SBP.
struct NodeBasePlane {
  int x0 = 0, y0 = 0;    // offset in the SBP
  ImageRgba8 img;        // premultiplied RGBA8; may be empty (0x0): the node sees nothing
  uint64_t samples = 0;  // resampled voxels, for the renderer's modeled time
  // At FrameScene::channel_bits > 8: the same pixels at that width (golden::pack words,
  // row-major, img's size), what the node DMAs and the boards blend; img then holds
  // them rounded to 8 bits (to_rgba8). Empty at 8 bits: img is the BP.
  std::vector<uint64_t> wide;
  // The BP's pixel where it has none (at the scene's width): what pads its tiles. 0,
  // transparent, the identity of over and max; all ones (white, opaque) for MINIP, min's
  // identity, so that a tile the BP only partly covers leaves the other nodes' pixels as
  // they are. Its low 32 bits are the 8-bit pixel (0 and all ones alike).
  uint64_t empty = 0;
  // A depth frame's (FrameScene::depth): each pixel's depth (golden::kDepthFar where the
  // ray met no surface, its colour then 0), row-major, img's size. Empty in other frames,
  // and in a depth frame every pixel at depth 0 (all tie: the front stream wins).
  std::vector<uint32_t> depth;
};
// A BP's pixel (x, y) at the scene's width.
inline uint64_t bp_pixel(const NodeBasePlane& bp, int x, int y) {
  const size_t i = static_cast<size_t>(y) * bp.img.width + x;
  return bp.wide.empty() ? bp.img.px[i] : bp.wide[i];
}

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
  // The boards' channel width (--channel-bits): 8, or 12 / 16 with every BP's `wide`.
  unsigned channel_bits = 8;
  // A depth frame: the boards z-composite (the plan's op must be golden::BlendOp::kDepth)
  // and every pixel travels as two words, its colour and its depth (golden::depth_words;
  // a packet's length field, the DMA and the board's TILE_WORDS count both). Where a BP
  // has no pixel its tiles are padded with colour 0 at depth kDepthFar, the compare's
  // identity, so the touched tiles alone give the whole composition.
  bool depth = false;
};

// The tile ids a BP touches, ascending.
std::vector<int> tiles_touched(const NodeBasePlane& bp, const TileGrid& grid);

// The SBP's active tiles: those any node touches, ascending. Only these are rendered,
// sent and blended; the rest of the SBP is transparent.
std::vector<int> active_tiles(const FrameScene& scene);

// Tile `id` of the BP, in SBP coordinates (bp.empty where the BP has no pixel).
std::vector<uint32_t> bp_tile_pixels(const NodeBasePlane& bp, const TileGrid& grid, int id);
// The same at the BP's width (bp_pixel): what its node DMAs to the board.
std::vector<uint64_t> bp_tile_words(const NodeBasePlane& bp, const TileGrid& grid, int id);

// The same tile's depths (a depth frame): the BP's (0 where it has pixels but no depth
// vector), golden::kDepthFar where it has no pixel.
std::vector<uint32_t> bp_tile_depth(const NodeBasePlane& bp, const TileGrid& grid, int id);

// The order in which the SBP stream visits the nodes, and on which side each node's BP
// goes. A switched network streams in visibility order with the local BP behind; a fixed
// daisy chain 0 -> N-1 can only do that when the visibility order is monotone (slabs),
// streaming back to front with the local BP in front when it is descending.
//
// The operator: each board computes op(src, dst) with src the stream in front (the local
// BP when local_front, else the incoming stream) and dst the one behind, so the result
// is a left fold front to back (switched, ascending chain: (v0 op v1) op v2 ...) or a
// right fold (descending chain: v0 op (v1 op v2) ...); the two agree for associative
// operators (over, over_reverse, add, max, min).
struct PipelinePlan {
  std::vector<int> chain;    // node ids in stream order
  bool local_front = false;  // every board: local in front of the incoming stream
  golden::BlendOp op = golden::BlendOp::kOver;
};

// A transparent pixel is op's identity on both sides (op(x, 0) == op(0, x) == x for every
// premultiplied x): then a tile only one stream has, which the board passes unchanged,
// is the same as that tile blended with a transparent one, and the touched tiles alone
// give the whole-SBP composition. True for over, over_reverse, xor, add, saturate and max;
// false for clear, src, dst, in, out, atop (and their reverses), min and depth, whose
// frames must send every SBP tile from every node (widen the BPs to the whole SBP) for
// the boards to compose every layer.
constexpr bool transparent_is_identity(golden::BlendOp op) {
  using golden::BlendOp;
  return op == BlendOp::kOver || op == BlendOp::kOverReverse || op == BlendOp::kXor ||
         op == BlendOp::kAdd || op == BlendOp::kSaturate || op == BlendOp::kMax;
}

// op(a, op(b, c)) == op(op(a, b), c) and op(a, b) == op(b, a) exactly: the result does not
// depend on the order of the nodes, so a plan may stream them in any order (max, min).
constexpr bool order_free(golden::BlendOp op) {
  return op == golden::BlendOp::kMax || op == golden::BlendOp::kMin;
}

// The operators a plan's boards run: the plan's op and src, the board's pass-through
// (bit k for golden::BlendOp k; what picks a board build, BoardDriver::build_ops).
constexpr uint32_t board_ops(golden::BlendOp op) {
  return (1u << static_cast<unsigned>(op)) | (1u << static_cast<unsigned>(golden::BlendOp::kSrc));
}

// One stage of the plan: what the node's board gets and where its result goes. The stream
// into stage k carries the tiles that stages 0..k-1 touch.
struct PipelineStage {
  int node = 0;
  std::vector<int> net_tiles;    // ascending: the tiles the network brings (none at the head)
  std::vector<int> local_tiles;  // ascending: the tiles the node's BP touches
  int next_hop = -1;             // the next stage's node; -1 after the last (the display)
};
std::vector<PipelineStage> plan_stages(const FrameScene& scene, const PipelinePlan& plan);

// The golden composition along the plan, pixel by pixel, as the boards define it: at a
// pixel, the composition starts with the first node in the chain whose BP touches the
// pixel's tile (its pixel, or bp.empty where the BP has none: the tile's padding), and
// each later node touching that tile blends in with plan.op at scene.channel_bits: acc = op(acc,
// bp) (local behind) or op(bp, acc) (local in front). Pixels of tiles no node touches are
// transparent (at depth kDepthFar in a depth frame; for MINIP that is where finish_sbp puts the
// identity too, so the finished SBP is min over every BP on the whole SBP, the one-volume SBP
// finished). For operators whose identity is transparent this is the composition of every BP over
// the whole SBP. The board path must match it bit for bit. At scene.channel_bits: the _wide form;
// the 8-bit one is for scenes at 8 bits (at a wider width it returns the wide result rounded to 8
// bits, to_rgba8). A depth frame (scene.depth; plan.op must be kDepth, else std::invalid_argument)
// blends each pixel with its depth (golden::blend_depth: the nearer wins, on a tie src) and, given
// `depth`, leaves the composed depth of every SBP pixel there (row-major; kDepthFar where no
// surface is); other frames leave it empty.
ImageRgba8 golden_compose_sbp(const FrameScene& scene, const PipelinePlan& plan);
ImageWide golden_compose_sbp_wide(const FrameScene& scene, const PipelinePlan& plan,
                                  std::vector<uint32_t>* depth = nullptr);

// The same frame made as the boards make it, with no time (fidelity `golden`): stage by
// stage, golden::board_frame merges the stream with the node's tiles (padded to full
// tiles, as the boards take them) using the operator table's plan.op at scene.channel_bits, and the
// last stage's tiles are pasted into the SBP. It shares no code with golden_compose_sbp
// but the rounding contract, so holding one against the other checks the tile merge,
// the stage lists, the padding and the operator.
// A depth frame's tiles carry two words a pixel (golden::BoardFrameConfig::depth) and
// `depth`, given, gets the SBP's depth as golden_compose_sbp_wide's.
ImageRgba8 golden_board_pipeline(const FrameScene& scene, const PipelinePlan& plan);
ImageWide golden_board_pipeline_wide(const FrameScene& scene, const PipelinePlan& plan,
                                     std::vector<uint32_t>* depth = nullptr);

// Writes a tile's pixels into an SBP image.
void paste_tile_pixels(ImageRgba8& sbp, const TileGrid& grid, int id,
                       const std::vector<uint32_t>& px);
void paste_tile_pixels(ImageWide& sbp, const TileGrid& grid, int id,
                       const std::vector<uint64_t>& px);
// A tile's depths into an SBP's (row-major, grid.width x grid.height).
void paste_tile_depth(std::vector<uint32_t>& sbp_depth, const TileGrid& grid, int id,
                      const std::vector<uint32_t>& z);

}  // namespace sepia
