#include "golden_sbp.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "golden_blend.h"
#include "golden_board.h"

namespace sepia {

int TileGrid::tile_width(int id) const { return std::min(tile_size, width - x0(id)); }
int TileGrid::tile_height(int id) const { return std::min(tile_size, height - y0(id)); }

std::vector<int> tiles_touched(const NodeBasePlane& bp, const TileGrid& grid) {
  std::vector<int> ids;
  if (bp.img.width <= 0 || bp.img.height <= 0) return ids;
  const int x_lo = std::max(bp.x0, 0), y_lo = std::max(bp.y0, 0);
  const int x_hi = std::min(bp.x0 + bp.img.width, grid.width) - 1;
  const int y_hi = std::min(bp.y0 + bp.img.height, grid.height) - 1;
  if (x_hi < x_lo || y_hi < y_lo) return ids;
  for (int ty = y_lo / grid.tile_size; ty <= y_hi / grid.tile_size; ++ty) {
    for (int tx = x_lo / grid.tile_size; tx <= x_hi / grid.tile_size; ++tx) {
      ids.push_back(ty * grid.cols() + tx);
    }
  }
  return ids;
}

std::vector<int> active_tiles(const FrameScene& scene) {
  std::set<int> ids;
  for (const auto& bp : scene.nodes) {
    for (int id : tiles_touched(bp, scene.grid)) ids.insert(id);
  }
  return {ids.begin(), ids.end()};
}

namespace {

// Tile `id` of a node's base plane, each pixel pixel(bx, by) of the BP, `empty` outside it.
template <class Px, class Pixel>
std::vector<Px> bp_tile(const NodeBasePlane& bp, const TileGrid& grid, int id, Px empty,
                        Pixel pixel) {
  const int tw = grid.tile_width(id), th = grid.tile_height(id);
  const int tx0 = grid.x0(id), ty0 = grid.y0(id);
  std::vector<Px> px(static_cast<size_t>(tw) * th, empty);
  for (int y = 0; y < th; ++y) {
    const int by = ty0 + y - bp.y0;
    if (by < 0 || by >= bp.img.height) continue;
    for (int x = 0; x < tw; ++x) {
      const int bx = tx0 + x - bp.x0;
      if (bx >= 0 && bx < bp.img.width) px[static_cast<size_t>(y) * tw + x] = pixel(bx, by);
    }
  }
  return px;
}

}  // namespace

std::vector<uint32_t> bp_tile_pixels(const NodeBasePlane& bp, const TileGrid& grid, int id) {
  return bp_tile(bp, grid, id, static_cast<uint32_t>(bp.empty),
                 [&](int x, int y) { return bp.img.at(x, y); });
}

std::vector<uint64_t> bp_tile_words(const NodeBasePlane& bp, const TileGrid& grid, int id) {
  return bp_tile(bp, grid, id, bp.empty, [&](int x, int y) { return bp_pixel(bp, x, y); });
}

std::vector<uint32_t> bp_tile_depth(const NodeBasePlane& bp, const TileGrid& grid, int id) {
  return bp_tile(bp, grid, id, golden::kDepthFar, [&](int x, int y) {
    return bp.depth.empty() ? 0u : bp.depth[static_cast<size_t>(y) * bp.img.width + x];
  });
}

namespace {

void check_depth_frame(const FrameScene& scene, const PipelinePlan& plan, const char* who) {
  if (scene.depth && plan.op != golden::BlendOp::kDepth) {
    throw std::invalid_argument(std::string(who) + ": a depth frame's operator is depth, not " +
                                golden::blend_op_name(plan.op));
  }
}

}  // namespace

uint32_t to_rgba8(uint64_t px, unsigned bits) {
  if (bits == 8) return static_cast<uint32_t>(px);
  const uint32_t m = golden::channel_max(bits);
  uint32_t c[4];
  for (int k = 0; k < 4; ++k) c[k] = (golden::channel(px, k, bits) * 255u + m / 2) / m;
  return pack_rgba8(c[0], c[1], c[2], c[3]);
}

ImageRgba8 to_rgba8(const ImageWide& img) {
  ImageRgba8 out(img.width, img.height);
  for (size_t i = 0; i < img.px.size(); ++i) out.px[i] = to_rgba8(img.px[i], img.bits);
  return out;
}

ImageWide to_wide(const ImageRgba8& img) {
  ImageWide out(img.width, img.height, 8);
  std::copy(img.px.begin(), img.px.end(), out.px.begin());
  return out;
}

std::vector<PipelineStage> plan_stages(const FrameScene& scene, const PipelinePlan& plan) {
  std::vector<PipelineStage> stages;
  std::set<int> carried;
  for (size_t k = 0; k < plan.chain.size(); ++k) {
    PipelineStage s;
    s.node = plan.chain[k];
    s.net_tiles.assign(carried.begin(), carried.end());
    s.local_tiles = tiles_touched(scene.nodes.at(static_cast<size_t>(s.node)), scene.grid);
    s.next_hop = k + 1 < plan.chain.size() ? plan.chain[k + 1] : -1;
    carried.insert(s.local_tiles.begin(), s.local_tiles.end());
    stages.push_back(std::move(s));
  }
  return stages;
}

ImageRgba8 golden_board_pipeline(const FrameScene& scene, const PipelinePlan& plan) {
  return to_rgba8(golden_board_pipeline_wide(scene, plan));
}

ImageWide golden_board_pipeline_wide(const FrameScene& scene, const PipelinePlan& plan,
                                     std::vector<uint32_t>* depth) {
  check_depth_frame(scene, plan, "golden_board_pipeline");
  const TileGrid& g = scene.grid;
  const unsigned bits = scene.channel_bits;
  const size_t pixels = static_cast<size_t>(g.tile_size) * g.tile_size;
  const size_t words = scene.depth ? 2 * pixels : pixels;  // a depth frame: two a pixel
  if (g.count() > 0xffff || words > 0xffff) {
    throw std::invalid_argument(
        "golden_board_pipeline: more tiles or tile pixels than a board's 16-bit CSRs hold");
  }
  // An edge tile padded to the full tile the boards take: the operators are per pixel and
  // the padding is cut off again at the paste, so its value (transparent) never reaches the
  // SBP, whatever the operator's identity.
  auto padded = [&](std::vector<uint64_t> px) {
    std::vector<uint64_t> w(words, 0);
    std::copy(px.begin(), px.end(), w.begin());
    return w;
  };
  std::vector<golden::BoardTile> stream;
  for (const PipelineStage& s : plan_stages(scene, plan)) {
    const NodeBasePlane& bp = scene.nodes.at(static_cast<size_t>(s.node));
    std::vector<golden::BoardTile> local;
    for (int id : s.local_tiles) {
      std::vector<uint64_t> px = bp_tile_words(bp, g, id);
      if (scene.depth) {
        // The padding past an edge tile's pixels is cut off at the paste, whatever it is.
        px.resize(pixels, 0);
        std::vector<uint32_t> z = bp_tile_depth(bp, g, id);
        z.resize(pixels, golden::kDepthFar);
        px = golden::depth_words(px, z);
      }
      local.push_back({static_cast<uint32_t>(scene.frame), static_cast<uint16_t>(id), padded(px)});
    }
    golden::BoardFrameConfig cfg;
    cfg.op = plan.op;
    cfg.local_front = plan.local_front;
    cfg.depth = scene.depth;
    cfg.frame = static_cast<uint32_t>(scene.frame);
    cfg.tile_words = static_cast<uint16_t>(words);
    cfg.tile_ids = static_cast<uint16_t>(g.count());
    cfg.net_tiles = static_cast<uint16_t>(s.net_tiles.size());
    cfg.local_tiles = static_cast<uint16_t>(s.local_tiles.size());
    golden::BoardResult r = golden::board_frame(cfg, stream, local, bits);
    if (!r.done) throw std::logic_error("golden_board_pipeline: a stage did not finish");
    stream = std::move(r.out);
  }
  ImageWide sbp(g.width, g.height, bits, 0);
  if (depth) {
    depth->assign(scene.depth ? sbp.px.size() : 0, golden::kDepthFar);
  }
  for (const golden::BoardTile& t : stream) {
    const size_t n = static_cast<size_t>(g.tile_width(t.tile)) * g.tile_height(t.tile);
    std::vector<uint64_t> px = t.px;
    std::vector<uint32_t> z;
    if (scene.depth) golden::split_depth_words(t.px, &px, &z);
    paste_tile_pixels(sbp, g, t.tile, std::vector<uint64_t>(px.begin(), px.begin() + n));
    if (depth && scene.depth)
      paste_tile_depth(*depth, g, t.tile, std::vector<uint32_t>(z.begin(), z.begin() + n));
  }
  return sbp;
}

ImageRgba8 golden_compose_sbp(const FrameScene& scene, const PipelinePlan& plan) {
  return to_rgba8(golden_compose_sbp_wide(scene, plan));
}

ImageWide golden_compose_sbp_wide(const FrameScene& scene, const PipelinePlan& plan,
                                  std::vector<uint32_t>* depth) {
  check_depth_frame(scene, plan, "golden_compose_sbp");
  const TileGrid& g = scene.grid;
  const unsigned bits = scene.channel_bits;
  if (!valid_channel_bits(bits)) {
    throw std::invalid_argument("golden_compose_sbp: channel width " + std::to_string(bits) +
                                " is not 8, 12 or 16");
  }
  ImageWide sbp(g.width, g.height, bits, 0);
  std::vector<uint8_t> started(sbp.px.size(), 0);  // a node's tile has reached the pixel
  // A depth frame's depths: no surface where no node's tile reaches.
  std::vector<uint32_t> zbuf(scene.depth ? sbp.px.size() : 0, golden::kDepthFar);
  const golden::BlendOp op = plan.op;
  auto blend = [op, bits](uint64_t src, uint64_t dst) {
    return op == golden::BlendOp::kOver ? golden::over(src, dst, bits)
                                        : golden::blend(op, src, dst, bits);
  };
  for (int n : plan.chain) {
    const NodeBasePlane& bp = scene.nodes.at(static_cast<size_t>(n));
    if (bp.img.width <= 0 || bp.img.height <= 0) continue;
    // The BP's pixels in the SBP, then the whole tiles they fall in.
    const int x_lo = std::max(bp.x0, 0), y_lo = std::max(bp.y0, 0);
    const int x_hi = std::min(bp.x0 + bp.img.width, g.width) - 1;
    const int y_hi = std::min(bp.y0 + bp.img.height, g.height) - 1;
    if (x_hi < x_lo || y_hi < y_lo) continue;
    const int tx0 = x_lo / g.tile_size * g.tile_size, ty0 = y_lo / g.tile_size * g.tile_size;
    const int tx1 = std::min((x_hi / g.tile_size + 1) * g.tile_size, g.width);
    const int ty1 = std::min((y_hi / g.tile_size + 1) * g.tile_size, g.height);
    for (int sy = ty0; sy < ty1; ++sy) {
      for (int sx = tx0; sx < tx1; ++sx) {
        const bool in = sx >= x_lo && sx <= x_hi && sy >= y_lo && sy <= y_hi;
        const uint64_t v = in ? bp_pixel(bp, sx - bp.x0, sy - bp.y0) : bp.empty;
        const size_t i = static_cast<size_t>(sy) * g.width + sx;
        uint64_t& acc = sbp.px[i];
        if (scene.depth) {
          const size_t bi = static_cast<size_t>(sy - bp.y0) * bp.img.width + (sx - bp.x0);
          const uint32_t vz = !in ? golden::kDepthFar : bp.depth.empty() ? 0u : bp.depth[bi];
          const golden::DepthPixel mine{v, vz};
          if (!started[i]) {
            acc = v;
            zbuf[i] = vz;
            started[i] = 1;
          } else {
            const golden::DepthPixel stream{acc, zbuf[i]};
            const golden::DepthPixel o = plan.local_front
                                             ? golden::blend_depth(op, mine, stream, bits)
                                             : golden::blend_depth(op, stream, mine, bits);
            acc = o.rgba;
            zbuf[i] = o.depth;
          }
          continue;
        }
        if (!started[i]) {
          acc = v;  // the first stream's tile passes the board unchanged
          started[i] = 1;
        } else {
          acc = plan.local_front ? blend(v, acc) : blend(acc, v);
        }
      }
    }
  }
  if (depth) *depth = std::move(zbuf);
  return sbp;
}

void paste_tile_pixels(ImageRgba8& sbp, const TileGrid& grid, int id,
                       const std::vector<uint32_t>& px) {
  const int tw = grid.tile_width(id), th = grid.tile_height(id);
  for (int y = 0; y < th; ++y) {
    for (int x = 0; x < tw; ++x) {
      sbp.at(grid.x0(id) + x, grid.y0(id) + y) = px[static_cast<size_t>(y) * tw + x];
    }
  }
}

void paste_tile_pixels(ImageWide& sbp, const TileGrid& grid, int id,
                       const std::vector<uint64_t>& px) {
  const int tw = grid.tile_width(id), th = grid.tile_height(id);
  for (int y = 0; y < th; ++y) {
    for (int x = 0; x < tw; ++x) {
      sbp.at(grid.x0(id) + x, grid.y0(id) + y) = px[static_cast<size_t>(y) * tw + x];
    }
  }
}

void paste_tile_depth(std::vector<uint32_t>& sbp_depth, const TileGrid& grid, int id,
                      const std::vector<uint32_t>& z) {
  const int tw = grid.tile_width(id), th = grid.tile_height(id);
  for (int y = 0; y < th; ++y) {
    for (int x = 0; x < tw; ++x) {
      sbp_depth[static_cast<size_t>(grid.y0(id) + y) * grid.width + grid.x0(id) + x] =
          z[static_cast<size_t>(y) * tw + x];
    }
  }
}

}  // namespace sepia
