#include "cluster_top.h"

#include <algorithm>
#include <iterator>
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
  pool_ = pool;
  const int nodes = frames.node_count();
  nodes_ = nodes;
  const int display_id = nodes;
  if (!cfg.timeline_path.empty()) timeline_ = std::make_unique<Timeline>(cfg.timeline_path);
  network_ = std::make_unique<Network>("network", nodes, cfg.network);
  network_->set_timeline(timeline_.get());
  RankExchange* ranks = cfg.ranks;
  if (!ranks && cfg.windowed) {
    one_rank_ = std::make_unique<LocalExchange>();
    ranks = one_rank_.get();
  }
  if (ranks) {
    window_ = std::make_unique<WindowSync>("window", *network_, nodes, *ranks);
    window_->bound_by(frames, cfg.host.frame_period);
  }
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
    // From its start, a stalled frame is never answered; in mid-frame the board stops the
    // answers itself when it stops (Board::stop).
    if (f.kind == Failure::kBoardStall && f.tiles == 0) network_->stall_endpoint(f.index, f.frame);
  }
  FrameSource* seen = &frames;
  // With any fault a board may be declared dead during the run (declare_dead).
  const FaultConfig& fc = cfg.network.faults;
  if (!failures_.empty() || fc.link_ber > 0 || fc.drop > 0) {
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
      if (f.kind == Failure::kBoardStall && f.index == n) b.stall_from(f.frame, f.tiles);
    }
    if (auto* rtl = dynamic_cast<BoardRtl*>(&b)) rtl->set_batch_pool(pool);
    b.set_timeline(timeline_.get());
    b.net(*network_);
    b.net_in(network_->inbox[static_cast<size_t>(n)]);
    if (cfg.tap) b.tap(*cfg.tap);
    if (remapped_) b.health(*this);
  }

  for (const auto& b : boards_) {
    const int n = b->id();
    hosts_.push_back(std::make_unique<HostNode>(("host" + std::to_string(n)).c_str(), n, cfg.host));
    hosts_.back()->board.bind(b->host);
    hosts_.back()->frames(*seen);
    hosts_.back()->set_timeline(timeline_.get());
    if (remapped_) {
      hosts_.back()->health(*this);
      hosts_.back()->dma(*b);
    }
  }
  if (!owned(display_id)) return;
  display_ = std::make_unique<DisplayNode>("display", cfg.host.frame_period);
  display_->in(network_->inbox[static_cast<size_t>(display_id)]);
  display_->frames(*seen);
  display_->set_watchdog(cfg.watchdog_periods);
  display_->sink(sink);
  if (remapped_) display_->health(*this);
  display_->set_timeline(timeline_.get());
}

// The cluster manager reads the boards themselves: across ranks it sees only its own, so
// the faults that make it act are refused there (app/sepia_sim_main.cpp); this holds it.
const Board& ClusterTop::board(int id) const {
  for (const auto& b : boards_) {
    if (b->id() == id) return *b;
  }
  throw std::logic_error("cluster manager: board " + std::to_string(id) +
                         " is simulated by another rank");
}

void ClusterTop::endpoint_unreachable(int dst, int frame) {
  if (dst < nodes_) declare_dead(dst, frame);  // not the display
}

// Its host's driver saw it take nothing (a board at its pipeline's head has no sender to
// find it out, and would otherwise wait for the watchdog).
void ClusterTop::board_unresponsive(int board, int frame) { declare_dead(board, frame); }

void ClusterTop::frame_timed_out(int frame) {
  // The first board of the frame's pipeline that has not finished it is stuck: every one
  // before it did, every one after it waits for it.
  const ClusterFramePtr cf = remapped_->recent(frame);
  if (!cf) return;
  for (int n : cf->plan.chain) {
    if (board(n).last_done() < frame) {
      declare_dead(n, frame);
      return;
    }
  }
}

void ClusterTop::declare_dead(int board, int frame) {
  for (const Failure& f : remapped_->failures()) {
    if (f.kind == Failure::kBoardFail && f.index == board) return;  // declared (or to die)
  }
  const int from = remapped_->declare_dead(board);
  const int display_id = nodes_;
  // Every frame it had not finished, from the one it stopped in, is under way with it.
  const int stuck = std::min(frame, this->board(board).last_done() + 1);
  for (int g = stuck; g < from; ++g) {
    const ClusterFramePtr cf = remapped_->recent(g);
    if (!cf || cf->stage_of_node.at(static_cast<size_t>(board)) < 0) continue;
    // Every tile the board owed its next hop in that frame will not come.
    const HostFrame hf = host_frame(*cf, board, display_id);
    const FrameConfig& c = *hf.config;
    std::vector<int> owed;
    std::set_union(c.net_tiles.begin(), c.net_tiles.end(), c.local_tiles.begin(),
                   c.local_tiles.end(), std::back_inserter(owed));
    const std::vector<int> sent = this->board(board).sent_ids(g);
    for (int id : owed) {
      if (std::find(sent.begin(), sent.end(), id) != sent.end()) continue;  // it did send that
      auto m = std::make_shared<Tile>();
      m->frame = g;
      m->tile_id = id;
      m->bits = cf->scene.channel_bits;
      m->src = board;
      m->absent = true;
      m->absent_from = board;
      m->absent_to = c.next_hop;
      m->absent_retries = -1;  // declared dead (display_node.cpp)
      network_->tile_absent(board, c.next_hop, m, -1);
    }
  }
}

}  // namespace sepia
