// Which vector code the renderer and the warp run: the widest the CPU has, or less when
// asked. Every level gives the scalar reference's pixels bit for bit; a cap lets the tests
// prove that for each level on a CPU that has them all (the dispatch would otherwise run
// only the widest), and lets a user time one level against another.
#pragma once

namespace sepia {

enum class SimdLevel { Sse = 0, Avx2 = 1, Avx512 = 2 };

// The CPU has AVX2 (AVX-512 F, BW, DQ and VL), and the cap allows it.
bool cpu_has_avx2();
bool cpu_has_avx512();

// The cap: at first use the environment's SEPIA_SIMD (sse, avx2 or avx512; unset: avx512,
// that is no cap); an unknown value is an error (std::invalid_argument, naming it).
SimdLevel simd_cap();
void set_simd_cap(SimdLevel level);
const char* simd_level_name(SimdLevel level);

// Sets the cap for a scope and restores the one before (tests).
class SimdCapScope {
 public:
  explicit SimdCapScope(SimdLevel level) : before_(simd_cap()) { set_simd_cap(level); }
  ~SimdCapScope() { set_simd_cap(before_); }
  SimdCapScope(const SimdCapScope&) = delete;
  SimdCapScope& operator=(const SimdCapScope&) = delete;

 private:
  SimdLevel before_;
};

}  // namespace sepia
