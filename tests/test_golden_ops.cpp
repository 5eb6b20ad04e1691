// The golden model's operators (golden/golden_blend.h) at widths 8, 12 and 16 against
// independent definitions: exact rational rounding of the Porter-Duff terms, the X Render
// factor table, and the compare operators' rules.
#include <catch2/catch.hpp>
#include <random>

#include "golden_blend.h"

using namespace sepia::golden;

namespace {

// round(a*b/M) with no shortcut: floor((2ab + M) / 2M).
uint32_t exact_mul(uint64_t a, uint64_t b, unsigned w) {
  const uint64_t m = (1u << w) - 1;
  return static_cast<uint32_t>((2 * a * b + m) / (2 * m));
}

// The X Render table: Fa, Fb as 0, 1, alpha or 1-alpha of the other operand.
uint32_t reference(BlendOp op, uint32_t sc, uint32_t sa, uint32_t dc, uint32_t da, unsigned w) {
  const uint32_t m = (1u << w) - 1;
  enum F { k0, k1, kA, kIA };
  F fa = k0, fb = k0;
  switch (op) {
    case BlendOp::kClear:
      break;
    case BlendOp::kSrc:
      fa = k1;
      break;
    case BlendOp::kDst:
      fb = k1;
      break;
    case BlendOp::kOver:
      fa = k1;
      fb = kIA;
      break;
    case BlendOp::kOverReverse:
      fa = kIA;
      fb = k1;
      break;
    case BlendOp::kIn:
      fa = kA;
      break;
    case BlendOp::kInReverse:
      fb = kA;
      break;
    case BlendOp::kOut:
      fa = kIA;
      break;
    case BlendOp::kOutReverse:
      fb = kIA;
      break;
    case BlendOp::kAtop:
      fa = kA;
      fb = kIA;
      break;
    case BlendOp::kAtopReverse:
      fa = kIA;
      fb = kA;
      break;
    case BlendOp::kXor:
      fa = kIA;
      fb = kIA;
      break;
    case BlendOp::kAdd:
      fa = k1;
      fb = k1;
      break;
    default:
      return 0;
  }
  auto f = [&](F k, uint32_t other_alpha) {
    return k == k0 ? 0 : k == k1 ? m : k == kA ? other_alpha : m - other_alpha;
  };
  const uint32_t s = exact_mul(sc, f(fa, da), w), d = exact_mul(dc, f(fb, sa), w);
  return s + d > m ? m : s + d;
}

}  // namespace

TEST_CASE("golden ops: Porter-Duff equals the X Render table with exact rounding", "[golden]") {
  std::mt19937_64 rng(1);
  for (unsigned w : {8u, 12u, 16u}) {
    const uint32_t m = channel_max(w);
    size_t bad = 0;
    for (int i = 0; i < 300000; ++i) {
      const uint32_t sc = rng() & m, sa = rng() & m, dc = rng() & m, da = rng() & m;
      for (unsigned op = 0; op <= static_cast<unsigned>(BlendOp::kAdd); ++op)
        bad += blend_channel(static_cast<BlendOp>(op), sc, sa, dc, da, w) !=
               reference(static_cast<BlendOp>(op), sc, sa, dc, da, w);
    }
    CHECK(bad == 0);
  }
}

TEST_CASE("golden ops: hand-computed 8-bit values", "[golden]") {
  const uint64_t s = pack(100, 50, 0, 128, 8), d = pack(200, 10, 255, 255, 8);
  CHECK(blend(BlendOp::kOver, s, d, 8) == over(s, d, 8));
  CHECK(blend(BlendOp::kClear, s, d, 8) == 0);
  CHECK(blend(BlendOp::kSrc, s, d, 8) == s);
  CHECK(blend(BlendOp::kDst, s, d, 8) == d);
  CHECK(blend(BlendOp::kIn, s, d, 8) == s);   // da = 1
  CHECK(blend(BlendOp::kOut, s, d, 8) == 0);  // 1 - da = 0
  CHECK(blend(BlendOp::kAdd, s, d, 8) == pack(255, 60, 255, 255, 8));
  CHECK(blend(BlendOp::kMax, s, d, 8) == pack(200, 50, 255, 255, 8));
  CHECK(blend(BlendOp::kMin, s, d, 8) == pack(100, 10, 0, 128, 8));
  // xor: s*(1-da) + d*(1-sa) = 0 + d * 127/255
  CHECK(blend(BlendOp::kXor, s, d, 8) == pack(100, 5, 127, 127, 8));
  // saturate with da = 255: (1-da)/sa = 0, src contributes nothing
  CHECK(blend(BlendOp::kSaturate, s, d, 8) == d);
  // saturate, sa = 200 > 1-da = 100: alpha saturates to 1, colour sc*100/200 + dc
  CHECK(saturate_channel(200, 200, 155, 155, 8) == 255);
  CHECK(saturate_channel(100, 200, 10, 155, 8) == 10 + 50);
  CHECK(saturate_channel(100, 50, 10, 155, 8) == 110);  // sa <= 1-da: plain add
}

TEST_CASE("golden ops: saturate is the exact X Render formula at every width", "[golden]") {
  std::mt19937_64 rng(2);
  for (unsigned w : {8u, 12u, 16u}) {
    const uint32_t m = channel_max(w);
    size_t bad = 0;
    for (int i = 0; i < 1000000; ++i) {
      const uint32_t sc = rng() & m, sa = rng() & m, dc = rng() & m, da = rng() & m;
      // floor(2^W * min(1, sc/M * min(1, (M-da)/sa) + dc/M)), 2^W -> M, in long double
      long double fa = sa == 0 ? 1.0L : std::min<long double>(1.0L, (long double)(m - da) / sa);
      long double r = std::min<long double>(1.0L, (long double)sc / m * fa + (long double)dc / m);
      uint64_t u = static_cast<uint64_t>(r * (1u << w) + 1e-12L);
      if (u > m) u = m;
      bad += saturate_channel(sc, sa, dc, da, w) != u;
    }
    CHECK(bad == 0);
  }
}

TEST_CASE("golden ops: depth compare, nearer wins, src on a tie, depth out is the min",
          "[golden]") {
  const DepthPixel a{pack(1, 2, 3, 4, 8), 10}, b{pack(5, 6, 7, 8, 8), 20};
  CHECK(blend_depth(BlendOp::kDepth, a, b, 8) == DepthPixel{a.rgba, 10});
  CHECK(blend_depth(BlendOp::kDepth, b, a, 8) == DepthPixel{a.rgba, 10});
  const DepthPixel c{pack(9, 9, 9, 9, 8), 10};
  CHECK(blend_depth(BlendOp::kDepth, c, a, 8) == DepthPixel{c.rgba, 10});
  CHECK(blend_depth(BlendOp::kOver, b, a, 8).depth == 10);
  CHECK(blend(BlendOp::kDepth, b.rgba, a.rgba, 8) == b.rgba);  // no depths: a tie
  CHECK(blend(static_cast<BlendOp>(20), b.rgba, a.rgba, 8) == 0);
  CHECK(std::string(blend_op_name(BlendOp::kAtopReverse)) == "atop_reverse");
}
