#include "golden_board.h"

#include <stdexcept>

namespace sepia::golden {

std::vector<uint64_t> depth_words(const std::vector<uint64_t>& px, const std::vector<uint32_t>& z) {
  if (px.size() != z.size()) throw std::invalid_argument("depth_words: a depth a pixel");
  std::vector<uint64_t> w(2 * px.size());
  for (size_t k = 0; k < px.size(); ++k) {
    w[2 * k] = px[k];
    w[2 * k + 1] = z[k] & kDepthFar;
  }
  return w;
}

void split_depth_words(const std::vector<uint64_t>& words, std::vector<uint64_t>* px,
                       std::vector<uint32_t>* z) {
  if (words.size() % 2) throw std::invalid_argument("split_depth_words: an odd count of words");
  px->resize(words.size() / 2);
  z->resize(words.size() / 2);
  for (size_t k = 0; k < px->size(); ++k) {
    (*px)[k] = words[2 * k];
    (*z)[k] = static_cast<uint32_t>(words[2 * k + 1]) & kDepthFar;
  }
}

BoardResult board_frame(const BoardFrameConfig& cfg, const std::vector<BoardTile>& net,
                        const std::vector<BoardTile>& local, unsigned width) {
  BoardResult r;
  size_t i = 0, j = 0;
  unsigned net_taken = 0, loc_taken = 0;
  bool net_seen = false, loc_seen = false;
  uint16_t last_net = 0, last_loc = 0;
  auto emit = [&](uint16_t tile, const BoardTile* src, const BoardTile* dst, BlendOp op) {
    BoardTile t;
    t.frame = cfg.frame;
    t.tile = tile;
    t.px.resize(cfg.tile_words);
    if (cfg.depth && dst) {  // colour and depth words in pairs
      for (size_t k = 0; k + 1 < t.px.size(); k += 2) {
        const DepthPixel o =
            blend_depth(op, {src->px[k], static_cast<uint32_t>(src->px[k + 1]) & kDepthFar},
                        {dst->px[k], static_cast<uint32_t>(dst->px[k + 1]) & kDepthFar}, width);
        t.px[k] = o.rgba;
        t.px[k + 1] = o.depth;
      }
      r.out.push_back(std::move(t));
      return;
    }
    for (size_t k = 0; k < t.px.size(); ++k)
      t.px[k] = blend(op, src->px[k], dst ? dst->px[k] : 0, width);
    r.out.push_back(std::move(t));
  };
  for (;;) {
    const bool net_done = net_taken == cfg.net_tiles;
    const bool loc_done = loc_taken == cfg.local_tiles;
    const BoardTile* n = i < net.size() ? &net[i] : nullptr;
    const BoardTile* l = j < local.size() && !loc_done ? &local[j] : nullptr;
    if (n && static_cast<int32_t>(n->frame - cfg.frame) < 0) {
      ++r.counts.stale;
      ++i;
      continue;
    }
    const bool n_cur = n && n->frame == cfg.frame;
    if (n_cur && (net_done || n->tile >= cfg.tile_ids || (net_seen && n->tile <= last_net))) {
      ++r.counts.net_bad;
      ++i;
      continue;
    }
    if (l && (l->tile >= cfg.tile_ids || (loc_seen && l->tile <= last_loc))) {
      ++r.counts.local_bad;
      ++j;
      continue;
    }
    const BoardTile* nn = n_cur ? n : nullptr;
    auto take_net = [&] {
      ++net_taken;
      net_seen = true;
      last_net = nn->tile;
      ++i;
    };
    auto take_loc = [&] {
      ++loc_taken;
      loc_seen = true;
      last_loc = l->tile;
      ++j;
    };
    if (nn && l && nn->tile == l->tile) {
      const BoardTile* s = cfg.local_front ? l : nn;
      const BoardTile* d = cfg.local_front ? nn : l;
      emit(nn->tile, s, d, cfg.op);
      ++r.counts.blended;
      take_net();
      take_loc();
    } else if (nn && (l ? nn->tile < l->tile : loc_done)) {
      emit(nn->tile, nn, nullptr, BlendOp::kSrc);
      ++r.counts.pass_net;
      take_net();
    } else if (l && (nn || net_done)) {
      emit(l->tile, l, nullptr, BlendOp::kSrc);
      ++r.counts.pass_local;
      take_loc();
    } else {
      break;
    }
  }
  r.done = net_taken == cfg.net_tiles && loc_taken == cfg.local_tiles;
  return r;
}

}  // namespace sepia::golden
