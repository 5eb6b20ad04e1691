// The Verilated blend core behind a plain interface, so that its users (today the blend
// core's own tests, tests/test_rtl_blend_core.cpp) never include Verilator's headers and
// the channel width is a run-time choice. The cycle loop itself is BlendRtlDriver
// (blend_rtl_driver.h). The cluster's boards use the whole board top (board_driver.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

namespace sepia {

// Random idle and backpressure, in percent of cycles; 0/0 is the stall-free run.
struct StallPattern {
  unsigned idle_percent = 0;
  unsigned backpressure_percent = 0;
  uint64_t seed = 1;
};

class BlendRtl {
 public:
  virtual ~BlendRtl() = default;
  virtual void set_stalls(const StallPattern& s) = 0;
  // The operator (golden::BlendOp code) for the pixels of the next begin(); default over.
  virtual void set_op(unsigned op) = 0;
  // Cycles from a pixel's input transfer to its output (stall-free n pixels take n + this).
  virtual unsigned latency_cycles() const = 0;
  // Starts streaming n pixel pairs (front = src, back = dst in Porter-Duff terms); the
  // arrays must stay valid until done().
  virtual void begin(const uint64_t* front, const uint64_t* back, uint64_t* out, size_t n) = 0;
  // Clocks up to max_cycles, stopping once every output has arrived; returns cycles clocked.
  virtual uint64_t run(uint64_t max_cycles) = 0;
  virtual bool done() const = 0;
  virtual uint64_t cycles() const = 0;
  virtual uint64_t handshake_violations() const = 0;
  virtual uint64_t stall_cycles() const = 0;
};

// The full core (rtl/sepia_blend_core.v: every golden::BlendOp, latency width + 2) at channel
// width 8, 12 or 16. Throws std::invalid_argument otherwise.
std::unique_ptr<BlendRtl> make_blend_core_rtl(unsigned width);

}  // namespace sepia
