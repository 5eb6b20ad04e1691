#include "host_node.h"

namespace sepia {

HostNode::HostNode(sc_core::sc_module_name name, std::vector<HostFrame> frames,
                   TileMailbox& board_local, const HostTiming& timing)
    : sc_module(name),
      csr_out("csr_out"),
      frames_(std::move(frames)),
      board_local_(board_local),
      timing_(timing) {
  SC_HAS_PROCESS(HostNode);
  SC_THREAD(run);
}

void HostNode::run() {
  for (size_t f = 0; f < frames_.size(); ++f) {
    const sc_core::sc_time tick = timing_.frame_period * static_cast<double>(f);
    if (sc_core::sc_time_stamp() < tick) wait(tick - sc_core::sc_time_stamp());
    HostFrame& hf = frames_[f];
    wait(timing_.csr_write);
    csr_out.write(hf.config);
    // The base plane is complete only when the last slice is composited.
    const sc_core::sc_time render(static_cast<double>(hf.samples) / timing_.samples_per_second,
                                  sc_core::SC_SEC);
    render_busy_ += render;
    wait(render);
    for (TilePtr& t : hf.local_tiles) {
      const sc_core::sc_time dma =
          timing_.dma_setup +
          sc_core::sc_time(4.0 * static_cast<double>(t->px.size()) / timing_.pci_bytes_per_second,
                           sc_core::SC_SEC);
      wait(dma);
      board_local_.post(std::move(t), sc_core::sc_time_stamp());
    }
    hf.local_tiles.clear();
  }
}

}  // namespace sepia
