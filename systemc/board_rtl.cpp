#include "board_rtl.h"

#include <string>

namespace sepia {

BoardRtl::BoardRtl(sc_core::sc_module_name name, const BoardConfig& cfg)
    : sc_module(name), net_in("net_in"), local_in("local_in"), net_out("net_out"), cfg_(cfg), driver_(make_blend_rtl(8)) {
  SC_HAS_PROCESS(BoardRtl);
  SC_THREAD(run);
}

void BoardRtl::run() {
  std::vector<uint64_t> front, back, out;
  for (;;) {
    const TilePtr net = net_in.read();
    const TilePtr local = local_in.read();
    if (net->frame != local->frame || net->tile_id != local->tile_id ||
        net->px.size() != local->px.size()) {
      SC_REPORT_ERROR(name(), ("network tile (frame " + std::to_string(net->frame) + ", tile " +
                               std::to_string(net->tile_id) + ") does not match local tile (frame " +
                               std::to_string(local->frame) + ", tile " +
                               std::to_string(local->tile_id) + ")")
                                  .c_str());
      return;
    }
    const TilePtr& f = cfg_.local_front ? local : net;
    const TilePtr& b = cfg_.local_front ? net : local;
    const size_t n = net->px.size();
    front.assign(f->px.begin(), f->px.end());
    back.assign(b->px.begin(), b->px.end());
    out.assign(n, 0);
    driver_->begin(front.data(), back.data(), out.data(), n);
    uint64_t spent = 0;
    while (!driver_->done()) {
      const uint64_t k = driver_->run(cfg_.quantum_cycles);
      spent += k;
      wait(cfg_.clock_period * static_cast<double>(k));
      if (spent > cfg_.tile_cycle_limit) {
        SC_REPORT_ERROR(name(), "blend core hung: tile not finished within the cycle limit");
        return;
      }
    }
    auto result = std::make_shared<Tile>(*net);
    for (size_t i = 0; i < n; ++i) result->px[i] = static_cast<uint32_t>(out[i]);
    ++tiles_;
    net_out.write(result);
  }
}

}  // namespace sepia
