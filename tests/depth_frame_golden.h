// The golden board for a depth frame (operator kDepth; /work contract "depth across the
// network", rtl/README.md): each pixel is two words, its colour word then its depth word
// (depth in bits [23:0]). golden::board_frame gives the merge (which tiles blend, which
// pass, the counts: the operator plays no part in it); run with op src and with op dst it
// gives each blended tile's src and dst words (a tile passed alone is the same in both),
// and golden::blend_depth then gives each pixel, colour and depth. So the depth compare,
// its tie rule (src wins) and the word format are golden_blend.h's, not this file's.
#pragma once

#include <cstdint>
#include <vector>

#include "golden_blend.h"
#include "golden_board.h"

namespace sepia::test {

constexpr uint32_t kDepthMask = 0xFFFFFF;

inline golden::BoardResult depth_board_frame(const golden::BoardFrameConfig& cfg,
                                             const std::vector<golden::BoardTile>& net,
                                             const std::vector<golden::BoardTile>& local,
                                             unsigned width) {
  golden::BoardFrameConfig c = cfg;
  c.op = golden::BlendOp::kSrc;
  golden::BoardResult r = golden::board_frame(c, net, local, width);
  c.op = golden::BlendOp::kDst;
  const golden::BoardResult d = golden::board_frame(c, net, local, width);
  for (size_t i = 0; i < r.out.size(); ++i) {
    std::vector<uint64_t>& s = r.out[i].px;
    for (size_t k = 0; k + 1 < s.size(); k += 2) {
      const golden::DepthPixel src{s[k], static_cast<uint32_t>(s[k + 1]) & kDepthMask};
      const golden::DepthPixel dst{d.out[i].px[k],
                                   static_cast<uint32_t>(d.out[i].px[k + 1]) & kDepthMask};
      const golden::DepthPixel o = golden::blend_depth(golden::BlendOp::kDepth, src, dst, width);
      s[k] = o.rgba;
      s[k + 1] = o.depth;
    }
  }
  return r;
}

}  // namespace sepia::test
