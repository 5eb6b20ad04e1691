// The cluster: N host nodes, N boards, the network and the display. Constructs and binds
// only; the frames' contents and each board's model come from the caller. Host n's
// initiator socket is bound to board n's target socket; every board's `net` port to the
// network and its `net_in` port to the network's inbox[n]; the display's `in` to inbox[N].
#pragma once

#include <memory>
#include <string>
#include <systemc>
#include <vector>

#include "batch_pool.h"
#include "board.h"
#include "board_factory.h"
#include "board_rtl.h"
#include "display_node.h"
#include "fault_frames.h"
#include "frame_source.h"
#include "host_node.h"
#include "network.h"
#include "timeline.h"
#include "window_sync.h"

namespace sepia {

struct ClusterConfig {
  NetworkConfig network;
  BoardTiming board;
  HostTiming host;
  std::vector<bool> board_is_rtl;  // by node id; the rest are the transaction model
  std::vector<BoardTrace> traces;  // by node id; a traced board is always rtl
  // By node id: a board model registered in board_factory.h ("model", "rtl", or your own);
  // an entry left empty (or missing) goes by board_is_rtl.
  std::vector<std::string> board_models;
  // Threads that clock the rtl boards' batches, SystemC's included (batch_pool.h): 0 one a
  // hardware thread, 1 none besides SystemC's. Results are the same for every count.
  int threads = 1;  // rtl boards' batch clocking threads, SystemC's included; 0: hardware's
  std::string board_model(int node) const;  // the one node `node` gets
  // Write the run's busy intervals to this Chrome trace-event file (timeline.h); empty: none.
  std::string timeline_path;
  tile_tap_if* tap = nullptr;  // if set, bound to every board's tap (each tile it sends)
  // The operators the run's frames use (bit k for golden::BlendOp k: PipelinePlan::op and
  // src, board_ops()); the rtl boards' build has them (BoardRtl::untraced_build).
  uint32_t board_ops = BoardDriver::build_ops(BoardBuild::kOver);
  // Boards that die or stop answering at a frame (fault_plan.h; README, "Faults").
  std::vector<Failure> failures;
  // The display's watchdog, in frame periods (display_node.h); 0: none.
  int watchdog_periods = 4;
  // Spread over ranks (mpirun; window_sync.h): this process builds only the boards and
  // hosts it owns (owner_of), and the display on rank 0, and the network books its sends in
  // conservative windows, sized by the frames' tiles (WindowSync::bound_by: the window is
  // one more taker of each frame on each rank). A LocalExchange: one rank through the same
  // windows. Null: none.
  RankExchange* ranks = nullptr;
  // In one process, book the sends window by window too (through a LocalExchange), so that
  // same-time sends are booked in the canonical order (time, sender) as on every rank of a
  // spread run, rather than in the order this kernel runs their threads. Off (the default,
  // as before): each send booked as it is made; the two agree on every scene the tests run
  // (test_sc_window.cpp). Not the default: with links far faster than the boards the
  // lookahead is a few ps and the windows cost far more than the run.
  bool windowed = false;
};

// Also the cluster manager (board_health_if): a board that stops answering (no attempt of a
// packet to it answered, or not begun on a frame the watchdog ended) is declared dead: from
// the first frame not yet handed out it is remapped around as --fail board does, and the
// frames already under way with it in their pipeline are aborted at its next hop (each tile
// it owed marked absent, as a given-up packet's is), so they end lost at once instead of
// each waiting for the watchdog.
class ClusterTop : public sc_core::sc_module, public board_health_if {
 public:
  // frames.node_count() hosts and boards; the hosts and the display take their frames from
  // `frames`, and the display hands each completed one to `sink`. The rtl boards clock
  // their batches on `pool` (a lockstep run gives the clusters of one thread count one),
  // or on a pool of cfg.threads of their own.
  ClusterTop(sc_core::sc_module_name name, FrameSource& frames, FrameSink& sink,
             const ClusterConfig& cfg, std::shared_ptr<BatchPool> pool = nullptr);

  // Null on a rank other than 0 (cfg.ranks).
  bool has_display() const { return display_ != nullptr; }
  const WindowSync* window() const { return window_.get(); }
  const DisplayNode& display() const { return *display_; }
  DisplayNode& display() { return *display_; }
  const Network& network() const { return *network_; }
  const std::vector<std::unique_ptr<Board>>& boards() const { return boards_; }
  const std::vector<std::unique_ptr<HostNode>>& hosts() const { return hosts_; }
  // Where the batches' time went (shared with the clusters that share the pool).
  BatchPool::Stats batch_stats() const { return pool_->stats(); }
  // The failures asked for, and the boards the manager declared dead (kBoardFail).
  const std::vector<Failure>& failures() const { return remapped_ ? remapped_->failures() : failures_; }
  void endpoint_unreachable(int dst, int frame) override;
  void frame_timed_out(int frame) override;
  void board_unresponsive(int board, int frame) override;

 private:
  std::unique_ptr<Timeline> timeline_;  // before the modules that hold it
  std::vector<Failure> failures_;
  std::unique_ptr<RemappedFrames> remapped_;  // with dead boards: what hosts and display see
  std::unique_ptr<Network> network_;
  std::unique_ptr<LocalExchange> one_rank_;  // cfg.windowed in one process
  std::unique_ptr<WindowSync> window_;
  std::vector<std::unique_ptr<Board>> boards_;
  std::vector<std::unique_ptr<HostNode>> hosts_;
  std::unique_ptr<DisplayNode> display_;
  void declare_dead(int board, int frame);
  const Board& board(int id) const;  // by id (this rank's boards only)
  int nodes_ = 0;
  std::shared_ptr<BatchPool> pool_;
};

}  // namespace sepia
