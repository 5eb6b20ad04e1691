#include "blend_rtl.h"

#include <stdexcept>
#include <string>

#include "Vsepia_blend_core12.h"
#include "Vsepia_blend_core16.h"
#include "Vsepia_blend_core8.h"
#include "blend_rtl_driver.h"

namespace sepia {
namespace {

template <class Model>
class BlendRtlImpl final : public BlendRtl {
 public:
  explicit BlendRtlImpl(unsigned latency) : latency_(latency) {}
  void set_stalls(const StallPattern& s) override { d_.set_stalls(s); }
  void set_op(unsigned op) override { d_.set_op(op); }
  unsigned latency_cycles() const override { return latency_; }
  void begin(const uint64_t* f, const uint64_t* b, uint64_t* o, size_t n) override {
    d_.begin(f, b, o, n);
  }
  uint64_t run(uint64_t max_cycles) override { return d_.run(max_cycles); }
  bool done() const override { return d_.done(); }
  uint64_t cycles() const override { return d_.cycles(); }
  uint64_t handshake_violations() const override { return d_.handshake_violations(); }
  uint64_t stall_cycles() const override { return d_.stall_cycles(); }

 private:
  unsigned latency_;
  BlendRtlDriver<Model> d_;
};

}  // namespace

std::unique_ptr<BlendRtl> make_blend_core_rtl(unsigned width) {
  if (width == 8) return std::make_unique<BlendRtlImpl<Vsepia_blend_core8>>(width + 2);
  if (width == 12) return std::make_unique<BlendRtlImpl<Vsepia_blend_core12>>(width + 2);
  if (width == 16) return std::make_unique<BlendRtlImpl<Vsepia_blend_core16>>(width + 2);
  throw std::invalid_argument("no verilated blend core for channel width " + std::to_string(width));
}

}  // namespace sepia
