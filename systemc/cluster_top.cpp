#include "cluster_top.h"

#include <stdexcept>

namespace sepia {

std::string ClusterConfig::board_model(int n) const {
  const size_t i = static_cast<size_t>(n);
  if (i < traces.size() && !traces[i].path.empty()) return "rtl";
  if (i < board_models.size() && !board_models[i].empty()) return board_models[i];
  return i < board_is_rtl.size() && board_is_rtl[i] ? "rtl" : "model";
}

ClusterTop::ClusterTop(sc_core::sc_module_name name, FrameSource& frames, FrameSink& sink,
                       const ClusterConfig& cfg, std::shared_ptr<BatchPool> pool)
    : sc_module(name) {
  if (!pool) pool = std::make_shared<BatchPool>(cfg.threads);
  const int nodes = frames.node_count();
  const int display_id = nodes;
  if (!cfg.timeline_path.empty()) timeline_ = std::make_unique<Timeline>(cfg.timeline_path);
  network_ = std::make_unique<Network>("network", nodes, cfg.network);
  network_->set_timeline(timeline_.get());
  RankExchange* ranks = cfg.ranks;
  if (!ranks && cfg.windowed) {
    one_rank_ = std::make_unique<LocalExchange>();
    ranks = one_rank_.get();
  }
  if (ranks) window_ = std::make_unique<WindowSync>("window", *network_, nodes, *ranks);
  auto owned = [&](int endpoint) { return !window_ || window_->owns(endpoint); };
  failures_ = cfg.failures;
  for (const Failure& f : failures_) {
    if (f.kind == Failure::kFabric || f.kind == Failure::kSwitch || f.kind == Failure::kLink) {
      network_->fail(f);
      continue;
    }
    if (f.index < 0 || f.index >= nodes) {
      throw std::invalid_argument("board " + std::to_string(f.index) + " named by --" +
                                  (f.kind == Failure::kBoardStall ? "stall" : "fail") +
                                  " does not exist (boards 0.." + std::to_string(nodes - 1) + ")");
    }
    if (f.kind == Failure::kBoardFail && !cfg.network.switched) {
      throw std::invalid_argument(
          "--fail board: a daisy chain has no path around a dead board (use a switched "
          "network)");
    }
    if (f.kind == Failure::kBoardStall) network_->stall_endpoint(f.index, f.frame);
  }
  FrameSource* seen = &frames;
  if (!failed_boards(failures_, 1 << 30).empty()) {
    int takers = 0;  // the hosts and the display of this rank
    for (int e = 0; e <= nodes; ++e) takers += owned(e) ? 1 : 0;
    remapped_ = std::make_unique<RemappedFrames>(frames, failures_, takers);
    seen = remapped_.get();
  }

  for (int n = 0; n < nodes; ++n) {
    if (!owned(n)) continue;  // simulated by its own rank
    BoardSpec spec;
    spec.id = n;
    spec.timing = cfg.board;
    spec.ops = cfg.board_ops;
    if (n < static_cast<int>(cfg.traces.size())) spec.trace = cfg.traces[static_cast<size_t>(n)];
    boards_.push_back(make_board(cfg.board_model(n), ("board" + std::to_string(n)).c_str(), spec));
    Board& b = *boards_.back();
    for (const Failure& f : failures_) {
      if (f.kind == Failure::kBoardStall && f.index == n) b.stall_from(f.frame);
    }
    if (auto* rtl = dynamic_cast<BoardRtl*>(&b)) rtl->set_batch_pool(pool);
    b.set_timeline(timeline_.get());
    b.net(*network_);
    b.net_in(network_->inbox[static_cast<size_t>(n)]);
    if (cfg.tap) b.tap(*cfg.tap);
  }

  for (const auto& b : boards_) {
    const int n = b->id();
    hosts_.push_back(std::make_unique<HostNode>(("host" + std::to_string(n)).c_str(), n, cfg.host));
    hosts_.back()->board.bind(b->host);
    hosts_.back()->frames(*seen);
    hosts_.back()->set_timeline(timeline_.get());
  }
  if (!owned(display_id)) return;
  display_ = std::make_unique<DisplayNode>("display", cfg.host.frame_period);
  display_->in(network_->inbox[static_cast<size_t>(display_id)]);
  display_->frames(*seen);
  display_->set_watchdog(cfg.watchdog_periods);
  display_->sink(sink);
  display_->set_timeline(timeline_.get());
}

}  // namespace sepia
