#include "cluster_top.h"

#include <algorithm>

namespace sepia {

ClusterTop::ClusterTop(sc_core::sc_module_name name, FrameSource& frames, FrameSink& sink,
                       const ClusterConfig& cfg)
    : sc_module(name) {
  const int nodes = frames.node_count();
  const int display_id = nodes;
  network_ = std::make_unique<Network>("network", nodes, cfg.network);

  for (int n = 0; n < nodes; ++n) {
    const std::string id = std::to_string(n);
    const BoardTrace trace =
        n < static_cast<int>(cfg.traces.size()) ? cfg.traces[static_cast<size_t>(n)] : BoardTrace{};
    const bool rtl = !trace.path.empty() ||
                     (n < static_cast<int>(cfg.board_is_rtl.size()) && cfg.board_is_rtl[n]);
    if (rtl) {
      boards_.push_back(
          std::make_unique<BoardRtl>(("board" + id).c_str(), n, *network_, cfg.board, trace));
    } else {
      boards_.push_back(
          std::make_unique<BoardModel>(("board" + id).c_str(), n, *network_, cfg.board));
    }
  }

  for (int n = 0; n < nodes; ++n) {
    const std::string id = std::to_string(n);
    // A host may write later frames' CSRs before its board has taken this one's; it would
    // wait only if its board fell 64 frames behind.
    csr_links_.push_back(std::make_unique<sc_core::sc_fifo<FrameConfigPtr>>(
        ("csr" + id).c_str(), std::min(frames.frame_count(), 64)));
    hosts_.push_back(std::make_unique<HostNode>(
        ("host" + id).c_str(), n, boards_[static_cast<size_t>(n)]->local_inbox(), cfg.host));
    hosts_.back()->csr_out(*csr_links_.back());
    hosts_.back()->frames(frames);
    boards_[static_cast<size_t>(n)]->csr_in(*csr_links_.back());
  }
  display_ =
      std::make_unique<DisplayNode>("display", network_->inbox(display_id), cfg.host.frame_period);
  display_->frames(frames);
  display_->sink(sink);
}

}  // namespace sepia
