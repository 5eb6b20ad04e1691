#include "sim_rank_frames.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "byte_record.h"

namespace sepia {

std::vector<bool> nodes_of_rank(int nodes, const RankExchange& ranks) {
  std::vector<bool> mine(static_cast<size_t>(nodes));
  for (int n = 0; n < nodes; ++n) {
    mine[static_cast<size_t>(n)] = owner_of(n, nodes, ranks.size()) == ranks.rank();
  }
  return mine;
}

void share_base_planes(FrameScene& scene, const std::vector<bool>& mine, RankExchange& ranks) {
  const int nodes = static_cast<int>(scene.nodes.size());
  if (static_cast<int>(mine.size()) != nodes) {
    throw std::logic_error("share_base_planes: a flag for each node");
  }
  ByteWriter shape, pixels;
  for (int n = 0; n < nodes; ++n) {
    if (!mine[static_cast<size_t>(n)]) continue;
    const NodeBasePlane& bp = scene.nodes[static_cast<size_t>(n)];
    shape.put<int32_t>(n);
    shape.put<int32_t>(bp.x0);
    shape.put<int32_t>(bp.y0);
    shape.put<int32_t>(bp.img.width);
    shape.put<int32_t>(bp.img.height);
    shape.put<uint64_t>(bp.samples);
    shape.put<uint64_t>(bp.empty);
    if (ranks.rank() != 0) {
      pixels.put_vec(bp.img.px);
      pixels.put_vec(bp.wide);
      pixels.put_vec(bp.depth);
    }
  }
  const std::vector<std::vector<uint8_t>> shapes = ranks.allgather(0, shape.bytes).bytes;
  // Rank 0 alone receives pixels, and sends none (it has its own).
  const std::vector<std::vector<uint8_t>> pix = ranks.gather(pixels.bytes);
  std::vector<int> filled(static_cast<size_t>(nodes), 0);
  for (int r = 0; r < ranks.size(); ++r) {
    if (r == ranks.rank()) continue;
    ByteReader rd(shapes.at(static_cast<size_t>(r)));
    std::unique_ptr<ByteReader> px;
    if (ranks.rank() == 0) px = std::make_unique<ByteReader>(pix.at(static_cast<size_t>(r)));
    while (!rd.done()) {
      const int n = rd.get<int32_t>();
      if (n < 0 || n >= nodes || mine[static_cast<size_t>(n)] || filled[static_cast<size_t>(n)]++) {
        throw std::logic_error("share_base_planes: rank " + std::to_string(r) + " sent node " +
                               std::to_string(n) + ", not its own or twice");
      }
      NodeBasePlane& bp = scene.nodes[static_cast<size_t>(n)];
      bp.x0 = rd.get<int32_t>();
      bp.y0 = rd.get<int32_t>();
      bp.img.width = rd.get<int32_t>();
      bp.img.height = rd.get<int32_t>();
      bp.samples = rd.get<uint64_t>();
      bp.empty = rd.get<uint64_t>();
      if (px) {
        bp.img.px = px->get_vec<uint32_t>();
        bp.wide = px->get_vec<uint64_t>();
        bp.depth = px->get_vec<uint32_t>();
        if (bp.img.px.size() != static_cast<size_t>(bp.img.width) * bp.img.height) {
          throw std::logic_error("share_base_planes: node " + std::to_string(n) +
                                 "'s pixels do not fill its rectangle");
        }
      }
    }
  }
  for (int n = 0; n < nodes; ++n) {
    if (!mine[static_cast<size_t>(n)] && !filled[static_cast<size_t>(n)]) {
      throw std::logic_error("share_base_planes: no rank sent node " + std::to_string(n));
    }
  }
}

}  // namespace sepia
