// The golden model's 8-bit Porter-Duff operators (golden::blend, codes 0..13 = PIXMAN_OP_*)
// against pixman, bit for bit, on a8r8g8b8 images through pixman_image_composite32.
//
// How exhaustive. pixman's unified-alpha combiners work channel by channel: a channel's
// result is a function of (sc, sa, dc, da) only, the same function for R, G, B and, with
// sc = sa and dc = da, for alpha. So one pixel carries three independent (sc, dc) pairs
// that share (sa, da), and an image row of 21846 pixels carries all 65536 (sc, dc) pairs
// for one (sa, da) (the two spare channel slots repeat pairs 0 and 1).
//  - atop, atop_reverse, xor, saturate read all four scalars (Fa depends on da, Fb on sa):
//    exhaustive over all 2^32 (sc, sa, dc, da), 256 images of 256 rows (da) x 21846 px,
//    one image per sa: 1.43e9 pixels per operator.
//  - The other ten read at most three: X Render defines out = sc*Fa + dc*Fb with Fa a
//    function of da alone and Fb of sa alone, and for these Fa or Fb is 0 or 1 (over,
//    over_reverse, in, in_reverse, out, out_reverse) or both are (clear, src, dst, add).
//    The default run is exhaustive over every (sc, dc) and over the alpha each reads
//    (all 2^24 triples), the other alpha taking all 256 values along the rows (so a
//    dependence on it would show); the [slow] case runs them over all 2^32 as well.
// Every pixel's alpha channel is checked too. The RTL is checked against the golden model
// on random vectors in test_rtl_blend_core.cpp.
#include <pixman.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "golden_blend.h"

using sepia::golden::BlendOp;

namespace {

constexpr int kRowPixels = 21846;  // ceil(65536 / 3)
constexpr int kRows = 256;

// The (sc, dc) pair of channel ch (0..2) of pixel p of a row.
inline void pair_of(int p, int ch, uint32_t* sc, uint32_t* dc) {
  const uint32_t j = static_cast<uint32_t>(3 * p + ch) & 0xffffu;  // 65536.. wrap to 0
  *sc = j & 0xffu;
  *dc = j >> 8;
}

inline uint32_t pixel(uint32_t c0, uint32_t c1, uint32_t c2, uint32_t a) {
  return c0 | (c1 << 8) | (c2 << 16) | (a << 24);
}

class Plane {
 public:
  Plane() : src_(static_cast<size_t>(kRowPixels) * kRows), dst_(src_.size()), in_dst_(src_.size()) {
    si_ = pixman_image_create_bits(PIXMAN_a8r8g8b8, kRowPixels, kRows, src_.data(), kRowPixels * 4);
    di_ = pixman_image_create_bits(PIXMAN_a8r8g8b8, kRowPixels, kRows, dst_.data(), kRowPixels * 4);
  }
  ~Plane() {
    pixman_image_unref(si_);
    pixman_image_unref(di_);
  }
  Plane(const Plane&) = delete;
  Plane& operator=(const Plane&) = delete;

  // Fills src and dst with every (sc, dc) pair per row, alphas sa_of(row, p), da_of(row, p),
  // composites with pixman and returns how many pixels differ from the golden model.
  template <class SaOf, class DaOf>
  size_t run(BlendOp op, SaOf sa_of, DaOf da_of, uint32_t* max_diff = nullptr) {
    uint32_t pc[3][kRowPixels][2];
    static_assert(sizeof(pc) < 600000, "pair table on the stack");
    for (int p = 0; p < kRowPixels; ++p)
      for (int ch = 0; ch < 3; ++ch) pair_of(p, ch, &pc[ch][p][0], &pc[ch][p][1]);
    for (int y = 0; y < kRows; ++y) {
      uint32_t* s = &src_[static_cast<size_t>(y) * kRowPixels];
      uint32_t* d = &dst_[static_cast<size_t>(y) * kRowPixels];
      for (int p = 0; p < kRowPixels; ++p) {
        s[p] = pixel(pc[0][p][0], pc[1][p][0], pc[2][p][0], sa_of(y, p));
        d[p] = pixel(pc[0][p][1], pc[1][p][1], pc[2][p][1], da_of(y, p));
      }
    }
    std::memcpy(in_dst_.data(), dst_.data(), dst_.size() * 4);
    pixman_image_composite32(static_cast<pixman_op_t>(op), si_, nullptr, di_, 0, 0, 0, 0, 0, 0,
                             kRowPixels, kRows);
    size_t bad = 0;
    for (size_t i = 0; i < dst_.size(); ++i) {
      const uint32_t want = static_cast<uint32_t>(sepia::golden::blend(op, src_[i], in_dst_[i], 8));
      if (want != dst_[i]) {
        if (max_diff)
          for (int c = 0; c < 4; ++c) {
            const int a = static_cast<int>((want >> (8 * c)) & 0xffu);
            const int b = static_cast<int>((dst_[i] >> (8 * c)) & 0xffu);
            *max_diff = std::max(*max_diff, static_cast<uint32_t>(a > b ? a - b : b - a));
          }
        if (bad < 5 && !max_diff)
          UNSCOPED_INFO(std::hex << "src " << src_[i] << " dst " << in_dst_[i] << " pixman "
                                 << dst_[i] << " golden " << want);
        ++bad;
      }
    }
    return bad;
  }

 private:
  std::vector<uint32_t> src_, dst_, in_dst_;
  pixman_image_t* si_ = nullptr;
  pixman_image_t* di_ = nullptr;
};

// All 2^32 (sc, sa, dc, da): one plane per sa, rows are da.
size_t full_sweep(BlendOp op, uint32_t* max_diff = nullptr) {
  Plane plane;
  size_t bad = 0;
  for (uint32_t sa = 0; sa < 256; ++sa)
    bad += plane.run(
        op, [sa](int, int) { return sa; }, [](int y, int) { return static_cast<uint32_t>(y); },
        max_diff);
  return bad;
}

// The other alpha, varied over all 256 values along and across the rows.
inline uint32_t spread(int y, int p) { return static_cast<uint32_t>(p * 37 + y * 11) & 0xffu; }

// Every (sc, dc, sa) with da spread, or every (sc, dc, da) with sa spread.
size_t reduced_sweep(BlendOp op, bool rows_are_sa) {
  Plane plane;
  auto row = [](int y, int) { return static_cast<uint32_t>(y); };
  return rows_are_sa ? plane.run(op, row, spread) : plane.run(op, spread, row);
}

}  // namespace

TEST_CASE("pixman: the 8-bit operators' codes are pixman's", "[golden][pixman]") {
  CHECK(static_cast<int>(BlendOp::kClear) == PIXMAN_OP_CLEAR);
  CHECK(static_cast<int>(BlendOp::kOver) == PIXMAN_OP_OVER);
  CHECK(static_cast<int>(BlendOp::kAtopReverse) == PIXMAN_OP_ATOP_REVERSE);
  CHECK(static_cast<int>(BlendOp::kXor) == PIXMAN_OP_XOR);
  CHECK(static_cast<int>(BlendOp::kAdd) == PIXMAN_OP_ADD);
  CHECK(static_cast<int>(BlendOp::kSaturate) == PIXMAN_OP_SATURATE);
}

TEST_CASE("pixman: atop, all 2^32 (sc, sa, dc, da)", "[golden][pixman]") {
  CHECK(full_sweep(BlendOp::kAtop) == 0);
}
TEST_CASE("pixman: atop_reverse, all 2^32 (sc, sa, dc, da)", "[golden][pixman]") {
  CHECK(full_sweep(BlendOp::kAtopReverse) == 0);
}
TEST_CASE("pixman: xor, all 2^32 (sc, sa, dc, da)", "[golden][pixman]") {
  CHECK(full_sweep(BlendOp::kXor) == 0);
}
// pixman 0.42's generic path computes SATURATE in single-precision float (its 8-bit
// integer combiners are not used: the result is the same with
// PIXMAN_DISABLE="sse2 ssse3 mmx fast"); no integer formula reproduces that float
// rounding. The golden model (and the RTL) compute the same formula exactly
// (golden::saturate_channel): that is bit-exact with pixman except where the exact
// result lies on (or within float error of) a rounding boundary, where pixman's float
// lands one LSB off. Asserted over all 2^32 combinations: the difference is at most one
// LSB, and below 10^-4 of the pixels differ; the count is reported.
TEST_CASE("pixman: saturate, all 2^32 (sc, sa, dc, da), pixman's float path within 1 LSB",
          "[golden][pixman]") {
  uint32_t max_diff = 0;
  const size_t differing = full_sweep(BlendOp::kSaturate, &max_diff);
  WARN("saturate: " << differing << " of " << 256.0 * kRowPixels * kRows
                    << " pixels differ from pixman 0.42 by 1 LSB (float rounding)");
  CHECK(max_diff <= 1);
  CHECK(differing < 143000);
}

TEST_CASE("pixman: the one-alpha operators, all (sc, dc, the alpha read) triples",
          "[golden][pixman]") {
  for (const BlendOp op :
       {BlendOp::kClear, BlendOp::kSrc, BlendOp::kDst, BlendOp::kOver, BlendOp::kOverReverse,
        BlendOp::kIn, BlendOp::kInReverse, BlendOp::kOut, BlendOp::kOutReverse, BlendOp::kAdd}) {
    INFO(sepia::golden::blend_op_name(op));
    // rows over every sa (da spread along them), then rows over every da (sa spread)
    for (bool rows_are_sa : {true, false}) CHECK(reduced_sweep(op, rows_are_sa) == 0);
  }
}

TEST_CASE("pixman: the one-alpha operators, all 2^32 (sc, sa, dc, da)", "[golden][pixman][slow]") {
  for (const BlendOp op :
       {BlendOp::kClear, BlendOp::kSrc, BlendOp::kDst, BlendOp::kOver, BlendOp::kOverReverse,
        BlendOp::kIn, BlendOp::kInReverse, BlendOp::kOut, BlendOp::kOutReverse, BlendOp::kAdd}) {
    INFO(sepia::golden::blend_op_name(op));
    CHECK(full_sweep(op) == 0);
  }
}
