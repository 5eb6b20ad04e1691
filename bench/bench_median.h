// The benchmarks' median: what every figure they print is, on a shared, noisy machine.
#pragma once

#include <algorithm>
#include <vector>

namespace sepia {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace sepia
