// A rendering PC: frame clock, rendering engine, driver and PCI DMA to its board.
//
// At each frame tick the host takes the frame from its frame source (the renderer in the
// loop: frame_source.h), the driver writes the board's CSRs for the frame, then the VolumePro
// renders the node's subvolume (its time modeled from the samples it resamples at the
// VolumePro 500's rate, not taken from the wall clock), then the driver DMAs the local
// tiles over 64-bit/66 MHz PCI, each burst paying a set-up latency.
//
// The driver talks to its board through a TLM-2.0 initiator socket (`board`, bound to the
// board's `host` target socket): the frame's configuration is written as board_regs.h's
// tile table and CSRs, the whole annotated with csr_write; each local tile is a DMA write
// to the board's local-tile port annotated with its PCI time. A board answering with an
// error response stops the run (SC_REPORT_ERROR).
#pragma once

#include <deque>
#include <string>
#include <systemc>
#include <tlm>
// clang-format off: tlm_utils needs <systemc> and <tlm> first
#include <tlm_utils/simple_initiator_socket.h>
// clang-format on
#include <vector>

#include "frame_source.h"
#include "interfaces.h"
#include "tile.h"
#include "timeline.h"

namespace sepia {

struct HostTiming {
  sc_core::sc_time frame_period = sc_core::sc_time(1.0 / 30.0, sc_core::SC_SEC);
  double samples_per_second = 500e6;          // VolumePro 500
  double pci_bytes_per_second = 528e6 * 0.8;  // 64 bit x 66 MHz at 80% bus efficiency
  sc_core::sc_time dma_setup = sc_core::sc_time(1, sc_core::SC_US);
  sc_core::sc_time csr_write = sc_core::sc_time(500, sc_core::SC_NS);  // per frame config
  // The driver's DMA timeout (with the cluster manager bound: HostNode::health): a board
  // heading the frame's pipeline (no network tiles: nothing it takes waits on anyone)
  // that, between frames, has not taken the frame's first local tile this long after its
  // DMA is reported (board_unresponsive). Zero: not watched (the watchdog alone).
  sc_core::sc_time handoff_timeout = sc_core::sc_time(1, sc_core::SC_MS);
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
  tlm_utils::simple_initiator_socket<HostNode> board;
  sc_core::sc_port<FrameSource> frames;
  // The cluster manager and the board's DMA port as its driver sees it: both bound, the
  // driver reports a board that does not take its tiles (HostTiming::handoff_timeout).
  sc_core::sc_port<board_health_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> health;
  sc_core::sc_port<local_dma_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> dma;

  HostNode(sc_core::sc_module_name name, int node, const HostTiming& timing);

  // The PCI time of one local tile's DMA of n32 32-bit words: a burst's set-up, then 4
  // bytes a word.
  sc_core::sc_time dma_time(size_t n32) const {
    return timing_.dma_setup +
           sc_core::sc_time(4.0 * static_cast<double>(n32) / timing_.pci_bytes_per_second,
                            sc_core::SC_SEC);
  }

  sc_core::sc_time render_busy() const { return render_busy_; }
  // Record this host's rendering and DMA (--timeline); null: none.
  void set_timeline(Timeline* t);

 private:
  void run();
  // The handoff watch: each frame whose DMA ended with the board at the pipeline's head,
  // until the board takes a tile of it, or reported once idle past the timeout. Its own
  // thread: the driver's next frame does not wait for it.
  void watch_handoffs();
  std::deque<std::pair<int, sc_core::sc_time>> handoffs_;  // frame, its DMA's end
  sc_core::sc_event handoff_event_;
  // One write to the board, annotated with `delay` (which the board may consume).
  void write(uint64_t addr, const uint32_t* words, size_t n, sc_core::sc_time& delay);

  int node_;
  HostTiming timing_;
  sc_core::sc_time render_busy_ = sc_core::SC_ZERO_TIME;
  Timeline* timeline_ = nullptr;
  int render_track_ = 0, dma_track_ = 0;
};

}  // namespace sepia
