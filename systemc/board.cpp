#include "board.h"

#include <memory>
#include <string>

#include "golden_blend.h"

namespace sepia {

Board::Board(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing)
    : sc_module(name), csr_in("csr_in"), timing_(timing), id_(id), net_(net), local_("local") {
  SC_HAS_PROCESS(Board);
  SC_THREAD(run);
}

void Board::run() {
  std::vector<uint32_t> out;
  for (;;) {
    const FrameConfigPtr cfg = csr_in.read();
    on_frame(cfg->frame);
    for (int id : *cfg->active_tiles) {
      const bool local = cfg->has_local[static_cast<size_t>(id)];
      TilePtr net = cfg->head ? nullptr : net_.inbox(id_).take(cfg->frame, id);
      TilePtr loc = local ? local_.take(cfg->frame, id) : nullptr;
      TilePtr result;
      if (net && loc) {
        if (net->px.size() != loc->px.size()) {
          SC_REPORT_ERROR(name(), ("tile " + std::to_string(id) + " of frame " +
                                   std::to_string(cfg->frame) +
                                   ": network and local tiles differ in size")
                                      .c_str());
          return;
        }
        out.assign(net->px.size(), 0);
        const auto& front = cfg->local_front ? loc->px : net->px;
        const auto& back = cfg->local_front ? net->px : loc->px;
        blend(front.data(), back.data(), out.data(), out.size());
        auto t = std::make_shared<Tile>();
        t->frame = cfg->frame;
        t->tile_id = id;
        t->px = out;
        result = t;
        ++blended_;
      } else if (net || loc) {
        result = net ? net : loc;  // nothing to blend with: pass through
        ++passed_;
      } else {
        // The head has no data for this tile: it starts the stream with a transparent one.
        auto t = std::make_shared<Tile>();
        t->frame = cfg->frame;
        t->tile_id = id;
        t->px.assign(static_cast<size_t>((*cfg->tile_pixels)[static_cast<size_t>(id)]), 0);
        result = t;
        ++passed_;
      }
      net_.send(id_, cfg->next_hop, result);
    }
  }
}

void BoardModel::blend(const uint32_t* front, const uint32_t* back, uint32_t* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = golden::over8(front[i], back[i]);
  const uint64_t c = n + timing_.pipeline_latency_cycles;
  cycles_ += c;
  wait(timing_.clock_period * static_cast<double>(c));
}

}  // namespace sepia
