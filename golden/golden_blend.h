// The bit-exact golden model of the Sepia-2 board's pixel arithmetic.
//
// Every rounding the hardware does is defined here, once; rtl/ matches it bit for bit and
// the tests prove it. Pixels are premultiplied RGBA with a channel width W (8 by default);
// M = 2^W - 1 stands for 1.0.
#pragma once

#include <cstdint>

namespace sepia::golden {

// a * b / M rounded to nearest, exact for all a, b in [0, M] and W in [1, 16]:
// t = a*b + 2^(W-1);  result = (t + (t >> W)) >> W.  For W = 8 this is pixman's MUL_UN8.
constexpr uint32_t mul_round(uint32_t a, uint32_t b, unsigned width) {
  const uint32_t t = a * b + (1u << (width - 1));
  return (t + (t >> width)) >> width;
}

constexpr uint32_t channel_max(unsigned width) { return (1u << width) - 1u; }

// Saturating add, as pixman's ADD_UN8 and the RTL's adder.
constexpr uint32_t add_sat(uint32_t a, uint32_t b, unsigned width) {
  const uint32_t s = a + b;
  return s > channel_max(width) ? channel_max(width) : s;
}

// A pixel of any width up to 16, packed as the RTL bus: channel c (0 R, 1 G, 2 B, 3 A)
// at bits [W*c + W-1 : W*c] of a 64-bit word.
constexpr uint32_t channel(uint64_t p, int c, unsigned width) {
  return static_cast<uint32_t>(p >> (width * static_cast<unsigned>(c))) & channel_max(width);
}
constexpr uint64_t pack(uint32_t r, uint32_t g, uint32_t b, uint32_t a, unsigned width) {
  return static_cast<uint64_t>(r) | (static_cast<uint64_t>(g) << width) |
         (static_cast<uint64_t>(b) << (2 * width)) | (static_cast<uint64_t>(a) << (3 * width));
}

// Front-to-back "over" (VolumePro's compositing operator on premultiplied colours):
// out = front + back * (1 - front.a), per channel, alpha included.
constexpr uint64_t over(uint64_t front, uint64_t back, unsigned width) {
  const uint32_t inv_a = channel_max(width) - channel(front, 3, width);
  uint64_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const uint32_t v =
        add_sat(channel(front, c, width), mul_round(channel(back, c, width), inv_a, width), width);
    out |= static_cast<uint64_t>(v) << (width * static_cast<unsigned>(c));
  }
  return out;
}

// The 8-bit special case, on the packed uint32 pixels of ImageRgba8.
constexpr uint32_t over8(uint32_t front, uint32_t back) {
  return static_cast<uint32_t>(over(front, back, 8));
}

// ---------------------------------------------------------------------------------------
// The blend core's operators. The numeric codes are the RTL's op input (5 bits) and stay
// stable; 0..13 are the X Render / pixman Porter-Duff codes (PIXMAN_OP_CLEAR ..
// PIXMAN_OP_SATURATE), so an 8-bit Porter-Duff result equals pixman's for the same code.
// Porter-Duff operands: src is the stream in front (for over: out = src + dst*(1-src.a)),
// dst the one behind; the board maps local/network to src/dst by the local-front flag.
enum class BlendOp : uint8_t {
  kClear = 0,
  kSrc = 1,
  kDst = 2,
  kOver = 3,
  kOverReverse = 4,
  kIn = 5,
  kInReverse = 6,
  kOut = 7,
  kOutReverse = 8,
  kAtop = 9,
  kAtopReverse = 10,
  kXor = 11,
  kAdd = 12,
  kSaturate = 13,
  kMax = 14,    // per channel, alpha included (VolumePro MIP)
  kMin = 15,    // per channel, alpha included (VolumePro MINIP)
  kDepth = 16,  // the pixel with the smaller depth wins whole; on a tie src wins
};
constexpr unsigned kBlendOpCount = 17;

constexpr const char* blend_op_name(BlendOp op) {
  constexpr const char* names[kBlendOpCount] = {
      "clear",      "src",      "dst",         "over", "over_reverse", "in",
      "in_reverse", "out",      "out_reverse", "atop", "atop_reverse", "xor",
      "add",        "saturate", "max",         "min",  "depth"};
  return static_cast<unsigned>(op) < kBlendOpCount ? names[static_cast<unsigned>(op)] : "?";
}

// Saturate, one channel: out = min(1, s * min(1, (1-da)/sa) + d) in exact arithmetic,
// converted to W bits as pixman converts its float results (floor(x * 2^W), 2^W -> M):
// sat(sc + dc) when sa <= M - da, else min(M, floor(2^W * (sc*(M-da) + dc*sa) / (M*sa))).
// pixman 0.42 computes SATURATE in single-precision float; this is the same formula
// without the float rounding (tests/test_pixman_ops.cpp measures the difference).
constexpr uint32_t saturate_channel(uint32_t sc, uint32_t sa, uint32_t dc, uint32_t da,
                                    unsigned width) {
  const uint32_t m = channel_max(width), ida = m - da;
  if (sa <= ida) return add_sat(sc, dc, width);
  const uint64_t n = static_cast<uint64_t>(sc) * ida + static_cast<uint64_t>(dc) * sa;
  const uint64_t d = static_cast<uint64_t>(m) * sa;
  return n >= d ? m : static_cast<uint32_t>((n << width) / d);
}

// Porter-Duff as the sum of two separately rounded products, saturated:
// out = sat(mul(sc, Fa) + mul(dc, Fb)) with Fa in {0, M, da, M-da}, Fb in {0, M, sa, M-sa}
// (pixman's UN8x4_MUL_UN8_ADD_UN8x4_MUL_UN8; mul(x, M) == x exactly, so the one-product
// forms such as over = sat(sc + mul(dc, M-sa)) are the same formula). Saturate: above.
// One channel c of a pixel; for the alpha channel pass sc = sa, dc = da.
constexpr uint32_t blend_channel(BlendOp op, uint32_t sc, uint32_t sa, uint32_t dc, uint32_t da,
                                 unsigned width) {
  const uint32_t m = channel_max(width);
  const uint32_t isa = m - sa, ida = m - da;
  auto pd = [&](uint32_t fa, uint32_t fb) {
    return add_sat(mul_round(sc, fa, width), mul_round(dc, fb, width), width);
  };
  switch (op) {
    case BlendOp::kClear:
      return 0;
    case BlendOp::kSrc:
      return sc;
    case BlendOp::kDst:
      return dc;
    case BlendOp::kOver:
      return pd(m, isa);
    case BlendOp::kOverReverse:
      return pd(ida, m);
    case BlendOp::kIn:
      return pd(da, 0);
    case BlendOp::kInReverse:
      return pd(0, sa);
    case BlendOp::kOut:
      return pd(ida, 0);
    case BlendOp::kOutReverse:
      return pd(0, isa);
    case BlendOp::kAtop:
      return pd(da, isa);
    case BlendOp::kAtopReverse:
      return pd(ida, sa);
    case BlendOp::kXor:
      return pd(ida, isa);
    case BlendOp::kAdd:
      return pd(m, m);
    case BlendOp::kSaturate:
      return saturate_channel(sc, sa, dc, da, width);
    case BlendOp::kMax:
      return sc > dc ? sc : dc;
    case BlendOp::kMin:
      return sc < dc ? sc : dc;
    case BlendOp::kDepth:
      return sc;  // equal depths: src wins (see blend_depth)
  }
  return 0;
}

// A whole pixel (packed as pack()); for kDepth without depth words both depths count as
// equal, so src wins.
constexpr uint64_t blend(BlendOp op, uint64_t src, uint64_t dst, unsigned width) {
  const uint32_t sa = channel(src, 3, width), da = channel(dst, 3, width);
  uint64_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const uint32_t v =
        blend_channel(op, channel(src, c, width), sa, channel(dst, c, width), da, width);
    out |= static_cast<uint64_t>(v) << (width * static_cast<unsigned>(c));
  }
  return out;
}

// Depth (sort-last compositing, kDepth frames): 24-bit unsigned, smaller is nearer; a
// pixel's depth word carries it in bits [23:0], the other bits zero. kDepthFar: no surface
// on the ray (its colour is 0, transparent), the identity of the depth compare.
constexpr uint32_t kDepthFar = 0xFFFFFF;

// A pixel with its depth word (sort-last compositing). The output depth is the smaller
// of the two for every operator; for kDepth the pixel with the smaller depth wins, and on
// equal depths src wins (so the operator stays associative given a fixed src/dst order).
struct DepthPixel {
  uint64_t rgba = 0;
  uint32_t depth = 0;
  friend constexpr bool operator==(const DepthPixel& a, const DepthPixel& b) {
    return a.rgba == b.rgba && a.depth == b.depth;
  }
};

constexpr DepthPixel blend_depth(BlendOp op, DepthPixel src, DepthPixel dst, unsigned width) {
  const uint32_t z = src.depth <= dst.depth ? src.depth : dst.depth;
  if (op == BlendOp::kDepth) return {src.depth <= dst.depth ? src.rgba : dst.rgba, z};
  return {blend(op, src.rgba, dst.rgba, width), z};
}

}  // namespace sepia::golden
