// The random stalls of the RTL drivers (BoardDriver, BlendRtlDriver): a xorshift64
// generator, so that a seed replays the same idle and backpressure cycles.
#pragma once

#include <cstdint>

namespace sepia {

class StallRng {
 public:
  void seed(uint64_t s) { s_ = s ? s : 1; }  // xorshift's state must not be 0
  // True on `percent` of the calls; 0 never (and does not advance the sequence).
  bool chance(unsigned percent) {
    if (percent == 0) return false;
    s_ ^= s_ << 13;
    s_ ^= s_ >> 7;
    s_ ^= s_ << 17;
    return s_ % 100 < percent;
  }

 private:
  uint64_t s_ = 1;
};

}  // namespace sepia
