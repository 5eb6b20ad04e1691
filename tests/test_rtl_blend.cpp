// The Verilated blend core (rtl/sepia_blend.v) against the golden model, bit for bit,
// with and without random stalls on both sides of its valid/ready interfaces.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "Vsepia_blend8.h"
#include "blend_rtl_driver.h"
#include "golden_blend.h"

using namespace sepia;

namespace {

struct Vectors {
  std::vector<uint64_t> front, back;
};

// Every combination of the corner channel values, then uniform random 32-bit pixels
// (premultiplied or not: the saturating adder must match there too).
Vectors make_vectors(size_t random_count, uint64_t seed) {
  Vectors v;
  const uint32_t corners[] = {0, 1, 127, 128, 254, 255};
  for (uint32_t fa : corners)
    for (uint32_t fc : corners)
      for (uint32_t ba : corners)
        for (uint32_t bc : corners) {
          v.front.push_back(golden::pack(fc, fc / 2, 255 - fc, fa, 8));
          v.back.push_back(golden::pack(bc, 255 - bc, bc / 3, ba, 8));
        }
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < random_count; ++i) {
    v.front.push_back(rng() & 0xffffffffu);
    v.back.push_back(rng() & 0xffffffffu);
  }
  return v;
}

std::vector<uint64_t> run_rtl(const Vectors& v, const StallPattern& stalls, uint64_t* violations) {
  BlendRtlDriver<Vsepia_blend8> rtl;
  rtl.set_stalls(stalls);
  std::vector<uint64_t> out(v.front.size(), ~uint64_t{0});
  rtl.begin(v.front.data(), v.back.data(), out.data(), out.size());
  // Stall-free, n pixels take n + 2 cycles; with stalls a bounded multiple.
  rtl.run(20 * out.size() + 100);
  REQUIRE(rtl.done());
  if (violations) *violations = rtl.handshake_violations();
  return out;
}

size_t mismatches_vs_golden(const Vectors& v, const std::vector<uint64_t>& out) {
  size_t bad = 0;
  for (size_t i = 0; i < out.size(); ++i) bad += out[i] != golden::over(v.front[i], v.back[i], 8);
  return bad;
}

}  // namespace

TEST_CASE("blend core, 8 bit: RTL equals golden on corners and 10^6 random pairs", "[rtl]") {
  const Vectors v = make_vectors(1000000, 1);
  uint64_t violations = 0;
  const auto out = run_rtl(v, {}, &violations);
  CHECK(mismatches_vs_golden(v, out) == 0);
  CHECK(violations == 0);
}

TEST_CASE("blend core, 8 bit: stall-free timing is n + 2 cycles", "[rtl]") {
  const Vectors v = make_vectors(1000, 2);
  BlendRtlDriver<Vsepia_blend8> rtl;
  std::vector<uint64_t> out(v.front.size());
  const uint64_t before = rtl.cycles();
  rtl.begin(v.front.data(), v.back.data(), out.data(), out.size());
  rtl.run(1u << 20);
  REQUIRE(rtl.done());
  CHECK(rtl.cycles() - before == out.size() + 2);
}

TEST_CASE("blend core, 8 bit: random idle and backpressure change nothing", "[rtl]") {
  const Vectors v = make_vectors(200000, 3);
  const auto reference = run_rtl(v, {}, nullptr);
  for (const StallPattern s : {StallPattern{30, 0, 11}, StallPattern{0, 30, 12},
                               StallPattern{50, 50, 13}, StallPattern{90, 10, 14},
                               StallPattern{10, 90, 15}}) {
    INFO("idle " << s.idle_percent << "%, backpressure " << s.backpressure_percent << "%");
    uint64_t violations = 1;
    const auto out = run_rtl(v, s, &violations);
    CHECK(out == reference);  // nothing lost, duplicated or reordered
    CHECK(violations == 0);   // output valid held, data stable, while not ready
    CHECK(mismatches_vs_golden(v, out) == 0);
  }
}

TEST_CASE("blend core, 8 bit: 10^7 random pairs", "[rtl][slow]") {
  const Vectors v = make_vectors(10000000, 4);
  const auto out = run_rtl(v, {20, 20, 5}, nullptr);
  CHECK(mismatches_vs_golden(v, out) == 0);
}
