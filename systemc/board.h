// A Sepia-2 board: the per-frame tile protocol shared by every fidelity level.
//
// Per frame the host driver writes the board's CSRs (a FrameConfig), then DMAs the local
// tiles it has, both as TLM-2.0 writes to the board's target socket `host` (the address map
// and its responses: board_regs.h). The board merges the two ascending streams of tiles: a network
// tile and the local tile of the same frame and id are blended (local in front or behind), a tile
// only one stream has passes through, and each result goes to the next hop. How that
// happens, and how long it takes, is the fidelity level's: BoardModel (the merge below,
// golden pixels, modeled cycles) or BoardRtl (the Verilated board top, clocked in
// batches).
//
// Every board model is a Board: it exposes the same `host` socket, sends through its `net`
// port (network_if) and receives through its `net_in` port (tile_inbox_if: its network
// endpoint's inbox), and implements run_frame(). tests/test_sc_board_conformance.cpp is
// what a board model must pass; board_factory.h is how a cluster chooses one per board.
#pragma once

#include <deque>
#include <map>
#include <string>
#include <systemc>
#include <tlm>
// clang-format off: tlm_utils needs <systemc> and <tlm> first
#include <tlm_utils/simple_target_socket.h>
// clang-format on
#include <vector>

#include "board_regs.h"
#include "interfaces.h"
#include "tile.h"
#include "tile_mailbox.h"
#include "tile_tap.h"
#include "timeline.h"

namespace sepia {

// The board top's cycle costs (rtl/sepia_board_top.v at 8 bits, 66 MHz), each measured on
// the Verilated board through BoardDriver, a tile of 256 words pushed at cycle 0: a local
// tile's packet is complete after 268 cycles, a network tile's after 528, and tiles back to
// back leave 261 cycles apart.
struct BoardTiming {
  sc_core::sc_time clock_period = sc_core::sc_time(15152, sc_core::SC_PS);  // 66 MHz
  // BoardDriver::configure_frame: six CSR writes and CTRL.start, a cycle each.
  uint64_t csr_config_cycles = 7;
  // sepia_tile_align: one cycle of decision once both heads are present.
  uint64_t decision_cycles = 1;
  uint64_t pipeline_latency_cycles = 10;  // sepia_blend_core at 8 bits: width + 2 stages
  // The channel width the board is built at (8, 12, 16: --channel-bits); set it with
  // set_channel_bits, which sets the core's latency with it.
  unsigned channel_bits = 8;
  void set_channel_bits(unsigned w) {
    channel_bits = w;
    pipeline_latency_cycles = w + 2;
  }
  uint64_t packet_overhead_cycles = packet::kHeaderWords + 1;  // the header and CRC trailer
  uint64_t quantum_cycles = 256;  // rtl only: cycles between synchronisations
  // rtl only: a board at rest (nothing can change before more input) is not clocked until
  // its next arrival. Off, it clocks those cycles, to the same results (tests/test_sc_idle).
  bool gate_idle_clock = true;
  // The transmitter's retransmit buffer: resends of one packet (after a NACK or a timeout)
  // before it gives the packet up (network.h: delivery).
  int max_retries = 8;
};

class Board : public sc_core::sc_module, public local_dma_if {
 public:
  tlm_utils::simple_target_socket<Board> host;  // CSRs, tile table, local-tile DMA
  sc_core::sc_port<network_if> net;             // packets out, to the next hop
  sc_core::sc_port<tile_inbox_if> net_in;       // packets in: this endpoint's inbox
  // Every tile sent, as it leaves (tile_tap.h); unbound: no one listens.
  sc_core::sc_port<tile_tap_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> tap;
  // The cluster manager, told of a receiver that answers nothing; unbound: no one is.
  sc_core::sc_port<board_health_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> health;

  Board(sc_core::sc_module_name name, int id, const BoardTiming& timing);

  int id() const { return id_; }
  virtual const char* fidelity() const = 0;
  // rtl: cycles clocked (none while gated at rest: BoardRtl::gated_cycles); model: its busy
  // cycles, as it clocks nothing.
  uint64_t cycles() const { return cycles_; }
  // Cycles with a tile in the board (fed to it and not yet wholly sent) or a CSR write:
  // the same measure at every fidelity level, so the busiest resource is the same.
  uint64_t busy_cycles() const { return busy_cycles_; }
  // AXI-Stream and credit rules the RTL broke (always 0 for the model).
  virtual uint64_t handshake_violations() const { return 0; }
  // Why the host socket last answered with an error response.
  const std::string& last_error() const { return last_error_; }
  // Record this board's frames and transmitted tiles (--timeline); null: none.
  void set_timeline(Timeline* t);
  // From frame f on, the board stops (--stall): it takes no more frames.
  // In frame f, after sending `tiles` packets of it (0: from its start), the board stops
  // (--stall): it sends, takes and answers nothing more.
  void stall_from(int f, int tiles = 0) {
    stall_from_ = f;
    stall_tiles_ = tiles;
  }
  // The last frame this board began (took from its CSRs and ran): -1 before the first.
  int last_begun() const { return last_begun_; }
  // The last frame it finished: -1 before the first.
  int last_done() const { return last_done_; }
  bool took_local(int frame) const override { return local_taken_ >= frame; }
  bool between_frames(sc_core::sc_time* since) const override {
    *since = done_at_;
    return last_begun_ == last_done_;
  }
  const sc_core::sc_event& dma_event() const override { return dma_event_; }
  // The tiles it has sent (or dropped for an abort) of `frame` so far: none unless it is
  // the last frame begun.
  std::vector<int> sent_ids(int frame) const {
    return frame == last_begun_ ? sent_ids_ : std::vector<int>{};
  }
  // Packets the transmitter gave up after max_retries resends, by frame.
  const std::map<int, uint64_t>& lost_tiles() const { return lost_tiles_; }
  // rtl: packets its net_rx dropped (CRC, header and length errors, CSRs) and damaged
  // packets fed to it; the model has no receiver of its own (0, 0).
  virtual uint64_t rx_errors() { return 0; }
  virtual uint64_t damaged_fed() const { return 0; }
  // rtl: the answers its net_rx gave and the duplicates it dropped (CSRs ACKS_SENT,
  // NACKS_SENT, DUPLICATES); the model: none of its own (golden's are the network's).
  struct AnswerCounts {
    uint64_t acks = 0, nacks = 0, duplicates = 0;
  };
  virtual AnswerCounts rx_answer_counts() { return {}; }
  // rtl: frames its board top finished (CSR FRAMES_DONE): an aborted frame too, once its
  // network stream was ended (CTRL.net_end); the model: 0.
  virtual uint64_t rtl_frames_done() { return 0; }
  // rtl: after the simulation, the packets still queued for net_rx (damaged ones and
  // duplicates that came after its last frame) fed and answered, so every packet the
  // network brought it has the RTL's answer.
  virtual void finish_answers() {}

 protected:
  // One frame, from the CSR writes to the last tile sent.
  virtual void run_frame(const FrameConfig& cfg) = 0;
  TilePtr take_net(int frame, int id, sc_core::sc_time* arrival = nullptr) {
    return net_in->take(frame, id, arrival);
  }
  TilePtr take_local(int frame, int id, sc_core::sc_time* arrival = nullptr) {
    return took(local_.take(frame, id, arrival));
  }
  TilePtr take_local_if_arrived(int frame, int id) { return took(local_.try_take(frame, id)); }
  // Queues a tile for the next hop, to leave no earlier than `ready` (when the board has
  // finished transmitting it); blocks while kTxCredits tiles wait behind the one being
  // sent (kTxCredits + 1 not yet on the wire: the board's output credits). `left` is when
  // it left the board, for the tap.
  void send(const FrameConfig& cfg, TilePtr t, const TileLeft& left,
            const sc_core::sc_time& ready = sc_core::SC_ZERO_TIME);
  // A board that stamps nothing: it left at the board's cycle count, now.
  void send(const FrameConfig& cfg, TilePtr t) {
    send(cfg, std::move(t), TileLeft{cycles_, sc_core::sc_time_stamp()});
  }
  // Frame abort: a network tile that will not come (its marker, Tile::absent) is passed on
  // to the next hop in place of the tile...
  void pass_absent(const FrameConfig& cfg, const TilePtr& marker);
  // ... and so is the board's output for that tile when it had a local one (the local
  // tile alone, which is not the frame's tile): the packet is dropped, not sent.
  void drop_tainted(const FrameConfig& cfg, const TilePtr& marker);
  static constexpr int kTxCredits = 2;
  // send() is about to block on a full queue (true) and has returned from it (false).
  virtual void tx_held(bool held) { (void)held; }
  tile_inbox_if& net_inbox() { return *net_in.operator->(); }
  TileMailbox& local_inbox() { return local_; }

  BoardTiming timing_;
  uint64_t cycles_ = 0, busy_cycles_ = 0;

 private:
  void run();
  void transmit();
  // The host socket: the board acts on a transaction at its annotated time (it syncs
  // first), so a frame starts, or a DMA tile arrives, where the host's time says.
  void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay);

  struct Outgoing {
    int dst = 0;
    TilePtr tile;
    sc_core::sc_time ready;
  };
  friend std::ostream& operator<<(std::ostream& os, const Outgoing& o) { return os << o.tile; }

  int id_;
  Timeline* timeline_ = nullptr;
  int frame_track_ = 0, tx_track_ = 0;
  regs::RegisterFile regs_;
  std::string last_error_;
  // Frames started and not yet run, each with the delta it was started in: run() takes one
  // a delta later, as from an sc_fifo, but the host never blocks on a full queue.
  std::deque<std::pair<FrameConfigPtr, sc_dt::uint64>> started_;
  sc_core::sc_event started_event_;
  TileMailbox local_;
  sc_core::sc_fifo<Outgoing> tx_;
  std::map<int, uint64_t> lost_tiles_;
  uint64_t tx_seq_ = 0;  // packets sent: the next one's sequence number, mod 256
  int stall_from_ = 1 << 30;
  int stall_tiles_ = 0;
  int last_begun_ = -1, last_done_ = -1;
  // The DMA port as the host driver sees it (local_dma_if): the last frame a local tile was
  // taken of, and when the board last finished a frame.
  int local_taken_ = -1;
  sc_core::sc_time done_at_;
  sc_core::sc_event dma_event_;
  TilePtr took(TilePtr t) {
    if (t && t->frame > local_taken_) {
      local_taken_ = t->frame;
      dma_event_.notify(sc_core::SC_ZERO_TIME);
    }
    return t;
  }
  std::vector<int> sent_ids_;  // of frame last_begun_
  void count_sent(const FrameConfig& cfg, int tile_id);  // and stops there if stalled
  void stop(int first_unanswered);  // for good: packets of that frame on go unanswered
  sc_core::sc_event never_;  // what a stalled board waits for
};

// The merge with golden pixels, timed as the Verilated board top runs it under BoardRtl at
// quantum 1 (tests/test_sc_end_to_end.cpp and test_sc_stability.cpp bound the difference):
//  - receive: a network tile is stored and forwarded: its packet (tile + header + CRC
//    words) comes in a word a clock and is used only once its CRC checked. A local tile
//    streams straight from the DMA port alongside the blend: no receive stage.
//  - blend: once both heads are present (and the previous tile is out of the way), a
//    cycle of decision, then a pixel a clock through the core's pipeline.
//  - transmit: cut through behind the core: the header goes out during the core's
//    latency, the last pixel is followed by the CRC trailer; the transmitter takes a
//    packet's words plus the decision cycle a tile, which bounds the rate.
// Board time: when the board's next hop is full, BoardRtl's wrapper is blocked in send()
// and the Verilated board is not clocked (its whole pipeline waits); the model keeps the
// stages' times on a board clock that stops likewise, so a tile in flight is held as long.
// Not modeled: the cycle grid (a tile reaching an rtl board waits up to a clock for its
// next edge: at most a clock a hop) and the receive buffer's two credits (a link brings
// a 16x16 tile every 549 clocks, a board takes one every 261: the slots never fill).
class BoardModel final : public Board {
 public:
  using Board::Board;
  const char* fidelity() const override { return "model"; }

 protected:
  void run_frame(const FrameConfig& cfg) override;

 private:
  sc_core::sc_time board_time(const sc_core::sc_time& t) const;  // real -> board time
  sc_core::sc_time cycles(uint64_t n) const {
    return timing_.clock_period * static_cast<double>(n);
  }

  struct Stop {
    sc_core::sc_time at, length;  // real time
  };
  std::vector<Stop> stops_;                   // the board clock's stops, oldest first
  sc_core::sc_time stopped_;                  // their total
  sc_core::sc_time rx_free_, next_decision_;  // board time
  sc_core::sc_time busy_;                     // board time busy in all
};

}  // namespace sepia
