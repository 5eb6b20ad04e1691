// A plain C++ cycle loop around a Verilated blend core, rtl/sepia_blend_core.v
// (Vsepia_blend_core<W>); no SystemC in here.
//
// It streams pixel pairs (src, dst; for "over" src is in front) into the core's valid/ready
// input with an operator (golden::BlendOp code: one for the run, or one per pixel) and
// optional depth words, and collects its output,
// optionally inserting random idle cycles on the source and random backpressure on the
// sink, and checks the handshake rules on the output every cycle. It is resumable
// (begin(), then run() in batches of cycles). The board wrapper and the simulation-speed
// anchor clock the whole board top instead (BoardDriver, board_driver.h).
#pragma once

#include <verilated.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "blend_rtl.h"
#include "rtl_coverage.h"
#include "stall_rng.h"

namespace sepia {

template <class Model>
class BlendRtlDriver {
 public:
  BlendRtlDriver()
      : ctx_(std::make_unique<VerilatedContext>()), m_(std::make_unique<Model>(ctx_.get())) {
    // $stop (an RTL assertion) then only prints and sets gotFinish, which cycle() turns
    // into an exception, instead of aborting the process.
    ctx_->fatalOnError(false);
    reset();
  }

  // Verilator 5 frees a model's scopes through the thread's current context, so make it
  // this model's: cores may be destroyed in any order.
  ~BlendRtlDriver() {
    write_rtl_coverage(*ctx_);  // only under SEPIA_RTL_COVERAGE (rtl_coverage.h)
    Verilated::threadContextp(ctx_.get());
    m_.reset();
  }
  BlendRtlDriver(const BlendRtlDriver&) = delete;
  BlendRtlDriver& operator=(const BlendRtlDriver&) = delete;

  void reset() {
    m_->rst_ni = 0;
    m_->in_valid_i = 0;
    m_->in_op_i = op_;
    m_->in_src_depth_i = 0;
    m_->in_dst_depth_i = 0;
    m_->out_ready_i = 1;
    for (int i = 0; i < 2; ++i) tick();
    m_->rst_ni = 1;
  }

  void set_stalls(const StallPattern& s) {
    stalls_ = s;
    rng_.seed(s.seed);
  }

  // The operator for every pixel of the next begin() (default over), or one per pixel
  // (ops[i], nullptr to go back to the single op); the array must stay valid until done().
  void set_op(unsigned op) { op_ = op; }
  void set_ops(const uint8_t* ops) { ops_ = ops; }
  // Depth words alongside the pixels (nullptr: depth 0 in, output depth not stored).
  void set_depth(const uint32_t* src_depth, const uint32_t* dst_depth, uint32_t* out_depth) {
    src_z_ = src_depth;
    dst_z_ = dst_depth;
    out_z_ = out_depth;
  }

  // Starts streaming n pixel pairs; src/dst/out must stay valid until done().
  void begin(const uint64_t* src, const uint64_t* dst, uint64_t* out, size_t n) {
    front_ = src;
    back_ = dst;
    out_ = out;
    n_ = n;
    in_pos_ = out_pos_ = 0;
    offering_ = false;
  }

  bool done() const { return out_pos_ == n_; }

  // Clocks up to max_cycles cycles, stopping early once every output has arrived.
  // Returns the number of cycles clocked.
  uint64_t run(uint64_t max_cycles) {
    uint64_t k = 0;
    for (; k < max_cycles && !done(); ++k) cycle();
    return k;
  }

  uint64_t cycles() const { return cycles_; }
  uint64_t handshake_violations() const { return violations_; }
  uint64_t stall_cycles() const { return stall_cycles_; }

 private:
  // Verilator 5 records $stop in the thread's current context: make it this model's.
  void eval() {
    Verilated::threadContextp(ctx_.get());
    m_->eval();
  }

  void check_stopped() const {
    if (ctx_->gotFinish())
      throw std::runtime_error("blend core RTL stopped at cycle " + std::to_string(cycles_) +
                               " ($stop or $finish: the assertion printed above)");
  }

  void tick() {
    m_->clk_i = 0;
    eval();
    m_->clk_i = 1;
    eval();
    check_stopped();
  }

  void cycle() {
    // A source may go idle only between transfers: once valid, it holds until accepted.
    if (!offering_ && in_pos_ < n_ && !rng_.chance(stalls_.idle_percent)) offering_ = true;
    m_->in_valid_i = offering_;
    if (offering_) {
      m_->in_src_i = front_[in_pos_];
      m_->in_dst_i = back_[in_pos_];
      m_->in_op_i = ops_ ? ops_[in_pos_] : op_;
      if (src_z_) m_->in_src_depth_i = src_z_[in_pos_];
      if (dst_z_) m_->in_dst_depth_i = dst_z_[in_pos_];
    }
    const bool accept = !rng_.chance(stalls_.backpressure_percent);
    m_->out_ready_i = accept;
    m_->clk_i = 0;
    eval();

    const bool out_valid = m_->out_valid_o;
    const uint64_t out_data = m_->out_data_o;
    const uint32_t out_depth = m_->out_depth_o;
    if (held_valid_ && (!out_valid || out_data != held_data_ || out_depth != held_depth_))
      ++violations_;
    held_valid_ = out_valid && !accept;
    held_data_ = out_data;
    held_depth_ = out_depth;
    if (out_valid && accept) {
      if (out_pos_ >= n_)
        throw std::logic_error("blend core produced more pixels than it was given");
      if (out_z_) out_z_[out_pos_] = out_depth;
      out_[out_pos_++] = out_data;
    }
    if (out_valid && !accept) ++stall_cycles_;
    const bool in_fire = offering_ && m_->in_ready_o;

    m_->clk_i = 1;
    eval();
    check_stopped();
    if (in_fire) {
      ++in_pos_;
      offering_ = false;
    }
    ++cycles_;
  }

  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Model> m_;
  StallPattern stalls_;
  StallRng rng_;
  const uint64_t* front_ = nullptr;
  const uint64_t* back_ = nullptr;
  uint64_t* out_ = nullptr;
  unsigned op_ = 3;  // golden::BlendOp::kOver
  const uint8_t* ops_ = nullptr;
  const uint32_t* src_z_ = nullptr;
  const uint32_t* dst_z_ = nullptr;
  uint32_t* out_z_ = nullptr;
  size_t n_ = 0, in_pos_ = 0, out_pos_ = 0;
  bool offering_ = false;
  bool held_valid_ = false;
  uint64_t held_data_ = 0;
  uint32_t held_depth_ = 0;
  uint64_t cycles_ = 0, violations_ = 0, stall_cycles_ = 0;
};

}  // namespace sepia
