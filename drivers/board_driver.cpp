#include "board_driver.h"

#include <verilated.h>
#include <verilated_fst_c.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "Vsepia_board_top.h"
#include "Vsepia_board_top_over.h"
#include "Vsepia_board_top_traced.h"
#include "Vsepia_board_top_traced___024root.h"
#include "Vsepia_board_top_w12.h"
#include "Vsepia_board_top_w16.h"
// The models' roots (their whole state, for BoardDriver::at_rest). A build that stands
// one model in for another (tests/mismatch_tests.cmake: the traced mutant for all three)
// has only the roots of the models it has.
#if __has_include("Vsepia_board_top___024root.h")
#include "Vsepia_board_top___024root.h"
#endif
#if __has_include("Vsepia_board_top_over___024root.h")
#include "Vsepia_board_top_over___024root.h"
#endif
#if __has_include("Vsepia_board_top_w12___024root.h")
#include "Vsepia_board_top_w12___024root.h"
#endif
#if __has_include("Vsepia_board_top_w16___024root.h")
#include "Vsepia_board_top_w16___024root.h"
#endif
#include "clock_edge_memory.h"
#include "verilated_model.h"

namespace sepia {

static_assert(sizeof(decltype(Vsepia_board_top::csr_addr_i)) * 8 == csr::kAddrBits &&
                  sizeof(decltype(Vsepia_board_top::csr_wdata_i)) * 8 == csr::kDataBits,
              "the register bus ports are csr::kAddrBits and csr::kDataBits wide");

// The ports of any model, by pointer, for the calls between cycles (reset, the register
// bus, the checks); the cycle itself runs on the concrete model (clock(), clock_on).
struct BoardDriver::Model {
  virtual ~Model() = default;
  // n cycles of BoardDriver::clock_on, on this model: one virtual call a batch.
  virtual void clock(BoardDriver& d, uint64_t n) = 0;
  // n bare cycles (bare_cycles_per_second): the clock alone, as clock_on clocks it.
  virtual void clock_bare(uint64_t n) = 0;
  virtual void eval() = 0;
  // clk_i to 0, and the clock's low phase: an eval when `settle` (or when the model's edge
  // memory is not known, below), else only Verilator's memory of the clock set to 0.
  virtual void lower_clock(bool settle) = 0;
  // lower_clock(false) evaluates nothing: this model's edge memory is known.
  virtual bool lazy_low_phase() const = 0;
  virtual bool traced() const = 0;
  virtual void open_trace(const std::string& path) = 0;
  virtual void close_trace() = 0;
  virtual void dump(uint64_t time) = 0;
  // The model's whole state (every register, net and port: Verilator's root), as bytes,
  // and the bytes of it that are the waveform writer's bookkeeping, not the design's.
  virtual const unsigned char* state() const = 0;
  virtual size_t state_size() const = 0;
  virtual std::pair<size_t, size_t> trace_bookkeeping() const = 0;  // offset, size
  bool tracing = false;

  // the inputs set, and the outputs read, outside clock_on's cycles
  uint8_t *clk, *rst_ni, *csr_addr, *csr_we, *rx_tvalid, *rx_tlast, *tx_tready, *tx_credit;
  uint8_t *loc_valid, *frame_done;
  uint32_t *csr_wdata, *csr_rdata;
  // A pixel-wide port (4 x the channel width): 32 bits at 8-bit channels, Verilator's
  // 64-bit QData at 12 and 16.
  struct Word {
    uint32_t* p32 = nullptr;
    uint64_t* p64 = nullptr;
    void bind(uint32_t* p) { p32 = p; }
    void bind(uint64_t* p) { p64 = p; }
    void set(uint64_t v) {
      if (p64) {
        *p64 = v;
      } else {
        *p32 = static_cast<uint32_t>(v);
      }
    }
  };
  Word rx_tdata, loc_data;
  uint16_t* loc_tile;
};

namespace {

// A model verilated with tracing keeps, in its root, which signals changed since the last
// dump: the waveform writer's bookkeeping, not the design's state.
template <class R, class = void>
struct HasTraceActivity : std::false_type {};
template <class R>
struct HasTraceActivity<R, std::void_t<decltype(std::declval<R&>().__Vm_traceActivity)>>
    : std::true_type {};

}  // namespace

template <class V, bool kTraced>
struct BoardDriver::ModelImpl final : BoardDriver::Model {
  ModelImpl() : v(kTraced) {
    clk = &v->clk_i;
    rst_ni = &v->rst_ni;
    csr_addr = &v->csr_addr_i;
    csr_we = &v->csr_we_i;
    csr_wdata = &v->csr_wdata_i;
    csr_rdata = &v->csr_rdata_o;
    rx_tvalid = &v->net_rx_tvalid_i;
    rx_tdata.bind(&v->net_rx_tdata_i);
    rx_tlast = &v->net_rx_tlast_i;
    tx_tready = &v->net_tx_tready_i;
    tx_credit = &v->net_tx_credit_i;
    loc_valid = &v->loc_valid_i;
    loc_data.bind(&v->loc_data_i);
    loc_tile = &v->loc_tile_i;
    frame_done = &v->frame_done_o;
    root = v->rootp;
  }
  ~ModelImpl() override { close_trace(); }  // the trace before the model (v's destructor)
  void clock(BoardDriver& d, uint64_t n) override { d.clock_on(*this, n); }
  void clock_bare(uint64_t n) override {
    v.enter();
    for (uint64_t k = 0; k < n; ++k) {
      lower_clock(false);
      root->clk_i = 1;
      v.eval_entered();
    }
  }
  void eval() override { v.eval(); }
  void lower_clock(bool settle) override {
    root->clk_i = 0;
    if constexpr (kClockMemoryKnown<Root>) {
      if (!settle) {
        forget_clock_high(root);
        return;
      }
    }
    v.eval();
  }
  bool lazy_low_phase() const override { return kClockMemoryKnown<Root>; }
  const unsigned char* state() const override {
    return reinterpret_cast<const unsigned char*>(root);
  }
  size_t state_size() const override { return sizeof(*root); }
  std::pair<size_t, size_t> trace_bookkeeping() const override {
    if constexpr (HasTraceActivity<Root>::value) {
      const auto& a = root->__Vm_traceActivity;
      return {static_cast<size_t>(reinterpret_cast<const unsigned char*>(&a) - state()), sizeof(a)};
    } else {
      return {0, 0};
    }
  }
  bool traced() const override { return kTraced; }
  void open_trace(const std::string& path) override {
    if constexpr (!kTraced) {
      (void)path;
      throw std::logic_error("open_trace: this board model was built without tracing");
    } else {
      close_trace();
      fst = std::make_unique<VerilatedFstC>();
      v->trace(fst.get(), 99);
      fst->open(path.c_str());
      if (!fst->isOpen()) throw std::runtime_error("cannot open trace file " + path);
      tracing = true;
    }
  }
  void close_trace() override {
    if constexpr (kTraced) {
      if (fst) fst->close();
      fst.reset();
    }
    tracing = false;
  }
  void dump(uint64_t t) override {
    if constexpr (kTraced) {
      if (fst && tracing) fst->dump(t);
    } else {
      (void)t;
    }
  }

  VerilatedModel<V> v;  // its own context; $stop is turned into an exception by cycle()
  using Root = std::remove_pointer_t<decltype(std::declval<V>().rootp)>;
  Root* root = nullptr;
  std::unique_ptr<VerilatedFstC> fst;
};

const char* to_string(BoardBuild b) { return b == BoardBuild::kOver ? "over" : "full"; }

namespace {

std::unique_ptr<BoardDriver::Model> make_model(bool traced, BoardBuild build, unsigned width) {
  if (width != 8) {
    // 12 and 16 bits: one build each, untraced with every operator (rtl/CMakeLists.txt).
    if (traced || build != BoardBuild::kFull || (width != 12 && width != 16)) {
      throw std::invalid_argument("BoardDriver: no " + std::string(traced ? "traced " : "") +
                                  to_string(build) + " board build at " + std::to_string(width) +
                                  "-bit channels (12 and 16 bits: untraced, full only)");
    }
    if (width == 12) return std::make_unique<BoardDriver::ModelImpl<Vsepia_board_top_w12, false>>();
    return std::make_unique<BoardDriver::ModelImpl<Vsepia_board_top_w16, false>>();
  }
  if (traced) return std::make_unique<BoardDriver::ModelImpl<Vsepia_board_top_traced, true>>();
  if (build == BoardBuild::kOver)
    return std::make_unique<BoardDriver::ModelImpl<Vsepia_board_top_over, false>>();
  return std::make_unique<BoardDriver::ModelImpl<Vsepia_board_top, false>>();
}

}  // namespace

uint32_t BoardDriver::build_ops(BoardBuild b) {
  using golden::BlendOp;
  if (b == BoardBuild::kOver) {
    return (1u << static_cast<unsigned>(BlendOp::kSrc)) |
           (1u << static_cast<unsigned>(BlendOp::kOver));  // rtl/CMakeLists.txt: OpMask=10
  }
  return (1u << golden::kBlendOpCount) - 1;
}

BoardDriver::BoardDriver(bool traced, BoardBuild build, unsigned width)
    : build_(build), width_(width), m_(make_model(traced, build, width)) {
  // Once per model class: every board of a build has the same layout. Boards may be made
  // on several threads (benchmarks, tests).
  static std::mutex mu;
  static std::vector<std::pair<size_t, size_t>> found[3][2][2];
  static bool done[3][2][2] = {};
  const int b = build == BoardBuild::kOver ? 1 : 0, t = traced ? 1 : 0;
  const int w = width == 8 ? 0 : width == 12 ? 1 : 2;
  {
    const std::lock_guard<std::mutex> lock(mu);
    if (!done[w][t][b]) {
      found[w][t][b] = free_running_state(traced, build, width);
      done[w][t][b] = true;
    }
    free_running_ = found[w][t][b];
  }
  std::sort(free_running_.begin(), free_running_.end());
  // More than the counter, the read port and a temporary or two: the layout is not what
  // this was written for, so never claim rest (the board is then clocked every cycle).
  layout_known_ = std::count_if(free_running_.begin(), free_running_.end(),
                                [](const auto& r) { return r.second == 4; }) <= 4;
  rest_snap_.resize(m_->state_size());
  reset();
}

double BoardDriver::bare_cycles_per_second(BoardBuild b, uint64_t cycles) {
  const std::unique_ptr<Model> m = make_model(false, b, 8);
  *m->rst_ni = 0;
  *m->csr_we = *m->rx_tvalid = *m->loc_valid = *m->tx_credit = 0;
  *m->tx_tready = 1;
  for (int i = 0; i < 4; ++i) {
    *m->clk = i & 1;
    m->eval();
  }
  *m->rst_ni = 1;
  const auto t0 = std::chrono::steady_clock::now();
  // The clock as cycle() drives it: no low-phase eval where the model allows it.
  m->clock_bare(cycles);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s > 0 ? cycles / s : 0;
}

BoardDriver::~BoardDriver() = default;

bool BoardDriver::traced() const { return m_->traced(); }

void BoardDriver::reset() {
  rx_q_.clear();
  loc_q_.clear();
  tx_done_.clear();
  answers_.clear();
  rx_starts_.clear();
  tx_cur_.clear();
  rx_pos_ = loc_pos_ = 0;
  rx_credits_ = kSlots;
  rx_in_packet_ = rx_uncredited_ = false;
  rx_src_.reset();
  loc_src_.reset();
  loc_check_.reset();
  tx_sink_.reset();
  tx_credit_return_ = 0;
  unrest();
  *m_->rst_ni = 0;
  *m_->csr_we = 0;
  *m_->rx_tvalid = 0;
  *m_->loc_valid = 0;
  *m_->tx_tready = 1;
  *m_->tx_credit = 0;
  for (int i = 0; i < 2; ++i) cycle();
  *m_->rst_ni = 1;
}

void BoardDriver::set_stalls(const BoardStalls& s) {
  stalls_ = s;
  // Random stalls draw from rng_ on idle cycles too: a board with them is never at rest.
  stalls_quiet_ =
      s.rx_idle_percent == 0 && s.local_idle_percent == 0 && s.tx_backpressure_percent == 0;
  unrest();
  rng_.seed(s.seed);
  rx_src_.set_pause_generator(stream::Pause(&rng_, s.rx_idle_percent));
  loc_src_.set_pause_generator(stream::Pause(&rng_, s.local_idle_percent));
  tx_sink_.set_pause_generator(stream::Pause(&rng_, s.tx_backpressure_percent));
}

void BoardDriver::set_faulty_dma(bool on) {
  loc_src_.set_withdraw(on ? stream::Pause(&rng_, 50) : stream::Pause());
  faulty_dma_ = on;
  unrest();
}

void BoardDriver::write_csr(unsigned addr, uint32_t value) {
  *m_->csr_addr = static_cast<uint8_t>(addr);
  *m_->csr_wdata = value;
  *m_->csr_we = 1;
  unrest();
  cycle();
  *m_->csr_we = 0;
}

uint32_t BoardDriver::read_csr(unsigned addr) {
  *m_->csr_addr = static_cast<uint8_t>(addr);
  m_->eval();
  return *m_->csr_rdata;
}

void BoardDriver::configure_frame(const golden::BoardFrameConfig& c) {
  if (!(build_ops(build_) >> static_cast<unsigned>(c.op) & 1u)) {
    throw std::invalid_argument(std::string("configure_frame: the '") + to_string(build_) +
                                "' board build has no operator " +
                                std::to_string(static_cast<unsigned>(c.op)));
  }
  write_csr(csr::kOp, static_cast<uint32_t>(c.op) | (c.local_front ? csr::kOpLocalFront : 0u));
  write_csr(csr::kNode, c.node | (uint32_t{c.next_hop} << csr::kNodeNextHopShift));
  write_csr(csr::kFrame, c.frame);
  write_csr(csr::kTileWords, c.tile_words);
  write_csr(csr::kTileIds, c.tile_ids);
  write_csr(csr::kTileCount, c.net_tiles | (uint32_t{c.local_tiles} << csr::kTileCountLocalShift));
  write_csr(csr::kCtrl, csr::kCtrlStart);
}

void BoardDriver::end_network() { write_csr(csr::kCtrl, csr::kCtrlNetEnd); }

BoardStatus BoardDriver::status() {
  BoardStatus s;
  const uint32_t st = read_csr(csr::kStatus);
  s.frame_active = st & csr::kStatusActive;
  s.frame_done = st & csr::kStatusDone;
  s.tx_credits = (st >> csr::kStatusCreditsShift) & csr::kStatusCreditsMask;
  // Each counter by its name in the map: the order is csr::'s (held to rtl/sepia_defs.vh).
  const std::pair<uint32_t*, unsigned> f[] = {{&s.net_in, csr::kNetIn},
                                              {&s.tiles_out, csr::kTilesOut},
                                              {&s.crc_errors, csr::kCrcErrors},
                                              {&s.header_errors, csr::kHeaderErrors},
                                              {&s.length_errors, csr::kLengthErrors},
                                              {&s.overflows, csr::kOverflows},
                                              {&s.rx_drops, csr::kRxDrops},
                                              {&s.stale, csr::kStale},
                                              {&s.net_bad, csr::kNetBad},
                                              {&s.local_bad, csr::kLocalBad},
                                              {&s.blended, csr::kBlended},
                                              {&s.pass_net, csr::kPassNet},
                                              {&s.pass_local, csr::kPassLocal},
                                              {&s.tx_stall_cycles, csr::kTxStallCycles},
                                              {&s.credit_wait_cycles, csr::kCreditWaitCycles},
                                              {&s.cycles, csr::kCycles},
                                              {&s.frames_done, csr::kFramesDone},
                                              {&s.acks_sent, csr::kAcksSent},
                                              {&s.nacks_sent, csr::kNacksSent},
                                              {&s.duplicates, csr::kDuplicates}};
  static_assert(sizeof(f) / sizeof(f[0]) == csr::kCounters, "a counter without a field");
  for (const auto& [field, addr] : f) *field = read_csr(addr);
  return s;
}

void BoardDriver::push_rx_packet(std::vector<uint32_t> words) {
  push_rx_packet(std::vector<uint64_t>(words.begin(), words.end()));
}

void BoardDriver::push_rx_packet(std::vector<uint64_t> words) {
  if (words.empty()) throw std::invalid_argument("push_rx_packet: empty packet");
  rx_q_.push_back(std::move(words));
  unrest();
}

void BoardDriver::push_local_tile(uint16_t tile, std::vector<uint32_t> px) {
  push_local_tile(tile, std::vector<uint64_t>(px.begin(), px.end()));
}

void BoardDriver::push_local_tile(uint16_t tile, std::vector<uint64_t> px) {
  if (px.empty()) throw std::invalid_argument("push_local_tile: empty tile");
  loc_q_.push_back({tile, std::move(px)});
  unrest();
}

bool BoardDriver::pop_tx_packet(TxPacket* p) {
  if (tx_done_.empty()) return false;
  *p = std::move(tx_done_.front());
  tx_done_.pop_front();
  if (!tx_auto_credit_) {
    ++tx_credit_return_;
    unrest();
  }
  return true;
}

bool BoardDriver::quiescent() {
  if (!rx_q_.empty() || !loc_q_.empty() || !tx_cur_.empty()) return false;
  if (!*m_->frame_done) return false;
  const uint32_t started =
      read_csr(csr::kBlended) + read_csr(csr::kPassNet) + read_csr(csr::kPassLocal);
  return read_csr(csr::kTilesOut) == started;
}

uint64_t BoardDriver::run(uint64_t max_cycles) {
  // quiescent() before every 64th cycle, the cycles between in one batch.
  uint64_t k = 0;
  while (k < max_cycles && !quiescent()) {
    const uint64_t n = std::min<uint64_t>(64, max_cycles - k);
    m_->clock(*this, n);
    k += n;
  }
  return k;
}

void BoardDriver::cycle() { m_->clock(*this, 1); }

// The cycle, n times. On the concrete model: its ports by name, its calls (the clock, the
// eval, the stop check) inlined, not virtual, and a batch of cycles in one call (run()
// clocks up to 64 between its checks); bench/README.md, "Profile of the board top",
// counts what that saved.
template <class Impl>
void BoardDriver::clock_on(Impl& m, uint64_t n) {
  // A batch with no random stall, no faulty DMA source, no waveform and no settling eval
  // (every plain-loop and co-simulation batch without --stalls) takes the cycle compiled
  // with those off: their tests folded away, the same cycle otherwise (tested: "the plain
  // cycle ..." in tests/test_rtl_board_top.cpp).
  if (stalls_quiet_ && !faulty_dma_ && !m.tracing && !settle_low_phase_) {
    clock_cycles<true>(m, n);
  } else {
    clock_cycles<false>(m, n);
  }
}

template <bool kPlain, class Impl>
void BoardDriver::clock_cycles(Impl& m, uint64_t n) {
  // The ports in the model's root, where they live (the model's own port members are
  // references to them: one load more each).
  auto* const v = m.root;
  using RxData = std::remove_reference_t<decltype(v->net_rx_tdata_i)>;
  using LocData = std::remove_reference_t<decltype(v->loc_data_i)>;
  m.v.enter();  // this model's context, for the batch's evals (and a settling eval's)
  // Set between batches only: the reset (reset()), tracing (trace()) and settling.
  const bool running = v->rst_ni;
  const bool tracing = !kPlain && m.tracing, settle = !kPlain && (tracing || settle_low_phase_);
  for (uint64_t k = 0; k < n; ++k) {
    // rx source: a packet starts only with a credit; idle only between words. The pause
    // generators all draw from rng_, in this order: rx, DMA, tx (a seed replays a run).
    if (!rx_q_.empty() && running && !rx_in_packet_ && (rx_credits_ > 0 || ignore_rx_credits_)) {
      rx_in_packet_ = true;
      rx_uncredited_ = rx_credits_ == 0;
      if (rx_credits_ > 0) --rx_credits_;
      rx_starts_.push_back(cycles_);
    }
    const bool rx_offer = rx_src_.drive<kPlain>(!rx_q_.empty() && running && rx_in_packet_);
    v->net_rx_tvalid_i = rx_offer;
    // The word offered is the packet's last (read again below: a word that goes was offered
    // this cycle, at this rx_pos_; likewise the DMA's).
    bool rx_last = false, loc_last = false;
    if (rx_offer) {
      const auto& w = rx_q_.front();
      v->net_rx_tdata_i = static_cast<RxData>(w[rx_pos_]);
      rx_last = rx_pos_ + 1 == w.size();
    }
    v->net_rx_tlast_i = rx_last;
    // DMA source: once valid, holds until accepted (unless set_faulty_dma(true)).
    const bool loc_offer = loc_src_.drive<kPlain>(!loc_q_.empty() && running);
    v->loc_valid_i = loc_offer;
    if (loc_offer) {
      const LocalTile& t = loc_q_.front();
      v->loc_data_i = static_cast<LocData>(t.px[loc_pos_]);
      v->loc_tile_i = t.tile;
      loc_last = loc_pos_ + 1 == t.px.size();
    }
    // tx sink
    v->net_tx_tready_i = tx_sink_.drive<kPlain>();
    const bool tx_credit = tx_credit_return_ > 0;
    v->net_tx_credit_i = tx_credit;
    tx_credit_return_ -= tx_credit;

    // The clock's low phase. Every output read below until the rising edge is a register's
    // (the tx stream, the answer, the credit; the rx link's tready is constant), so its value
    // is the last edge's, and the low-phase eval only repeats the input logic that the edge's
    // eval runs again: it is skipped (lower_clock) unless a waveform records the phase. The
    // one output that follows inputs, loc_ready_o, is read after the edge, as the board
    // registered it there (loc_taken_o).
    m.lower_clock(settle);
    if (tracing) m.dump(trace_base_ps_ + (cycles_ - trace_base_cycle_) * trace_period_ps_);

    // The board's tx rules, checked by the sink.
    const uint64_t td = v->net_tx_tdata_o;
    const bool tl = v->net_tx_tlast_o;
    if (tx_sink_.take<kPlain>(v->net_tx_tvalid_o, {td, tl})) {
      tx_cur_.push_back(td);
      if (tl) {
        TxPacket p;
        p.words = std::move(tx_cur_);
        p.destination = static_cast<uint8_t>(p.words[0] >> 8);
        p.cycle = cycles_;
        tx_done_.push_back(std::move(p));
        tx_cur_.clear();
        // The next packet is most likely as long: one allocation, not one at each doubling.
        tx_cur_.reserve(tx_done_.back().words.size());
        if (tx_auto_credit_) ++tx_credit_return_;
      }
    }
    // The receiver's answer (a registered pulse): back to the packet's sender.
    if (v->net_rx_ans_valid_o)
      answers_.push_back({v->net_rx_ans_nack_o != 0, v->net_rx_ans_seq_o, cycles_});
    if (rx_offer && !v->net_rx_tready_o) ++rx_violations_;  // the link never waits
    if (rx_offer && rx_uncredited_) ++rx_violations_;  // a word of a packet sent without credit
    rx_src_.fire(true);  // the word goes: the link does not wait for tready
    const bool rx_credit = v->net_rx_credit_o;

    v->clk_i = 1;
    m.v.eval_entered();
    if (tracing)
      m.dump(trace_base_ps_ + (cycles_ - trace_base_cycle_) * trace_period_ps_ +
             trace_period_ps_ / 2);
    // The board only drives loc_ready_o, which may do anything; the rules are the source's
    // (this driver's): a word offered and not taken stays offered, unchanged. loc_taken_o is
    // loc_valid_i && loc_ready_o at the edge just clocked: ready, where the word was offered.
    const bool loc_taken = v->loc_taken_o;
    loc_check_.check(loc_offer, loc_taken, {v->loc_data_i, v->loc_tile_i});
    loc_src_.fire(loc_taken);
    // (checked before a stop is thrown: a broken rule is counted whether the RTL's
    // assertion on it fired or not)
    if (m.v.stopped())
      throw std::runtime_error("board RTL stopped at cycle " + std::to_string(cycles_) +
                               " ($stop or $finish: the assertion printed above)");

    if (rx_credit && running) {
      if (rx_credits_ >= kSlots && !ignore_rx_credits_) ++rx_violations_;  // more than it had
      ++rx_credits_;
    }
    if (rx_src_.advance()) {
      ++rx_pos_;
      if (rx_last) {
        rx_q_.pop_front();
        rx_pos_ = 0;
        rx_in_packet_ = false;
      }
    }
    if (loc_src_.advance()) {
      ++loc_pos_;
      if (loc_last) {
        loc_q_.pop_front();
        loc_pos_ = 0;
      }
    }
    ++cycles_;
  }
}

// The bytes of a model's state that change on every cycle of a board at rest: the CYCLES
// counter (free-running, read only through the register bus), the register read port
// (which shows it, with csr_addr at CYCLES) and Verilator's temporaries of them. Found on a
// board of the same build sitting out of reset with idle inputs, as aligned 32-bit words;
// the waveform writer's bookkeeping is left out too. Found once per build.
std::vector<std::pair<size_t, size_t>> BoardDriver::free_running_state(bool traced,
                                                                       BoardBuild build,
                                                                       unsigned width) {
  const std::unique_ptr<Model> m = make_model(traced, build, width);
  auto tick = [&] {
    *m->clk = 0;
    m->eval();
    *m->clk = 1;
    m->eval();
  };
  *m->rst_ni = 0;
  *m->csr_we = *m->rx_tvalid = *m->loc_valid = *m->tx_credit = *m->rx_tlast = 0;
  m->rx_tdata.set(0);
  m->loc_data.set(0);
  *m->csr_wdata = 0;
  *m->loc_tile = 0;
  *m->tx_tready = 1;
  *m->csr_addr = csr::kCycles;
  for (int i = 0; i < 2; ++i) tick();
  *m->rst_ni = 1;
  for (int i = 0; i < 16; ++i) tick();  // out of reset: the board settles
  const size_t n = m->state_size() / 4;
  std::vector<bool> runs(n, false);
  std::vector<unsigned char> before(m->state(), m->state() + m->state_size());
  for (int c = 0; c < 4; ++c) {
    tick();
    for (size_t w = 0; w < n; ++w) {
      if (std::memcmp(before.data() + 4 * w, m->state() + 4 * w, 4) != 0) runs[w] = true;
    }
    std::memcpy(before.data(), m->state(), before.size());
  }
  std::vector<std::pair<size_t, size_t>> r;
  for (size_t w = 0; w < n; ++w) {
    if (runs[w]) r.emplace_back(4 * w, 4);
  }
  const auto tb = m->trace_bookkeeping();
  if (tb.second) r.push_back(tb);
  std::sort(r.begin(), r.end());
  // Overlapping ranges (the bookkeeping over a free-running word) merged, for the compare.
  std::vector<std::pair<size_t, size_t>> merged;
  for (const auto& [off, len] : r) {
    if (!merged.empty() && off <= merged.back().first + merged.back().second) {
      const size_t end = std::max(merged.back().first + merged.back().second, off + len);
      merged.back().second = end - merged.back().first;
    } else {
      merged.emplace_back(off, len);
    }
  }
  return merged;
}

BoardDriver::DriverState BoardDriver::driver_state() const {
  return DriverState{rx_q_.size(),       rx_pos_,          rx_credits_, rx_in_packet_,
                     rx_src_.offering(), loc_q_.size(),    loc_pos_,    loc_src_.offering(),
                     tx_cur_.size(),     tx_credit_return_};
}

void BoardDriver::unrest() {
  at_rest_ = false;
  rest_snap_valid_ = false;
}

bool BoardDriver::same_as_snapshot() const {
  // Compare between the free-running words (sorted, disjoint ranges).
  const unsigned char* now = m_->state();
  size_t pos = 0;
  for (const auto& [off, len] : free_running_) {
    if (std::memcmp(now + pos, rest_snap_.data() + pos, off - pos) != 0) return false;
    pos = off + len;
  }
  return std::memcmp(now + pos, rest_snap_.data() + pos, rest_snap_.size() - pos) == 0;
}

void BoardDriver::snapshot() {
  std::memcpy(rest_snap_.data(), m_->state(), rest_snap_.size());
  rest_snap_valid_ = true;
}

uint64_t BoardDriver::run_to_rest(uint64_t max_cycles) {
  uint64_t k = 0;
  while (k < max_cycles && !at_rest_) {
    const DriverState before = driver_state();
    cycle();
    ++k;
    if (!rest_detectable()) continue;
    if (!(driver_state() == before)) {
      rest_snap_valid_ = false;  // a word moved, a credit went: not at rest
      continue;
    }
    if (rest_snap_valid_ && same_as_snapshot()) {
      at_rest_ = true;
    } else {
      snapshot();
    }
  }
  return k;
}

void BoardDriver::run_at_rest(uint64_t cycles) {
  if (!at_rest_) throw std::logic_error("run_at_rest: the board is not at rest");
  if (!rest_snap_valid_) snapshot();
  for (uint64_t k = 0; k < cycles; ++k) {
    const DriverState before = driver_state();
    cycle();
    if (!(driver_state() == before) || !same_as_snapshot()) {
      throw std::logic_error("run_at_rest: the board changed at cycle " + std::to_string(cycles_) +
                             " after it was found at rest");
    }
  }
}

std::vector<unsigned char> BoardDriver::state_bytes() const {
  return std::vector<unsigned char>(m_->state(), m_->state() + m_->state_size());
}

bool BoardDriver::lazy_low_phase() const { return !settle_low_phase_ && m_->lazy_low_phase(); }

void BoardDriver::open_trace(const std::string& path) { m_->open_trace(path); }
void BoardDriver::trace(bool on) {
  if (!m_->traced()) throw std::logic_error("trace: this board model was built without tracing");
  m_->tracing = on;
}
void BoardDriver::close_trace() { m_->close_trace(); }
void BoardDriver::set_trace_time(uint64_t now_ps, uint64_t period_ps) {
  trace_base_ps_ = now_ps;
  trace_base_cycle_ = cycles_;
  trace_period_ps_ = period_ps;
}

}  // namespace sepia
