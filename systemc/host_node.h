// A rendering PC: frame clock, rendering engine, driver and PCI DMA to its board.
//
// At each frame tick the host asks the frame source for the frame (the renderer in the
// loop: frame_source.h), the driver writes the board's CSRs for the frame, then the VolumePro
// renders the node's subvolume (its time modeled from the samples it resamples at the
// VolumePro 500's rate, not taken from the wall clock), then the driver DMAs the local
// tiles over 64-bit/66 MHz PCI, each burst paying a set-up latency.
#pragma once

#include <systemc>
#include <vector>

#include "frame_source.h"
#include "tile.h"
#include "tile_mailbox.h"

namespace sepia {

struct HostTiming {
  sc_core::sc_time frame_period = sc_core::sc_time(1.0 / 30.0, sc_core::SC_SEC);
  double samples_per_second = 500e6;          // VolumePro 500
  double pci_bytes_per_second = 528e6 * 0.8;  // 64 bit x 66 MHz at 80% bus efficiency
  sc_core::sc_time dma_setup = sc_core::sc_time(1, sc_core::SC_US);
  sc_core::sc_time csr_write = sc_core::sc_time(500, sc_core::SC_NS);  // per frame config
};

// What a host sends for a frame: the board's config and the local tiles it DMAs.
struct HostFrame {
  FrameConfigPtr config;
  std::vector<TilePtr> local_tiles;  // in the order of config->local_tiles
  uint64_t samples = 0;
};

// Node `node`'s part of a frame; the last stage sends to `display_id`.
HostFrame host_frame(const ClusterFrame& cf, int node, int display_id);

class HostNode : public sc_core::sc_module {
 public:
  sc_core::sc_fifo_out<FrameConfigPtr> csr_out;
  sc_core::sc_port<FrameSource> frames;

  HostNode(sc_core::sc_module_name name, int node, TileMailbox& board_local,
           const HostTiming& timing);

  sc_core::sc_time render_busy() const { return render_busy_; }

 private:
  void run();

  int node_;
  TileMailbox& board_local_;
  HostTiming timing_;
  sc_core::sc_time render_busy_ = sc_core::SC_ZERO_TIME;
};

}  // namespace sepia
