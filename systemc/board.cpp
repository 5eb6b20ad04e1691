#include "board.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "golden_blend.h"

namespace sepia {

Board::Board(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing)
    : sc_module(name),
      csr_in("csr_in"),
      timing_(timing),
      id_(id),
      net_(net),
      local_("local"),
      tx_("tx", kTxCredits) {
  SC_HAS_PROCESS(Board);
  SC_THREAD(run);
  SC_THREAD(transmit);
}

void Board::transmit() {
  for (;;) {
    Outgoing o = tx_.read();
    if (o.ready > sc_core::sc_time_stamp()) wait(o.ready - sc_core::sc_time_stamp());
    net_.send(id_, o.dst, std::move(o.tile));
  }
}

void Board::run() {
  for (;;) {
    const FrameConfigPtr cfg = csr_in.read();
    run_frame(*cfg);
  }
}

void BoardModel::run_frame(const FrameConfig& cfg) {
  // A full tile (edge tiles are padded) framed as a packet, one word a clock, through
  // receive and transmit; the blend streams the pixels through the core's pipeline.
  const uint64_t tile_words = static_cast<uint64_t>(cfg.tile_size) * cfg.tile_size;
  const uint64_t words = tile_words + timing_.packet_overhead_cycles;
  const sc_core::sc_time stream = timing_.clock_period * static_cast<double>(words);
  const sc_core::sc_time blend =
      timing_.clock_period * static_cast<double>(tile_words + timing_.pipeline_latency_cycles);
  size_t i = 0, j = 0;
  const size_t nn = cfg.net_tiles.size(), nl = cfg.local_tiles.size();
  while (i < nn || j < nl) {
    const int id_net = i < nn ? cfg.net_tiles[i] : INT32_MAX;
    const int id_loc = j < nl ? cfg.local_tiles[j] : INT32_MAX;
    TilePtr out;
    if (id_net == id_loc) {
      const TilePtr net = take_net(cfg.frame, id_net);
      const TilePtr loc = take_local(cfg.frame, id_loc);
      if (net->px.size() != loc->px.size()) {
        SC_REPORT_ERROR(
            name(), ("tile " + std::to_string(id_net) + " of frame " + std::to_string(cfg.frame) +
                     ": network and local tiles differ in size")
                        .c_str());
        return;
      }
      const auto& front = cfg.local_front ? loc->px : net->px;
      const auto& back = cfg.local_front ? net->px : loc->px;
      auto t = std::make_shared<Tile>();
      t->frame = cfg.frame;
      t->tile_id = id_net;
      t->px.resize(front.size());
      for (size_t k = 0; k < front.size(); ++k) t->px[k] = golden::over8(front[k], back[k]);
      out = t;
      ++i;
      ++j;
    } else if (id_net < id_loc) {
      out = take_net(cfg.frame, id_net);
      ++i;
    } else {
      out = take_local(cfg.frame, id_loc);
      ++j;
    }
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const sc_core::sc_time rx_end = std::max(now, rx_free_) + stream;
    const sc_core::sc_time blend_end = std::max(rx_end, blend_free_) + blend;
    const sc_core::sc_time tx_end = std::max(blend_end, tx_free_) + stream;
    rx_free_ = rx_end;
    blend_free_ = blend_end;
    tx_free_ = tx_end;
    cycles_ += words;
    wait(rx_end - now);
    send(cfg, std::move(out), tx_end);
  }
}

}  // namespace sepia
