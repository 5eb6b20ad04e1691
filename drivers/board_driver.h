// A plain C++ driver for the Verilated Sepia-2 board (rtl/sepia_board_top.v, at 8, 12
// or 16-bit channels): no SystemC and no Verilator headers in here, so a SystemC board wrapper (or
// a test, or a benchmark) owns one and clocks it in batches of cycles.
//
// API (all calls are between cycles; nothing runs unless run() is called):
//
//   BoardDriver(bool traced = false, BoardBuild build = BoardBuild::kFull, unsigned width = 8)
//                                      the plain model (Vsepia_board_top), the one built
//                                      with FST tracing (Vsepia_board_top_traced), or the
//                                      one with only over's operators
//                                      (Vsepia_board_top_over, BoardBuild::kOver), reset.
//                                      There is one traced build, the full one: traced,
//                                      kOver gives it (cycle-exact with kOver on its ops).
//                                      width: the channel width, 8, 12 or 16; at 12 and 16
//                                      the one build is untraced and full
//                                      (Vsepia_board_top_w12/_w16), anything else throws
//                                      std::invalid_argument. Link and DMA words are 4 x
//                                      width bits, in uint64_t (tile.h's pixel packing)
//   BoardBuild build() const; static uint32_t build_ops(BoardBuild)   the operators a
//                                      build has, bit k for golden::BlendOp k
//   static double bare_cycles_per_second(BoardBuild, uint64_t cycles)   the model's own
//                                      speed: out of reset, inputs idle, only the clock
//                                      toggled, `cycles` times, as run() clocks it (one eval
//                                      a cycle where lazy_low_phase()): the ceiling for any
//                                      driver
//   void     reset()                   2 cycles of rst_ni low; queues and counts cleared
//   -- registers (rtl/sepia_csr.v map; csr:: names below) --
//   void     write_csr(unsigned addr, uint32_t value)   one clock cycle
//   uint32_t read_csr(unsigned addr)                    combinational, no clock
//   void     configure_frame(const golden::BoardFrameConfig&)
//                                      writes OP, NODE, FRAME, TILE_WORDS, TILE_IDS,
//                                      TILE_COUNT, then CTRL.start (7 cycles);
//                                      std::invalid_argument if the build lacks cfg.op
//   void     end_network()             CTRL.net_end: no more network tiles this frame
//   BoardStatus status()               STATUS and every counter
//   -- streams: queued here, fed to the RTL by run() --
//   void     push_rx_packet(std::vector<uint64_t> words)   (uint32_t: 8-bit boards)
//                                      one packet as link words (packet::build), tlast on
//                                      its last word. Sent only while the driver holds a
//                                      credit from the board's receiver (it models the
//                                      upstream transmitter: Slots credits at reset, one
//                                      back per net_rx_credit_o pulse), unless
//                                      set_ignore_rx_credits(true)
//   void     push_local_tile(uint16_t tile, std::vector<uint64_t> px)   host DMA (or uint32_t)
//   bool     pop_tx_packet(TxPacket* p) a packet the board sent (words, destination);
//                                      popping returns its credit to the board's
//                                      transmitter (the next hop took it)
//   void     set_tx_auto_credit(bool)  on: a credit goes back the moment a packet is
//                                      complete (a next hop that is never full)
//   size_t   tx_packets() const        packets waiting to be popped
//   size_t   rx_pending() const        packets (or the rest of one) not yet sent to the
//                                      board; local_pending(): DMA tiles not yet taken
//   bool     pop_rx_start(uint64_t* cycle)   the cycle each rx packet began, oldest first
//   -- clocking --
//   void     set_stalls(const BoardStalls&)   random idle on rx and DMA sources, random
//                                      backpressure (tready low) on tx; 0/0/0 stall-free
//   uint64_t run(uint64_t max_cycles)  clocks up to max_cycles, stopping early once
//                                      quiescent() (tested every 64 cycles, so up to 63
//                                      idle cycles may follow); returns the cycles clocked
//   uint64_t run_to_rest(uint64_t max_cycles)   clocks up to max_cycles, stopping after the
//                                      cycle that leaves the board at rest; returns the
//                                      cycles clocked (0 if at rest already)
//   bool     at_rest() const           nothing can change in the board until an input does:
//                                      a cycle moved no word and no credit, after a cycle
//                                      that moved none either, and left the model's whole
//                                      state (every register and net, Verilator's root) as
//                                      the one before left it, but for the free-running
//                                      CYCLES counter. Such a cycle repeats until a push, a
//                                      pop that returns a credit or a CSR write, which end
//                                      rest. Never true with random stalls (they draw from
//                                      the RNG on idle cycles too) or set_faulty_dma(true).
//                                      Only run_to_rest() finds rest
//   void     run_at_rest(uint64_t cycles)   clocks a board at rest, checking every cycle that
//                                      nothing changed (std::logic_error if it did): what
//                                      a gated clock skips, clocked
//   bool     rest_detectable() const   the model's layout was recognised and no stalls
//   bool     quiescent()               frame done, every queue fed, every tile started
//                                      has left as a packet
//   uint64_t cycles() const
//   uint64_t handshake_violations() const   one a cycle for each rule broken: on net_tx
//                                      (the board's source: tvalid dropped or tdata/tlast
//                                      changed while !tready); on the DMA port (the
//                                      driver's source, the board drives only loc_ready_o:
//                                      loc_valid dropped or loc_data/loc_tile changed
//                                      while !loc_ready); on net_rx, tready low under a
//                                      word, a credit back with all Slots held, and each
//                                      word of a packet sent without a credit (only with
//                                      set_ignore_rx_credits(true))
//   void     set_faulty_dma(bool)      test only: the DMA source at random withdraws valid
//                                      before ready, to show the DMA checks catch it
//   void     set_settle_low_phase(bool) on: an eval at the clock's low phase too, every
//                                      cycle, as a testbench toggling clk does; off (the
//                                      default), none unless a waveform is being recorded:
//                                      the same state after every cycle (tested), cheaper
//   bool     lazy_low_phase() const    cycles skip the low-phase eval (off with settling on,
//                                      or with a Verilator whose edge memory is not known)
//   std::vector<unsigned char> state_bytes() const   the model's whole state, as at_rest()
//                                      compares it (tests; two models differ also in
//                                      Verilator's pointers and the struct's padding)
//   -- errors --
//   A $stop or $finish in the RTL (a SEPIA_ASSERT assertion firing) makes the cycle that
//   ran it throw std::runtime_error, after Verilator printed the assertion's message.
//   -- waveforms (traced model only; throws std::logic_error on the plain one) --
//   void     open_trace(const std::string& path)   FST file; tracing starts on
//   void     trace(bool on)            pause / resume dumping (the file stays open)
//   void     close_trace()
//   void     set_trace_time(uint64_t now_ps, uint64_t period_ps)   the next cycle's
//                                      clock's low phase is dumped at now_ps, its rising
//                                      edge half a period later, later cycles period_ps
//                                      apart (default from 0, 15152 ps: 66 MHz)
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "golden_board.h"
#include "stall_rng.h"
#include "stream_harness.h"

namespace sepia {

// The CSR map of rtl/sepia_csr.v. The values are rtl/sepia_defs.vh's; the test
// tests/test_rtl_contract.cpp holds each one here against that header.
namespace csr {
enum : unsigned {
  kCtrl = 0,
  kOp = 1,
  kNode = 2,
  kFrame = 3,
  kTileWords = 4,
  kTileIds = 5,
  kTileCount = 6,
  kStatus = 7,
  kNetIn = 8,
  kTilesOut = 9,
  kCrcErrors = 10,
  kHeaderErrors = 11,
  kLengthErrors = 12,
  kOverflows = 13,
  kRxDrops = 14,
  kStale = 15,
  kNetBad = 16,
  kLocalBad = 17,
  kBlended = 18,
  kPassNet = 19,
  kPassLocal = 20,
  kTxStallCycles = 21,
  kCreditWaitCycles = 22,
  kCycles = 23,
  kFramesDone = 24,
  kAcksSent = 25,
  kNacksSent = 26,
  kDuplicates = 27,
};
constexpr unsigned kCounters = 20;                                   // kNetIn .. kDuplicates
constexpr unsigned kAddrBits = 8, kDataBits = 32;                    // the register bus
constexpr uint32_t kCtrlStart = 1, kCtrlNetEnd = 2, kCtrlClear = 4;  // CTRL bits
constexpr uint32_t kOpLocalFront = 0x100;               // OP: local tile in front (src)
constexpr unsigned kNodeNextHopShift = 8;               // NODE: [7:0] node, [15:8] next hop
constexpr unsigned kTileCountLocalShift = 16;           // TILE_COUNT: [15:0] net, [31:16] local
constexpr uint32_t kStatusActive = 1, kStatusDone = 2;  // STATUS bits
constexpr unsigned kStatusCreditsShift = 4;             // STATUS: [7:4] tx credits
constexpr uint32_t kStatusCreditsMask = 15;
}  // namespace csr

struct BoardStatus {
  bool frame_active = false, frame_done = false;
  unsigned tx_credits = 0;
  uint32_t net_in = 0, tiles_out = 0, crc_errors = 0, header_errors = 0, length_errors = 0,
           overflows = 0, rx_drops = 0, stale = 0, net_bad = 0, local_bad = 0, blended = 0,
           pass_net = 0, pass_local = 0, tx_stall_cycles = 0, credit_wait_cycles = 0, cycles = 0,
           frames_done = 0, acks_sent = 0, nacks_sent = 0, duplicates = 0;
};

// The receiver's answer to one packet (sepia_net_rx: ans_*), as the board put it out.
struct RxAnswer {
  bool nack = false;
  uint8_t seq = 0;
  uint64_t cycle = 0;  // cycles() during the cycle it was out
};

struct BoardStalls {
  unsigned rx_idle_percent = 0;
  unsigned local_idle_percent = 0;
  unsigned tx_backpressure_percent = 0;
  uint64_t seed = 1;
};

// The builds of the board top (rtl/CMakeLists.txt): every operator, or only src and over
// (sepia_board_top's OpMask = 10), enough for front-to-back compositing; an operator a build
// lacks blends to zero, so configure_frame refuses it.
enum class BoardBuild { kFull, kOver };
const char* to_string(BoardBuild b);

struct TxPacket {
  std::vector<uint64_t> words;
  uint8_t destination = 0;
  uint64_t cycle = 0;  // cycles() during the cycle whose rising edge took its last word
};

class BoardDriver {
 public:
  static constexpr unsigned kWidth = 8;  // the default channel width (width())
  static constexpr unsigned kSlots = 2;  // rx buffer tiles = credits
  // rx slot size in words (sepia_board_top's SlotWords): a 16x16 tile with depth, two
  // words a pixel
  static constexpr unsigned kSlotWords = 512;

  explicit BoardDriver(bool traced = false, BoardBuild build = BoardBuild::kFull,
                       unsigned width = kWidth);
  BoardBuild build() const { return build_; }
  unsigned width() const { return width_; }
  static uint32_t build_ops(BoardBuild b);
  static double bare_cycles_per_second(BoardBuild b, uint64_t cycles);
  ~BoardDriver();
  BoardDriver(const BoardDriver&) = delete;
  BoardDriver& operator=(const BoardDriver&) = delete;

  void reset();
  void write_csr(unsigned addr, uint32_t value);
  uint32_t read_csr(unsigned addr);
  void configure_frame(const golden::BoardFrameConfig& cfg);
  void end_network();
  BoardStatus status();

  void push_rx_packet(std::vector<uint32_t> words);
  void push_rx_packet(std::vector<uint64_t> words);
  void push_local_tile(uint16_t tile, std::vector<uint32_t> px);
  void push_local_tile(uint16_t tile, std::vector<uint64_t> px);
  bool pop_tx_packet(TxPacket* p);
  size_t tx_packets() const { return tx_done_.size(); }
  // The answers the board's receiver gave, oldest first (removed): one a packet it finished.
  bool pop_rx_answer(RxAnswer* a) {
    if (answers_.empty()) return false;
    *a = answers_.front();
    answers_.pop_front();
    return true;
  }
  size_t rx_pending() const { return rx_q_.size(); }
  // The cycle each rx packet began (its first word offered, a credit in hand), oldest first
  // (removed): how long a packet waited in this queue for a receive slot, the link's flow
  // control holding it at its sender (network.h: the sender's timer does not run meanwhile).
  bool pop_rx_start(uint64_t* cycle) {
    if (rx_starts_.empty()) return false;
    *cycle = rx_starts_.front();
    rx_starts_.pop_front();
    return true;
  }
  size_t local_pending() const { return loc_q_.size(); }
  void set_ignore_rx_credits(bool ignore) { ignore_rx_credits_ = ignore; }
  void set_tx_auto_credit(bool on) { tx_auto_credit_ = on; }
  void set_faulty_dma(bool on);

  void set_stalls(const BoardStalls& s);
  uint64_t run(uint64_t max_cycles);
  uint64_t run_to_rest(uint64_t max_cycles);
  bool at_rest() const { return at_rest_; }
  void run_at_rest(uint64_t cycles);
  bool rest_detectable() const { return layout_known_ && stalls_quiet_ && !faulty_dma_; }
  bool quiescent();
  uint64_t cycles() const { return cycles_; }
  uint64_t handshake_violations() const {
    return rx_violations_ + loc_check_.violations() + tx_sink_.violations();
  }
  bool traced() const;
  void set_settle_low_phase(bool on) { settle_low_phase_ = on; }
  bool lazy_low_phase() const;
  std::vector<unsigned char> state_bytes() const;

  void open_trace(const std::string& path);
  void trace(bool on);
  void close_trace();
  void set_trace_time(uint64_t now_ps, uint64_t period_ps);

  struct Model;  // the Verilated model behind a plain interface (board_driver.cpp)
  template <class V, bool kTraced>
  struct ModelImpl;  // one for each Verilated class (board_driver.cpp)

 private:
  void cycle();
  // n cycles on the concrete model: the ports by name, the model's calls not virtual
  // (ModelImpl::clock calls it; board_driver.cpp, "The cycle, n times").
  template <class Impl>
  void clock_on(Impl& m, uint64_t n);
  // clock_on's cycles; kPlain: no stalls, no faulty DMA, no waveform, no settling eval
  template <bool kPlain, class Impl>
  void clock_cycles(Impl& m, uint64_t n);

  BoardBuild build_;
  unsigned width_;
  std::unique_ptr<Model> m_;
  BoardStalls stalls_;
  StallRng rng_;  // one sequence for every stall: rx idle, DMA idle, tx backpressure
  // rx source (the upstream transmitter): a packet starts only with a credit, idles
  // only between words; the link never waits (its word goes whether taken or not)
  std::deque<std::vector<uint64_t>> rx_q_;
  size_t rx_pos_ = 0;  // next word of rx_q_.front()
  stream::Source rx_src_;
  unsigned rx_credits_ = kSlots;
  bool ignore_rx_credits_ = false;
  bool rx_in_packet_ = false;
  bool rx_uncredited_ = false;  // the packet being sent started without a credit
  std::deque<uint64_t> rx_starts_;  // pop_rx_start
  // DMA source, and the check of its rules (the board drives only loc_ready_o)
  struct LocalTile {
    uint16_t tile;
    std::vector<uint64_t> px;
  };
  std::deque<LocalTile> loc_q_;
  size_t loc_pos_ = 0;
  stream::Source loc_src_;
  stream::Checker<std::pair<uint64_t, uint16_t>> loc_check_;  // {loc_data, loc_tile}
  // tx sink (the next hop), which checks the board's tx rules
  std::vector<uint64_t> tx_cur_;
  std::deque<TxPacket> tx_done_;
  std::deque<RxAnswer> answers_;
  unsigned tx_credit_return_ = 0;
  bool tx_auto_credit_ = false;
  stream::Sink<std::pair<uint64_t, bool>> tx_sink_;  // {tdata, tlast}
  uint64_t cycles_ = 0;
  bool settle_low_phase_ = false;
  uint64_t rx_violations_ = 0;  // the rx link's own rules (credits, tready)
  uint64_t trace_base_ps_ = 0, trace_base_cycle_ = 0, trace_period_ps_ = 15152;
  // Rest (run_to_rest): the driver's part of the state, which sets the model's inputs...
  struct DriverState {
    size_t rx_q, rx_pos;
    unsigned rx_credits;
    bool rx_in_packet, rx_offering;
    size_t loc_q, loc_pos;
    bool loc_offering;
    size_t tx_cur;
    unsigned tx_credit_return;
    bool operator==(const DriverState& o) const {
      return rx_q == o.rx_q && rx_pos == o.rx_pos && rx_credits == o.rx_credits &&
             rx_in_packet == o.rx_in_packet && rx_offering == o.rx_offering && loc_q == o.loc_q &&
             loc_pos == o.loc_pos && loc_offering == o.loc_offering && tx_cur == o.tx_cur &&
             tx_credit_return == o.tx_credit_return;
    }
  };
  DriverState driver_state() const;
  // ... and the model's, as bytes after the last cycle that moved nothing, compared but for
  // the free-running words (offset, size; sorted)
  static std::vector<std::pair<size_t, size_t>> free_running_state(bool traced, BoardBuild b,
                                                                   unsigned width);
  bool same_as_snapshot() const;
  void snapshot();
  void unrest();
  std::vector<std::pair<size_t, size_t>> free_running_;
  std::vector<unsigned char> rest_snap_;
  bool rest_snap_valid_ = false, at_rest_ = false;
  bool layout_known_ = false, stalls_quiet_ = true, faulty_dma_ = false;
};

}  // namespace sepia
