#include "sim_mismatch.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "golden_blend.h"

namespace sepia {

void MismatchLocator::tile_sent(int board, const TilePtr& tile, const TileLeft& left) {
  const std::lock_guard<std::mutex> lock(mu_);
  sent_.push_back(Sent{board, tile, left});
}

void MismatchLocator::forget(int frame) {
  const std::lock_guard<std::mutex> lock(mu_);
  sent_.erase(std::remove_if(sent_.begin(), sent_.end(),
                             [frame](const Sent& s) { return s.tile->frame == frame; }),
              sent_.end());
}

size_t MismatchLocator::held_tiles() const {
  const std::lock_guard<std::mutex> lock(mu_);
  return sent_.size();
}

Mismatch MismatchLocator::locate(const ClusterFrame& cf, const ImageWide& sbp,
                                 const ImageWide& golden, const std::vector<uint32_t>& depth,
                                 const std::vector<uint32_t>& golden_depth) const {
  const std::lock_guard<std::mutex> lock(mu_);
  const TileGrid& g = cf.scene.grid;
  const unsigned bits = golden.bits;
  Mismatch m;
  m.frame = cf.scene.frame;
  m.stages = static_cast<int>(cf.stages.size());
  m.bits = bits;
  m.depth = cf.scene.depth;
  auto at_pixel = [&](int id, size_t i) {
    const int tw = g.tile_width(id);
    m.tile = id;
    m.pixel_index = static_cast<int>(i);
    m.x = g.x0(id) + static_cast<int>(i) % tw;
    m.y = g.y0(id) + static_cast<int>(i) / tw;
  };
  // This frame's tiles, by board and tile id.
  std::map<int, std::map<int, const Sent*>> by_board;
  for (const Sent& x : sent_) {
    if (x.tile->frame == m.frame) by_board[x.board][x.tile->tile_id] = &x;
  }
  // The golden stream after each stage, by tile id, as golden_compose_sbp_wide defines it:
  // a tile starts as the first stage's local tile that touches it (a tile one stream has
  // passes as src), and each later stage touching it blends in with plan.op on its side.
  // A tile the stage does not touch passes through it unchanged. In a depth frame each
  // pixel carries its depth (golden::blend_depth); elsewhere the depths stay empty.
  struct Stream {
    std::vector<uint64_t> px;
    std::vector<uint32_t> z;
  };
  std::map<int, Stream> acc;
  for (size_t k = 0; k < cf.stages.size(); ++k) {
    const PipelineStage& s = cf.stages[k];
    const NodeBasePlane& bp = cf.scene.nodes.at(static_cast<size_t>(s.node));
    for (int id : s.local_tiles) {
      Stream local{bp_tile_words(bp, g, id),
                   m.depth ? bp_tile_depth(bp, g, id) : std::vector<uint32_t>{}};
      const auto [it, first] = acc.try_emplace(id);
      if (first) {
        it->second = std::move(local);
        continue;
      }
      Stream& a = it->second;
      for (size_t i = 0; i < local.px.size(); ++i) {
        if (m.depth) {
          const golden::DepthPixel l{local.px[i], local.z[i]}, st{a.px[i], a.z[i]};
          const golden::DepthPixel o = cf.plan.local_front
                                           ? golden::blend_depth(cf.plan.op, l, st, bits)
                                           : golden::blend_depth(cf.plan.op, st, l, bits);
          a.px[i] = o.rgba;
          a.z[i] = o.depth;
          continue;
        }
        a.px[i] = cf.plan.local_front ? golden::blend(cf.plan.op, local.px[i], a.px[i], bits)
                                      : golden::blend(cf.plan.op, a.px[i], local.px[i], bits);
      }
    }
    const auto board_it = by_board.find(s.node);
    if (board_it == by_board.end()) continue;  // a board no tap saw
    for (const auto& [id, want] : acc) {       // ascending: the order the board sends them
      const auto t = board_it->second.find(id);
      if (t == board_it->second.end()) continue;
      const std::vector<uint64_t>& got = t->second->tile->px;
      const std::vector<uint32_t>& got_z = t->second->tile->z;
      for (size_t i = 0; i < want.px.size(); ++i) {
        const uint64_t actual = i < got.size() ? got[i] : 0;
        const uint32_t actual_z = i < got_z.size() ? got_z[i] : 0;
        if (actual == want.px[i] && (!m.depth || actual_z == want.z[i])) continue;
        at_pixel(id, i);
        m.board = s.node;
        m.stage = static_cast<int>(k);
        m.expected = want.px[i];
        m.actual = actual;
        if (m.depth) {
          m.expected_depth = want.z[i];
          m.actual_depth = actual_z;
        }
        m.cycle = t->second->left.cycle;
        m.time_ps =
            static_cast<uint64_t>(t->second->left.time / sc_core::sc_time(1, sc_core::SC_PS));
        return m;
      }
    }
  }
  // Every board's output was right (or none was seen): the display's SBP is what differs.
  auto z_at = [](const std::vector<uint32_t>& z, size_t p) { return p < z.size() ? z[p] : 0u; };
  for (size_t p = 0; p < golden.px.size(); ++p) {
    if (p < sbp.px.size() && sbp.px[p] == golden.px[p] &&
        (!m.depth || z_at(depth, p) == z_at(golden_depth, p)))
      continue;
    const int x = static_cast<int>(p) % g.width, y = static_cast<int>(p) / g.width;
    const int id = (y / g.tile_size) * g.cols() + x / g.tile_size;
    at_pixel(id, static_cast<size_t>((y - g.y0(id)) * g.tile_width(id) + (x - g.x0(id))));
    m.expected = golden.px[p];
    m.actual = p < sbp.px.size() ? sbp.px[p] : 0;
    if (m.depth) {
      m.expected_depth = z_at(golden_depth, p);
      m.actual_depth = z_at(depth, p);
    }
    break;
  }
  return m;
}

nlohmann::json to_json(const std::optional<Mismatch>& m) {
  if (!m) return nullptr;
  nlohmann::json j;
  j["frame"] = m->frame;
  j["board"] = m->board >= 0 ? nlohmann::json(m->board) : nlohmann::json(nullptr);
  j["stage"] = m->board >= 0 ? nlohmann::json(m->stage) : nlohmann::json(nullptr);
  j["tile"] = m->tile;
  j["pixel"] = {m->x, m->y};
  j["pixel_index"] = m->pixel_index;
  j["channel_bits"] = m->bits;
  if (m->depth) {
    j["expected_depth"] = m->expected_depth;
    j["actual_depth"] = m->actual_depth;
  }
  j["expected"] = m->expected;
  j["actual"] = m->actual;
  j["cycle"] = m->board >= 0 ? nlohmann::json(m->cycle) : nlohmann::json(nullptr);
  j["time_ns"] = m->board >= 0 ? nlohmann::json(static_cast<double>(m->time_ps) * 1e-3)
                               : nlohmann::json(nullptr);
  j["time_ps"] = m->board >= 0 ? nlohmann::json(m->time_ps) : nlohmann::json(nullptr);
  return j;
}

std::string describe(const Mismatch& m) {
  auto rgba = [&m](uint64_t p) {
    char s[64];
    std::snprintf(s, sizeof s, "rgba(%u,%u,%u,%u)", golden::channel(p, 0, m.bits),
                  golden::channel(p, 1, m.bits), golden::channel(p, 2, m.bits),
                  golden::channel(p, 3, m.bits));
    return std::string(s) + (m.bits == 8 ? "" : " at " + std::to_string(m.bits) + " bits");
  };
  char where[160];
  std::snprintf(where, sizeof where, "tile %d, pixel (%d, %d) (index %d in the tile)", m.tile, m.x,
                m.y, m.pixel_index);
  const auto z = [&m](uint32_t d) {
    return m.depth ? " at depth " + std::to_string(d) : std::string();
  };
  const std::string values = "expected " + rgba(m.expected) + z(m.expected_depth) + ", got " +
                             rgba(m.actual) + z(m.actual_depth);
  if (m.board < 0) {
    return std::string(
               "every board's output matches its stage's golden output; the display's "
               "SBP differs first at ") +
           where + ": " + values;
  }
  char left[160];
  std::snprintf(left, sizeof left, "; the tile left board %d at its cycle %llu, %llu ps simulated",
                m.board, static_cast<unsigned long long>(m.cycle),
                static_cast<unsigned long long>(m.time_ps));
  return "first divergence at board " + std::to_string(m.board) + " (stage " +
         std::to_string(m.stage + 1) + " of " + std::to_string(m.stages) + "), " + where + ": " +
         values + left;
}

}  // namespace sepia
