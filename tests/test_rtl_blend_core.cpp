// The Verilated blend core (rtl/sepia_blend_core.v) at channel widths 8, 12 and 16 against the
// golden model (golden::blend_depth), bit for bit, every operator, with and without
// random stalls on both sides of its valid/ready interfaces.
//
// Default run: per width, every operator on every corner combination plus 3.4 M random
// pixels with a random operator each (10.2 M random pixels in all), and 5 stall patterns
// on 10^5 pixels. [slow]: 3 x 3 * 10^7 more.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "Vsepia_blend_core12.h"
#include "Vsepia_blend_core16.h"
#include "Vsepia_blend_core8.h"
#include "Vsepia_blend_core8_maxadd.h"
#include "Vsepia_blend_core8_over.h"
#include "blend_rtl_driver.h"
#include "golden_blend.h"

using namespace sepia;
using golden::BlendOp;

namespace {

constexpr uint32_t kDepthMask = (1u << 24) - 1;  // the core's default DepthWidth

struct Vectors {
  std::vector<uint64_t> src, dst;
  std::vector<uint32_t> src_z, dst_z;
  std::vector<uint8_t> op;
  void add(uint64_t s, uint64_t d, uint32_t sz, uint32_t dz, unsigned o) {
    src.push_back(s);
    dst.push_back(d);
    src_z.push_back(sz & kDepthMask);
    dst_z.push_back(dz & kDepthMask);
    op.push_back(static_cast<uint8_t>(o));
  }
  size_t size() const { return src.size(); }
};

// Every operator on every combination of corner values in colour and alpha (src and dst),
// then uniform random pixels (premultiplied or not: the saturating adder must match
// there too) with a random operator each, 1 in 64 an undefined code (17..31, all zero);
// depths often equal, to exercise the tie rule.
Vectors make_vectors(unsigned w, size_t random_count, uint64_t seed) {
  Vectors v;
  const uint32_t m = golden::channel_max(w);
  const uint32_t corners[] = {0, 1, m / 2, m / 2 + 1, m - 1, m};
  for (unsigned op = 0; op < golden::kBlendOpCount; ++op)
    for (uint32_t sa : corners)
      for (uint32_t sc : corners)
        for (uint32_t da : corners)
          for (uint32_t dc : corners)
            v.add(golden::pack(sc, m - sc, sc / 2, sa, w), golden::pack(dc, dc / 3, m - dc, da, w),
                  sc, dc, op);
  std::mt19937_64 rng(seed);
  auto ch = [&] { return static_cast<uint32_t>(rng()) & m; };
  for (size_t i = 0; i < random_count; ++i) {
    const uint64_t r = rng();
    const unsigned op = (r & 63) == 0 ? 17 + (r >> 8) % 15 : (r >> 8) % golden::kBlendOpCount;
    const uint32_t sz = static_cast<uint32_t>(r >> 16), dz = (r >> 60) ? sz : sz ^ (r >> 40);
    const uint64_t s = golden::pack(ch(), ch(), ch(), ch(), w);
    v.add(s, golden::pack(ch(), ch(), ch(), ch(), w), sz, dz, op);
  }
  return v;
}

struct Result {
  std::vector<uint64_t> px;
  std::vector<uint32_t> z;
  bool operator==(const Result& o) const { return px == o.px && z == o.z; }
};

template <class Model>
Result run_rtl(const Vectors& v, const StallPattern& stalls, uint64_t* violations) {
  BlendRtlDriver<Model> rtl;
  rtl.set_stalls(stalls);
  Result r{std::vector<uint64_t>(v.size(), ~uint64_t{0}), std::vector<uint32_t>(v.size(), ~0u)};
  rtl.set_ops(v.op.data());
  rtl.set_depth(v.src_z.data(), v.dst_z.data(), r.z.data());
  rtl.begin(v.src.data(), v.dst.data(), r.px.data(), v.size());
  // Stall-free, n pixels take n + Width + 2 cycles; with stalls a bounded multiple.
  rtl.run(20 * v.size() + 100);
  REQUIRE(rtl.done());
  if (violations) *violations = rtl.handshake_violations();
  return r;
}

// Pixels that differ from the golden model (colour or depth), over all operators; the
// first five are reported with their operator.
size_t mismatches_vs_golden(unsigned w, const Vectors& v, const Result& out) {
  size_t bad = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto want = golden::blend_depth(static_cast<BlendOp>(v.op[i]), {v.src[i], v.src_z[i]},
                                          {v.dst[i], v.dst_z[i]}, w);
    const bool ok = want.rgba == out.px[i] && want.depth == out.z[i];
    if (!ok && bad < 5)
      UNSCOPED_INFO("pixel " << i << " op " << golden::blend_op_name(static_cast<BlendOp>(v.op[i]))
                             << std::hex << " src " << v.src[i] << " dst " << v.dst[i] << " rtl "
                             << out.px[i] << " golden " << want.rgba);
    bad += !ok;
  }
  return bad;
}

template <class Model>
void check_random(unsigned w, size_t n, uint64_t seed) {
  const Vectors v = make_vectors(w, n, seed);
  uint64_t violations = 0;
  const Result out = run_rtl<Model>(v, {}, &violations);
  CHECK(mismatches_vs_golden(w, v, out) == 0);
  CHECK(violations == 0);
}

template <class Model>
void check_timing(unsigned w) {
  const Vectors v = make_vectors(w, 1000, 2);
  BlendRtlDriver<Model> rtl;
  std::vector<uint64_t> out(v.size());
  const uint64_t before = rtl.cycles();
  rtl.begin(v.src.data(), v.dst.data(), out.data(), out.size());
  rtl.run(1u << 22);
  REQUIRE(rtl.done());
  CHECK(rtl.cycles() - before == out.size() + w + 2);
}

template <class Model>
void check_stalls(unsigned w) {
  const Vectors v = make_vectors(w, 100000, 3);
  const Result reference = run_rtl<Model>(v, {}, nullptr);
  for (const StallPattern s :
       {StallPattern{30, 0, 11}, StallPattern{0, 30, 12}, StallPattern{50, 50, 13},
        StallPattern{90, 10, 14}, StallPattern{10, 90, 15}}) {
    INFO("idle " << s.idle_percent << "%, backpressure " << s.backpressure_percent << "%");
    uint64_t violations = 1;
    const Result out = run_rtl<Model>(v, s, &violations);
    CHECK(out == reference);  // nothing lost, duplicated or reordered
    CHECK(violations == 0);   // output valid held, data stable, while not ready
  }
  CHECK(mismatches_vs_golden(w, v, reference) == 0);
}

// One operator for a whole run (set_op, no per-pixel ops), four runs on one driver.
template <class Model>
void check_run_op(unsigned w) {
  BlendRtlDriver<Model> rtl;
  const Vectors v = make_vectors(w, 0, 1);
  for (const BlendOp op : {BlendOp::kOver, BlendOp::kXor, BlendOp::kSaturate, BlendOp::kMax}) {
    std::vector<uint64_t> out(v.size());
    rtl.set_op(static_cast<unsigned>(op));
    rtl.begin(v.src.data(), v.dst.data(), out.data(), out.size());
    rtl.run(1u << 22);
    REQUIRE(rtl.done());
    size_t bad = 0;
    for (size_t i = 0; i < out.size(); ++i)
      bad += out[i] != golden::blend(op, v.src[i], v.dst[i], w);
    CHECK(bad == 0);
  }
  CHECK(rtl.handshake_violations() == 0);
}

// A core verilated with OpMask: each operator it keeps equals the golden blend, each it
// leaves out blends as the undefined codes do (code 31: colour zero; the depth is every
// op's, the nearer), on the corners and random pixels, with stalls and without; and its
// latency is the full core's.
template <class Model>
void check_pruned(uint32_t mask) {
  const Vectors v = make_vectors(8, 200000, 51);
  size_t kept = 0, bad = 0;
  for (const StallPattern s : {StallPattern{}, StallPattern{30, 30, 52}}) {
    uint64_t violations = 1;
    const Result out = run_rtl<Model>(v, s, &violations);
    CHECK(violations == 0);
    for (size_t i = 0; i < v.size(); ++i) {
      const bool built = v.op[i] < golden::kBlendOpCount && (mask >> v.op[i] & 1u);
      kept += built;
      const auto want = golden::blend_depth(static_cast<BlendOp>(built ? v.op[i] : 31),
                                            {v.src[i], v.src_z[i]}, {v.dst[i], v.dst_z[i]}, 8);
      const bool ok = want.rgba == out.px[i] && want.depth == out.z[i];
      if (!ok && bad < 5)
        UNSCOPED_INFO("pixel " << i << " op " << unsigned{v.op[i]} << std::hex << " src "
                               << v.src[i] << " dst " << v.dst[i] << " rtl " << out.px[i]
                               << " depth " << out.z[i] << " golden " << want.rgba << " depth "
                               << want.depth);
      bad += !ok;
    }
  }
  CHECK(bad == 0);
  CHECK(kept > 1000);
  check_timing<Model>(8);
}

}  // namespace

TEST_CASE(
    "blend core pruned at 8 bits: the over build's core (src and over) and one with max and add",
    "[rtl][build]") {
  check_pruned<Vsepia_blend_core8_over>((1u << 1) | (1u << 3));
  check_pruned<Vsepia_blend_core8_maxadd>((1u << 12) | (1u << 14));
}

TEST_CASE("blend core, 8 bit: every op, RTL equals golden on corners + 3.4 M random", "[rtl]") {
  check_random<Vsepia_blend_core8>(8, 3400000, 1);
}
TEST_CASE("blend core, 12 bit: every op, RTL equals golden on corners + 3.4 M random", "[rtl]") {
  check_random<Vsepia_blend_core12>(12, 3400000, 21);
}
TEST_CASE("blend core, 16 bit: every op, RTL equals golden on corners + 3.4 M random", "[rtl]") {
  check_random<Vsepia_blend_core16>(16, 3400000, 41);
}

TEST_CASE("blend core: stall-free timing is n + Width + 2 cycles", "[rtl]") {
  check_timing<Vsepia_blend_core8>(8);
  check_timing<Vsepia_blend_core12>(12);
  check_timing<Vsepia_blend_core16>(16);
}

TEST_CASE("blend core, 8 bit: random idle and backpressure change nothing", "[rtl]") {
  check_stalls<Vsepia_blend_core8>(8);
}
TEST_CASE("blend core, 12 bit: random idle and backpressure change nothing", "[rtl]") {
  check_stalls<Vsepia_blend_core12>(12);
}
TEST_CASE("blend core, 16 bit: random idle and backpressure change nothing", "[rtl]") {
  check_stalls<Vsepia_blend_core16>(16);
}

TEST_CASE("blend core: the per-run operator, at every width", "[rtl]") {
  check_run_op<Vsepia_blend_core8>(8);
  check_run_op<Vsepia_blend_core12>(12);
  check_run_op<Vsepia_blend_core16>(16);
}

TEST_CASE("blend core: 3 x 3 * 10^7 random pixels with stalls", "[rtl][slow]") {
  const Vectors v8 = make_vectors(8, 30000000, 4);
  CHECK(mismatches_vs_golden(8, v8, run_rtl<Vsepia_blend_core8>(v8, {20, 20, 5}, nullptr)) == 0);
  const Vectors v12 = make_vectors(12, 30000000, 5);
  CHECK(mismatches_vs_golden(12, v12, run_rtl<Vsepia_blend_core12>(v12, {20, 20, 6}, nullptr)) ==
        0);
  const Vectors v16 = make_vectors(16, 30000000, 6);
  CHECK(mismatches_vs_golden(16, v16, run_rtl<Vsepia_blend_core16>(v16, {20, 20, 7}, nullptr)) ==
        0);
}
