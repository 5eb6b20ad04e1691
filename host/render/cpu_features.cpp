#include "cpu_features.h"

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sepia {

namespace {

SimdLevel cap_from_environment() {
  const char* v = std::getenv("SEPIA_SIMD");
  if (!v || !*v) return SimdLevel::Avx512;
  const std::string s(v);
  if (s == "sse") return SimdLevel::Sse;
  if (s == "avx2") return SimdLevel::Avx2;
  if (s == "avx512") return SimdLevel::Avx512;
  throw std::invalid_argument("SEPIA_SIMD is '" + s + "': it takes sse, avx2 or avx512");
}

std::atomic<int>& cap_slot() {
  static std::atomic<int> cap{static_cast<int>(cap_from_environment())};
  return cap;
}

bool hardware_avx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

bool hardware_avx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  return has;
#else
  return false;
#endif
}

}  // namespace

SimdLevel simd_cap() { return static_cast<SimdLevel>(cap_slot().load(std::memory_order_relaxed)); }

void set_simd_cap(SimdLevel level) {
  cap_slot().store(static_cast<int>(level), std::memory_order_relaxed);
}

bool cpu_has_avx2() { return hardware_avx2() && simd_cap() >= SimdLevel::Avx2; }

bool cpu_has_avx512() { return hardware_avx512() && simd_cap() >= SimdLevel::Avx512; }

const char* simd_level_name(SimdLevel level) {
  switch (level) {
    case SimdLevel::Sse: return "sse";
    case SimdLevel::Avx2: return "avx2";
    case SimdLevel::Avx512: return "avx512";
  }
  return "?";
}

}  // namespace sepia
