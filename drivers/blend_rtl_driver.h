// A plain C++ cycle loop around a Verilated blend core, rtl/sepia_blend_core.v
// (Vsepia_blend_core<W>); no SystemC in here.
//
// It streams pixel pairs (src, dst; for "over" src is in front) into the core's valid/ready
// input with an operator (golden::BlendOp code: one for the run, or one per pixel) and
// optional depth words, and collects its output, through the valid/ready harness
// (stream_harness.h): a source with random idle cycles, a sink with random backpressure
// that checks the handshake rules on the output every cycle. It is resumable (begin(),
// then run() in batches of cycles). Its user is the blend core's test
// (tests/test_rtl_blend_core.cpp); the board wrapper and the simulation-speed anchor clock
// the whole board top instead (BoardDriver, board_driver.h).
#pragma once

#include <verilated.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "golden_blend.h"
#include "stall_rng.h"
#include "stream_harness.h"
#include "verilated_model.h"

namespace sepia {

// Random idle and backpressure, in percent of cycles; 0/0 is the stall-free run.
struct StallPattern {
  unsigned idle_percent = 0;
  unsigned backpressure_percent = 0;
  uint64_t seed = 1;
};

template <class Model>
class BlendRtlDriver {
 public:
  BlendRtlDriver() { reset(); }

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
    rng_.seed(s.seed);
    src_.set_pause_generator(stream::Pause(&rng_, s.idle_percent));
    sink_.set_pause_generator(stream::Pause(&rng_, s.backpressure_percent));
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
    src_.reset();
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
  uint64_t handshake_violations() const { return sink_.violations(); }
  uint64_t stall_cycles() const { return sink_.stall_cycles(); }

 private:
  void eval() { m_.eval(); }

  void check_stopped() const {
    if (m_.stopped())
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
    // The source may go idle only between transfers: once valid, it holds until accepted.
    // Its idle and the sink's backpressure draw from one rng_, source first.
    const bool offer = src_.drive(in_pos_ < n_);
    m_->in_valid_i = offer;
    if (offer) {
      m_->in_src_i = front_[in_pos_];
      m_->in_dst_i = back_[in_pos_];
      m_->in_op_i = ops_ ? ops_[in_pos_] : op_;
      if (src_z_) m_->in_src_depth_i = src_z_[in_pos_];
      if (dst_z_) m_->in_dst_depth_i = dst_z_[in_pos_];
    }
    m_->out_ready_i = sink_.drive();
    m_->clk_i = 0;
    eval();

    const uint64_t out_data = m_->out_data_o;
    const uint32_t out_depth = m_->out_depth_o;
    if (sink_.take(m_->out_valid_o, {out_data, out_depth})) {
      if (out_pos_ >= n_)
        throw std::logic_error("blend core produced more pixels than it was given");
      if (out_z_) out_z_[out_pos_] = out_depth;
      out_[out_pos_++] = out_data;
    }
    src_.fire(m_->in_ready_o);

    m_->clk_i = 1;
    eval();
    check_stopped();
    if (src_.advance()) ++in_pos_;
    ++cycles_;
  }

  VerilatedModel<Model> m_;  // its own context; $stop is turned into an exception
  StallRng rng_;
  stream::Source src_;
  stream::Sink<std::pair<uint64_t, uint32_t>> sink_;  // {out_data, out_depth}
  const uint64_t* front_ = nullptr;
  const uint64_t* back_ = nullptr;
  uint64_t* out_ = nullptr;
  unsigned op_ = static_cast<unsigned>(golden::BlendOp::kOver);
  const uint8_t* ops_ = nullptr;
  const uint32_t* src_z_ = nullptr;
  const uint32_t* dst_z_ = nullptr;
  uint32_t* out_z_ = nullptr;
  size_t n_ = 0, in_pos_ = 0, out_pos_ = 0;
  uint64_t cycles_ = 0;
};

}  // namespace sepia
