// The Sepia-2 board at rtl fidelity: the Verilated board top (rtl/sepia_board_top.v:
// network rx with CRC and credits, tile alignment, blend core, network tx, CSRs), driven
// through BoardDriver and clocked in batches.
//
// Per frame the wrapper writes the CSRs, then feeds the board the network tiles (as
// ServerNet-II packets, golden/sepia_packet.h) and the local tiles (DMA) as they arrive in
// simulated time, clocks it `quantum_cycles` at a time with SystemC time advancing by as
// many clock periods between batches (temporal decoupling), and sends the packets it
// transmits on to the next hop. Tiles are padded to the full tile_size^2 words the board
// is configured for (transparent padding blends exactly) and cut back on the way out.
//
// Accuracy costs of the quantum: new input is fed only at batch boundaries, and a batch
// started runs to its end, or until the board is at rest (BoardDriver::at_rest: nothing in
// it can change before more input; the cycle that finds it moved nothing), when its packets
// go. A board at rest is gated: the wrapper waits for the next arrival, and the board runs
// on from then, on the same cycle as if it had been clocked meanwhile. Its model is not
// evaluated over the gap (gate_idle_clock), or is, at rest (off: the reference, checked).
//
// Batches on worker threads (batch_pool.h): clock() hands the batch to the cluster's pool
// and yields a delta, in which every other board due at this time submits its own, then
// joins it. The batch touches only board_ and batch_cycles_, and nothing else touches
// them until it is joined; everything SystemC (waits, inboxes, sends, the trace's time)
// stays on the kernel's thread. The yield happens whatever the thread count, so results
// are the same for every count.
//
// The receiver never stops (network.h, delivery): while the frame's thread is held in
// send() by a full queue, or between frames, and a damaged packet has reached the board,
// serve_rx feeds it and clocks the board until its net_rx has answered. The rest of the
// board runs in those cycles too (its packets out wait in the driver's queue, popped when
// the frame's thread goes on), so a board with faults to answer runs a little ahead of its
// model, whose clock stops while it is held: the same answers and counts, a few cycles'
// difference in time. With no damaged packet nothing else clocks a board.
//
// The board's local time runs ahead of SystemC's in a tlm_utils::tlm_quantumkeeper; the
// wrapper syncs after every batch. It does not ask need_sync() against
// tlm_global_quantum: that quantum is one per simulation, and lockstep runs give each
// cluster its own (quantum_cycles), and after every batch the wrapper reads the inboxes,
// which needs SystemC's time to have caught up.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <string>
#include <systemc>
#include <tlm>
// clang-format off: tlm_utils needs <systemc> and <tlm> first
#include <tlm_utils/tlm_quantumkeeper.h>
// clang-format on

#include "batch_pool.h"
#include "board.h"
#include "board_driver.h"

namespace sepia {

// Waveforms of one board: written to `path` for the frames first..last only, each cycle at
// its SystemC time (so a gated clock is a gap in the trace).
struct BoardTrace {
  std::string path;  // empty: not traced (the untraced model, at full speed)
  int first_frame = 0, last_frame = 1 << 30;
};

class BoardRtl final : public Board {
 public:
  BoardRtl(sc_core::sc_module_name name, int id, const BoardTiming& timing,
           const BoardTrace& trace = {}, uint32_t ops = BoardDriver::build_ops(BoardBuild::kOver));
  ~BoardRtl() override;  // joins a batch still in flight (a run stopped by an error)
  // The pool that clocks the batches; by default one of its own, with no worker.
  void set_batch_pool(std::shared_ptr<BatchPool> pool) { pool_ = std::move(pool); }
  // Batches a worker thread clocked: a measure of the machine, not of the simulation.
  uint64_t worker_batches() const { return worker_batches_; }
  // Cycles the clock was gated at rest (gate_idle_clock), not evaluated: cycles() +
  // gated_cycles() is what clocking every cycle from a frame's start to its end takes.
  uint64_t gated_cycles() const { return gated_cycles_; }
  // A run that blends "over" (the default, front-to-back) gets, untraced, the board top
  // built with over's operators alone, cycle-exact with the full build on them and
  // faster; any other operator gets the full build, and so does a traced board (the only
  // build with tracing).
  static constexpr BoardBuild kUntracedBuild = BoardBuild::kOver;
  // The untraced build for a run whose frames use the operators `ops` (bit k for
  // golden::BlendOp k): the over build when it has them all, else the full one.
  // At 12 and 16-bit channels the full build is the only one.
  static BoardBuild untraced_build(uint32_t ops, unsigned channel_bits = 8) {
    return channel_bits == 8 && (ops & ~BoardDriver::build_ops(kUntracedBuild)) == 0
               ? kUntracedBuild
               : BoardBuild::kFull;
  }
  const char* fidelity() const override { return "rtl"; }
  uint64_t handshake_violations() const override { return board_.handshake_violations(); }
  uint64_t rx_errors() override;
  uint64_t damaged_fed() const override { return damaged_fed_; }
  AnswerCounts rx_answer_counts() override;
  uint64_t rtl_frames_done() override { return board_.status().frames_done; }
  void finish_answers() override;
  // Frames aborted (CTRL.net_end) while local tiles of them were still to go through.
  uint64_t net_end_local_pending() const { return net_end_local_pending_; }
  // Answers its net_rx gave while the frame's thread was not clocking it (serve_rx).
  uint64_t served_answers() const { return served_answers_; }

 protected:
  void run_frame(const FrameConfig& cfg) override;

 private:
  void clock(uint64_t max_cycles);
  void advance(uint64_t cycles);  // the board clocked `cycles`: sync SystemC's time to it
  void sync_trace_time();         // traced boards: the next cycles are dumped at SystemC's time
  // Damaged packets that reached this board's endpoint: into net_rx, which must drop them.
  // Duplicates (resends whose ACK was lost) too, each after the packet it repeats.
  void feed_damaged(const FrameConfig& cfg, const golden::BoardFrameConfig& bc, size_t fed_net);
  void post_answers();  // the receiver's answers to the network (rtl_answer)
  void start_of_simulation() override;
  // The receiver never stops (network.h): a damaged packet's sender waits for its NACK, so
  // while the frame's thread does not clock the board (its send held by a full queue, or
  // between frames) this thread feeds such packets and clocks the board until they are
  // answered. Only then: a fault-free run's board is clocked as before.
  void serve_rx();
  void serve();
  bool may_serve() const { return have_cfg_ && (!in_frame_ || tx_held_) && !frame_waits_; }
  void tx_held(bool held) override;
  void take_board();  // the frame's thread: waits until serve() has let the board go
  void frame(const FrameConfig& cfg);
  // Each batch's first cycle and SystemC time (a gated gap breaks the line between them),
  // so a packet or answer maps to its cycle's time whichever thread clocked it.
  void mark_batch();
  void forget_batches();  // the bases no cycle still to be read needs
  sc_core::sc_time time_of(uint64_t cycle) const;

  BoardTrace trace_;
  BoardDriver board_;
  tlm_utils::tlm_quantumkeeper qk_;
  std::shared_ptr<BatchPool> pool_ = std::make_shared<BatchPool>(1);
  BatchPool::Ticket batch_;    // the batch in flight, if any
  uint64_t batch_cycles_ = 0;  // what it clocked (written by it, read after the join)
  uint64_t worker_batches_ = 0;
  uint64_t gated_cycles_ = 0;
  uint64_t damaged_fed_ = 0;
  uint64_t net_end_local_pending_ = 0, served_answers_ = 0;
  std::deque<DamagedPacket> held_;  // taken from the network, not yet fed
  struct Fed {
    RxAnswerAt answer;
    bool awaited = false;  // a damaged packet fed in time: its sender waits for the answer
  };
  std::deque<Fed> fed_;  // packets fed to net_rx, not yet answered
  size_t started_ = 0;   // of them, the first that many have begun to go in (pop_rx_start)
  uint64_t awaited_ = 0;  // of them, damaged ones
  size_t fed_net_ = 0;    // the frame's network tiles fed
  bool have_cfg_ = false, in_frame_ = false, tx_held_ = false, serving_ = false,
       frame_waits_ = false;
  sc_core::sc_event serve_event_, board_free_event_;
  // Each recent batch's first board cycle and SystemC time (mark_batch): a packet or answer
  // left at its own cycle's rising edge, that many periods after its batch began (time_of).
  std::map<uint64_t, sc_core::sc_time> batch_base_;
  FrameConfig last_cfg_;            // the last frame's, for finish_answers
  golden::BoardFrameConfig last_bc_;
  static constexpr uint64_t kFrameCycleLimit = uint64_t{1} << 28;  // longer is a hang
};

}  // namespace sepia
