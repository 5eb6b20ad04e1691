#include "speed_anchor.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "blend_rtl.h"

namespace sepia {

double plain_loop_cycles_per_second(uint64_t pixels, uint64_t chunk, int repeats) {
  std::mt19937_64 rng(42);
  chunk = std::max<uint64_t>(1, std::min(chunk, pixels));
  std::vector<uint64_t> front(chunk), back(chunk), out(chunk);
  for (uint64_t i = 0; i < chunk; ++i) {
    front[i] = rng() & 0xffffffffu;
    back[i] = rng() & 0xffffffffu;
  }
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    auto core = make_blend_core_rtl(8);
    const uint64_t c0 = core->cycles();
    const auto t0 = std::chrono::steady_clock::now();
    for (uint64_t done = 0; done < pixels; done += chunk) {
      core->begin(front.data(), back.data(), out.data(), chunk);
      core->run(~uint64_t{0});
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(s > 0 ? (core->cycles() - c0) / s : 0);
  }
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

}  // namespace sepia
