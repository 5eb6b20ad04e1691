#include "warp2d.h"

#include "cpu_features.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "x86_intrinsics.h"

namespace sepia {
namespace {

// weights from the top 24 fraction bits (a float's precision), via int32 conversion
constexpr float kFrac = 1.0f / 16777216.0f;
inline int32_t frac(int64_t f) { return static_cast<int32_t>((f >> 8) & 0xffffff); }

// An inner-span function (as scan() calls it) from a function of one pixel: for x in
// [xa, xb), pixel(x, y, u0, v0, wu, wv) with the position stepped in 32.32 fixed point.
template <class Pixel>
auto per_pixel(Pixel pixel) {
  return [pixel](int y, int xa, int xb, int64_t fu, int64_t fv, int64_t dfu, int64_t dfv) {
    for (int x = xa; x < xb; ++x, fu += dfu, fv += dfv)
      pixel(x, y, static_cast<int>(fu >> 32) - 1, static_cast<int>(fv >> 32) - 1,
            static_cast<float>(frac(fu)) * kFrac, static_cast<float>(frac(fv)) * kFrac);
  };
}

// Calls edge(x, y, u0, v0, wu, wv) for every output pixel whose bilinear footprint
// touches the SBP border (u0, v0 in [-1, size)), and inner(y, xa, xb, fu, fv, dfu, dfv)
// for each row's span of those whose four taps all lie inside (u0 in [0, sw - 2], v0 in
// [0, sh - 2]), so that the inner path needs no bounds tests: pixel x's position is
// (fu + (x - xa) dfu, fv + (x - xa) dfv) in 32.32 fixed point, plus one (per_pixel()). Other pixels
// are not visited (the output starts transparent). The inverse warp is affine: (u, v) advances by a
// constant step along a row.
void scan_checks(int sw, int sh, const FrameGeometry& g, int out_w, int out_h) {
  if (out_w <= 0 || out_h <= 0) throw std::invalid_argument("warp_to_final: empty output image");
  if (sw != g.sbp_width || sh != g.sbp_height)
    throw std::invalid_argument("warp_to_final: SBP size does not match the frame geometry");
}

// The SBP's non-zero pixels lie in columns [u0, u1] and rows [v0, v1] (u0 > u1: none).
struct Occupied {
  int u0, u1, v0, v1;
};

// Other than the whole SBP's, `occ` limits the pixels visited to those with a tap in it
// (the rest are transparent): the output pixels outside the warped image of the head's
// box cost nothing, where they cost a transparency test each.
template <class Edge, class Inner>
void scan(int sw, int sh, const FrameGeometry& g, int out_w, int out_h, Edge edge, Inner inner,
          int threads, WorkerPool* pool, const Occupied& occ) {
  scan_checks(sw, sh, g, out_w, out_h);
  const double sx = static_cast<double>(g.image_width) / out_w;
  const double sy = static_cast<double>(g.image_height) / out_h;
  const glm::dvec3 du = g.inverse_warp * glm::dvec3(sx, 0.0, 0.0);
  auto rows = [&](int y_begin, int y_end) {
    for (int y = y_begin; y < y_end; ++y) {
      const glm::dvec3 b0 = g.inverse_warp * glm::dvec3(0.5 * sx, (y + 0.5) * sy, 1.0);
      // offset by 1 so that truncation is floor for every position that can be sampled
      const double u0 = b0.x + 1.0, v0 = b0.y + 1.0;
      // The x range where lo <= u < hi and lo <= v < hi': widened by a pixel each side for
      // the outer range (the border's exact test decides), narrowed by one for the inner
      // range (which the fixed-point test below then trims to exactly its pixels).
      auto range = [&](double lo_u, double hi_u, double lo_v, double hi_v, int slack) {
        double xa = 0.0, xb = out_w;
        auto clip = [&](double f0, double k, double lo, double hi) {
          if (k == 0.0) {
            if (!(f0 >= lo && f0 < hi)) xb = -1.0;
            return;
          }
          double t0 = (lo - f0) / k, t1 = (hi - f0) / k;
          if (t0 > t1) std::swap(t0, t1);
          xa = std::max(xa, slack > 0 ? std::floor(t0) - 1.0 : std::ceil(t0) + 1.0);
          xb = std::min(xb, slack > 0 ? std::ceil(t1) + 1.0 : std::floor(t1) - 1.0);
        };
        clip(u0, du.x, lo_u, hi_u);
        clip(v0, du.y, lo_v, hi_v);
        const int b = static_cast<int>(std::max(0.0, xa));
        return std::pair<int, int>(b, std::max(b, static_cast<int>(std::min<double>(out_w, xb))));
      };
      // u0 = floor(u) - 1 has a tap in [occ.u0, occ.u1] iff u is in [occ.u0, occ.u1 + 2)
      const auto [x_begin, x_end] = range(occ.u0, occ.u1 + 2.0, occ.v0, occ.v1 + 2.0, 1);
      // Inner pixels step in 32.32 fixed point: exact integer steps, no drift along the row,
      // and, the position being linear in x, the range holds if both of its ends do.
      constexpr double kOne = 4294967296.0;
      const int64_t fu0 = std::llround(u0 * kOne), fv0 = std::llround(v0 * kOne);
      const int64_t dfu = std::llround(du.x * kOne), dfv = std::llround(du.y * kOne);
      auto inside = [&](int x) {
        const int64_t fu = fu0 + dfu * x, fv = fv0 + dfv * x;
        return fu >= (int64_t{1} << 32) && fu < (int64_t{sw} << 32) && fv >= (int64_t{1} << 32) &&
               fv < (int64_t{sh} << 32);
      };
      auto [xi_begin, xi_end] = range(1.0, sw, 1.0, sh, -1);
      xi_begin = std::clamp(xi_begin, x_begin, x_end);
      xi_end = std::clamp(xi_end, xi_begin, x_end);
      while (xi_begin < xi_end && !inside(xi_begin)) ++xi_begin;
      while (xi_end > xi_begin && !inside(xi_end - 1)) --xi_end;
      auto border = [&](int xa, int xb) {
        for (int x = xa; x < xb; ++x) {
          const double u = u0 + du.x * x, v = v0 + du.y * x;
          if (!(u >= 0.0 && v >= 0.0 && u < sw + 1.0 && v < sh + 1.0)) continue;
          const int iu = static_cast<int>(u), iv = static_cast<int>(v);
          edge(x, y, iu - 1, iv - 1, static_cast<float>(u - iu), static_cast<float>(v - iv));
        }
      };
      border(x_begin, xi_begin);
      if (xi_begin < xi_end)
        inner(y, xi_begin, xi_end, fu0 + dfu * xi_begin, fv0 + dfv * xi_begin, dfu, dfv);
      border(xi_end, x_end);
    }
  };
  // Four blocks of rows a thread (each at least 32 rows), handed out as threads free up:
  // the image's rows differ in how much of the head they cross, and a thread's half of them
  // left the other idle at the end of the warp.
  const int n_threads = resolve_threads(threads);
  const int tasks = std::max(1, std::min(4 * n_threads, out_h / 32));
  if (n_threads == 2 && tasks >= 2) {
    // Two threads, each its half of the blocks (run_halves), the caller's the half that
    // reads the SBP's top rows, which the renderer's caller made (render_impl's bands,
    // shared so): an output row reads a slanted line of SBP rows, v = a x + b y + c, so
    // the blocks go in order of v when taken in order of y if b >= 0, else backwards. Only
    // the rows near the middle, and the edge blocks shared at the end, read the other
    // core's rows.
    const bool v_rises = (g.inverse_warp * glm::dvec3(0.0, sy, 0.0)).y >= 0.0;
    run_halves(tasks, pool, [&](int q) {
      const int t = v_rises ? q : tasks - 1 - q;
      rows(out_h * t / tasks, out_h * (t + 1) / tasks);
    });
    return;
  }
  parallel_tasks(tasks, n_threads, pool,
                 [&](int t) { rows(out_h * t / tasks, out_h * (t + 1) / tasks); });
}

template <class Px>
glm::vec4 bilinear(const Px& px, int sw, int sh, int u0, int v0, float wu, float wv) {
  if (u0 >= 0 && v0 >= 0 && u0 + 1 < sw && v0 + 1 < sh) {
    const glm::vec4 top = px(u0, v0) * (1 - wu) + px(u0 + 1, v0) * wu;
    const glm::vec4 bot = px(u0, v0 + 1) * (1 - wu) + px(u0 + 1, v0 + 1) * wu;
    return top * (1 - wv) + bot * wv;
  }
  auto at = [&](int u, int v) {
    return (u < 0 || v < 0 || u >= sw || v >= sh) ? glm::vec4(0.0f) : px(u, v);
  };
  const glm::vec4 top = at(u0, v0) * (1 - wu) + at(u0 + 1, v0) * wu;
  const glm::vec4 bot = at(u0, v0 + 1) * (1 - wu) + at(u0 + 1, v0 + 1) * wu;
  return top * (1 - wv) + bot * wv;
}

#if defined(__SSE2__)
// An inner pixel of the float SBP: the bounds-free bilinear of the taps at p0, p0 + 4 (the
// next texel) and a row (`row` floats) below, then to_rgba8 (clamp, x 255 + 0.5, colour
// capped at alpha), four channels at a time. Inlined, so inside the AVX2 row it is VEX code.
__attribute__((always_inline)) inline uint32_t sse_bilinear_rgba8(const float* p0, size_t row,
                                                                  float wu, float wv) {
  const float* p1 = p0 + row;
  const __m128 a = _mm_set1_ps(1 - wu), b = _mm_set1_ps(wu);
  const __m128 top =
      _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(p0), a), _mm_mul_ps(_mm_loadu_ps(p0 + 4), b));
  const __m128 bot =
      _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(p1), a), _mm_mul_ps(_mm_loadu_ps(p1 + 4), b));
  __m128 c = _mm_add_ps(_mm_mul_ps(top, _mm_set1_ps(1 - wv)), _mm_mul_ps(bot, _mm_set1_ps(wv)));
  c = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  c = _mm_add_ps(_mm_mul_ps(c, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f));
  __m128i q = _mm_cvttps_epi32(c);                                      // r g b a
  q = _mm_min_epi16(q, _mm_shuffle_epi32(q, _MM_SHUFFLE(3, 3, 3, 3)));  // colour <= alpha
  q = _mm_packs_epi32(q, q);
  q = _mm_packus_epi16(q, q);
  return static_cast<uint32_t>(_mm_cvtsi128_si32(q));
}
#endif

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SEPIA_WARP_AVX2 1
// Rows v0, v0 + 1 of the SBP's non-zero spans lo/hi[v0 + 1], [v0 + 2] (see
// warp_to_final_rgba8): whether all four taps of (u0, v0) are zero.
inline bool transparent_at(const int* lo, const int* hi, int u0, int v0) {
  return (u0 + 1 < lo[v0 + 1] || u0 > hi[v0 + 1]) && (u0 + 1 < lo[v0 + 2] || u0 > hi[v0 + 2]);
}

// Two pixels' bilinear (one pixel per 128-bit lane, taps c00 c10 above c01 c11) at the
// fractions of their 32.32 positions (fu, fv) and (fu1, fv1): the same operations in the
// same order as the one-pixel SSE code of both warps.
__attribute__((target("avx2"), always_inline)) inline __m256 bilinear2(
    __m256 c00, __m256 c10, __m256 c01, __m256 c11, int64_t fu, int64_t fv, int64_t fu1,
    int64_t fv1) {
  const float wua = static_cast<float>(frac(fu)) * kFrac,
              wva = static_cast<float>(frac(fv)) * kFrac;
  const float wub = static_cast<float>(frac(fu1)) * kFrac,
              wvb = static_cast<float>(frac(fv1)) * kFrac;
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 wu = _mm256_setr_m128(_mm_set1_ps(wua), _mm_set1_ps(wub));
  const __m256 wv = _mm256_setr_m128(_mm_set1_ps(wva), _mm_set1_ps(wvb));
  const __m256 a = _mm256_sub_ps(one, wu), cv = _mm256_sub_ps(one, wv);
  const __m256 top = _mm256_add_ps(_mm256_mul_ps(c00, a), _mm256_mul_ps(c10, wu));
  const __m256 bot = _mm256_add_ps(_mm256_mul_ps(c01, a), _mm256_mul_ps(c11, wu));
  return _mm256_add_ps(_mm256_mul_ps(top, cv), _mm256_mul_ps(bot, wv));
}

// Two pixels' rounded channels (32-bit r g b a per lane) to out[0] and out[1], colour
// capped at alpha (premultiplied)
__attribute__((target("avx2"), always_inline)) inline void store2_rgba8(__m256i q, uint32_t* out) {
  q = _mm256_min_epi16(q, _mm256_shuffle_epi32(q, _MM_SHUFFLE(3, 3, 3, 3)));
  q = _mm256_packs_epi32(q, q);
  q = _mm256_packus_epi16(q, q);
  out[0] = static_cast<uint32_t>(_mm256_extract_epi32(q, 0));
  out[1] = static_cast<uint32_t>(_mm256_extract_epi32(q, 4));
}

// The float warp's row [xa, xb) trimmed of its transparent margins, tested from both ends
// (fu, fv moved to the new xa): the pixels between are all computed (a transparent one
// comes out 0, as it was), with no test a pixel.
inline void trim_transparent_margins(const int* lo, const int* hi, int& xa, int& xb, int64_t& fu,
                                     int64_t& fv, int64_t dfu, int64_t dfv) {
  const auto transparent_px = [&](int x) {
    const int64_t f = fu + dfu * (x - xa), h = fv + dfv * (x - xa);
    return transparent_at(lo, hi, static_cast<int>(f >> 32) - 1, static_cast<int>(h >> 32) - 1);
  };
  int x = xa;
  while (x < xb && transparent_px(x)) ++x;
  while (xb > x && transparent_px(xb - 1)) --xb;
  fu += dfu * (x - xa);
  fv += dfv * (x - xa);
  xa = x;
}

// the first SBP float of the taps of the inner pixel at (fu, fv)
inline const float* taps_at(const glm::vec4* sbp, int sw, int64_t fu, int64_t fv) {
  return &sbp[static_cast<size_t>(static_cast<int>(fv >> 32) - 1) * sw +
              (static_cast<int>(fu >> 32) - 1)]
              .x;
}

// Inner pixels x and x + 1 of a row at (fu, fv) and one step on: two pixels a step (one per
// 128-bit lane), the same operations in the same order as the SSE inner pixel (and edge():
// the bounds-free bilinear, then to_rgba8), so the same bytes.
__attribute__((target("avx2"), always_inline)) inline void warp2_float(const glm::vec4* sbp, int sw,
                                                                       uint32_t* out, int64_t fu,
                                                                       int64_t fv, int64_t dfu,
                                                                       int64_t dfv) {
  const __m256 one = _mm256_set1_ps(1.0f), k255 = _mm256_set1_ps(255.0f),
               half = _mm256_set1_ps(0.5f), zero = _mm256_setzero_ps();
  const int64_t fu1 = fu + dfu, fv1 = fv + dfv;
  const float* pa = taps_at(sbp, sw, fu, fv);
  const float* pb = taps_at(sbp, sw, fu1, fv1);
  const size_t row = 4 * static_cast<size_t>(sw);
  const __m256 a0 = _mm256_loadu_ps(pa), a1 = _mm256_loadu_ps(pa + row);  // taps u0, u0 + 1
  const __m256 b0 = _mm256_loadu_ps(pb), b1 = _mm256_loadu_ps(pb + row);
  const __m256 c00 = _mm256_permute2f128_ps(a0, b0, 0x20),
               c10 = _mm256_permute2f128_ps(a0, b0, 0x31);
  const __m256 c01 = _mm256_permute2f128_ps(a1, b1, 0x20),
               c11 = _mm256_permute2f128_ps(a1, b1, 0x31);
  __m256 c = bilinear2(c00, c10, c01, c11, fu, fv, fu1, fv1);
  c = _mm256_min_ps(_mm256_max_ps(c, zero), one);
  c = _mm256_add_ps(_mm256_mul_ps(c, k255), half);
  store2_rgba8(_mm256_cvttps_epi32(c), out);
}

// the odd last pixel of a row, as the SSE inner pixel
inline uint32_t warp1_float(const glm::vec4* sbp, int sw, int64_t fu, int64_t fv) {
  return sse_bilinear_rgba8(taps_at(sbp, sw, fu, fv), 4 * static_cast<size_t>(sw),
                            static_cast<float>(frac(fu)) * kFrac,
                            static_cast<float>(frac(fv)) * kFrac);
}

// The float warp's inner pixels [xa, xb) of one row, two pixels a step. The transparent
// pixels before the first and after the last with a non-zero tap are left as they are
// (zero); one between is computed: its taps are +0, and it rounds to 0, the same.
__attribute__((target("avx2"))) void warp_row_float_avx2(const glm::vec4* sbp, int sw,
                                                         const int* lo, const int* hi,
                                                         uint32_t* out, int xa, int xb, int64_t fu,
                                                         int64_t fv, int64_t dfu, int64_t dfv) {
  trim_transparent_margins(lo, hi, xa, xb, fu, fv, dfu, dfv);
  int x = xa;
  for (; x + 2 <= xb; x += 2, fu += 2 * dfu, fv += 2 * dfv)
    warp2_float(sbp, sw, out + x, fu, fv, dfu, dfv);
  if (x < xb) out[x] = warp1_float(sbp, sw, fu, fv);
}

// The same row four pixels a step (one per 128-bit lane of a 512-bit vector; the last
// pixels two a step and one, as above), each lane's operations those of the SSE inner
// pixel in the same order, so the same bytes (no FMA: warp2d.cpp is compiled with
// -ffp-contract=off, as AVX-512F brings fused multiply-adds that round once).
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"))) void warp_row_float_avx512(
    const glm::vec4* sbp, int sw, const int* lo, const int* hi, uint32_t* out, int xa, int xb,
    int64_t fu, int64_t fv, int64_t dfu, int64_t dfv) {
  trim_transparent_margins(lo, hi, xa, xb, fu, fv, dfu, dfv);
  const __m512 one = _mm512_set1_ps(1.0f), k255 = _mm512_set1_ps(255.0f),
               half = _mm512_set1_ps(0.5f), zero = _mm512_setzero_ps();
  // lane q of 16 takes pixel q / 4's weight
  const __m512i spread = _mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
  // from the taps u0 | u0 + 1 of pixels 0 1 (first source) and 2 3 (second): tap u0 of the
  // four pixels (tap0), and tap u0 + 1 (tap1)
  const __m512i tap0 = _mm512_setr_epi32(0, 1, 2, 3, 8, 9, 10, 11, 16, 17, 18, 19, 24, 25, 26, 27);
  const __m512i tap1 = _mm512_add_epi32(tap0, _mm512_set1_epi32(4));
  const size_t row = 4 * static_cast<size_t>(sw);
  int x = xa;
  for (; x + 4 <= xb; x += 4, fu += 4 * dfu, fv += 4 * dfv) {
    int64_t pu[4], pv[4];
    const float* p[4];
    float wu[4], wv[4];
    for (int q = 0; q < 4; ++q) {
      pu[q] = fu + q * dfu;
      pv[q] = fv + q * dfv;
      p[q] = taps_at(sbp, sw, pu[q], pv[q]);
      wu[q] = static_cast<float>(frac(pu[q])) * kFrac;
      wv[q] = static_cast<float>(frac(pv[q])) * kFrac;
    }
    // taps u0 | u0 + 1 of pixels 0, 1 (and 2, 3), then by tap: lanes are pixels 0 1 2 3
    const __m512 t01 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_loadu_ps(p[0])),
                                          _mm256_loadu_ps(p[1]), 1);
    const __m512 t23 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_loadu_ps(p[2])),
                                          _mm256_loadu_ps(p[3]), 1);
    const __m512 b01 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_loadu_ps(p[0] + row)),
                                          _mm256_loadu_ps(p[1] + row), 1);
    const __m512 b23 = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_loadu_ps(p[2] + row)),
                                          _mm256_loadu_ps(p[3] + row), 1);
    const __m512 c00 = _mm512_permutex2var_ps(t01, tap0, t23),
                 c10 = _mm512_permutex2var_ps(t01, tap1, t23);
    const __m512 c01 = _mm512_permutex2var_ps(b01, tap0, b23),
                 c11 = _mm512_permutex2var_ps(b01, tap1, b23);
    const __m512 u = _mm512_permutexvar_ps(spread, _mm512_castps128_ps512(_mm_loadu_ps(wu)));
    const __m512 v = _mm512_permutexvar_ps(spread, _mm512_castps128_ps512(_mm_loadu_ps(wv)));
    const __m512 a = _mm512_sub_ps(one, u), cv = _mm512_sub_ps(one, v);
    const __m512 top = _mm512_add_ps(_mm512_mul_ps(c00, a), _mm512_mul_ps(c10, u));
    const __m512 bot = _mm512_add_ps(_mm512_mul_ps(c01, a), _mm512_mul_ps(c11, u));
    __m512 c = _mm512_add_ps(_mm512_mul_ps(top, cv), _mm512_mul_ps(bot, v));
    c = _mm512_min_ps(_mm512_max_ps(c, zero), one);
    c = _mm512_add_ps(_mm512_mul_ps(c, k255), half);
    __m512i q = _mm512_cvttps_epi32(c);  // 0..255 a channel
    // colour capped at alpha (as the SSE pixel's min_epi16 on these 0..255), then a byte
    // a channel (its packs saturate nothing here)
    q = _mm512_min_epi32(q, _mm512_shuffle_epi32(q, _MM_PERM_DDDD));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + x), _mm512_cvtepi32_epi8(q));
  }
  for (; x + 2 <= xb; x += 2, fu += 2 * dfu, fv += 2 * dfv)
    warp2_float(sbp, sw, out + x, fu, fv, dfu, dfv);
  if (x < xb) out[x] = warp1_float(sbp, sw, fu, fv);
}
#endif

#if defined(__SSE2__)
// whether the four 8-bit taps at p0, p0 + 1 and a row (sw pixels) below are all zero
inline bool taps8_zero(const uint32_t* p0, int sw) {
  uint64_t t0, t1;
  std::memcpy(&t0, p0, 8);
  std::memcpy(&t1, p0 + sw, 8);
  return (t0 | t1) == 0;
}

// An inner pixel of the 8-bit SBP: as warp_to_final's sample() on it (bilinear in float,
// the bounds-free branch of bilinear(), then rounded), four channels at a time.
__attribute__((always_inline)) inline uint32_t sse_bilinear8(const uint32_t* p0, int sw, float wu,
                                                             float wv) {
  uint64_t t0, t1;
  std::memcpy(&t0, p0, 8);
  std::memcpy(&t1, p0 + sw, 8);
  const __m128i zero = _mm_setzero_si128();
  const __m128i r0 = _mm_unpacklo_epi8(_mm_cvtsi64_si128(static_cast<long long>(t0)), zero);
  const __m128i r1 = _mm_unpacklo_epi8(_mm_cvtsi64_si128(static_cast<long long>(t1)), zero);
  const __m128 c00 = _mm_cvtepi32_ps(_mm_unpacklo_epi16(r0, zero));
  const __m128 c10 = _mm_cvtepi32_ps(_mm_unpackhi_epi16(r0, zero));
  const __m128 c01 = _mm_cvtepi32_ps(_mm_unpacklo_epi16(r1, zero));
  const __m128 c11 = _mm_cvtepi32_ps(_mm_unpackhi_epi16(r1, zero));
  const __m128 a = _mm_set1_ps(1 - wu), b = _mm_set1_ps(wu);
  const __m128 top = _mm_add_ps(_mm_mul_ps(c00, a), _mm_mul_ps(c10, b));
  const __m128 bot = _mm_add_ps(_mm_mul_ps(c01, a), _mm_mul_ps(c11, b));
  __m128 c = _mm_add_ps(_mm_mul_ps(top, _mm_set1_ps(1 - wv)), _mm_mul_ps(bot, _mm_set1_ps(wv)));
  c = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(255.0f));
  __m128i q = _mm_cvttps_epi32(_mm_add_ps(c, _mm_set1_ps(0.5f)));       // r g b a
  q = _mm_min_epi16(q, _mm_shuffle_epi32(q, _MM_SHUFFLE(3, 3, 3, 3)));  // colour <= alpha
  q = _mm_packs_epi32(q, q);
  q = _mm_packus_epi16(q, q);
  return static_cast<uint32_t>(_mm_cvtsi128_si32(q));
}
#endif

#if defined(SEPIA_WARP_AVX2)
// The 8-bit warp's inner pixels [xa, xb) of one row, two pixels a step (one per 128-bit
// lane), the same operations in the same order as sse_bilinear8, so the same bytes. As in
// warp_row_float_avx2, only the transparent margins are tested; a pixel between with all
// taps zero comes out 0, as it was (fixed mode's warp was 20% of its frame's
// instructions with a test a pixel, in SSE).
__attribute__((target("avx2"))) void warp_row_8bit_avx2(const uint32_t* sbp, int sw,
                                                        uint32_t* out, int xa, int xb, int64_t fu,
                                                        int64_t fv, int64_t dfu, int64_t dfv) {
  const auto at = [&](int64_t f, int64_t h) {
    return sbp + static_cast<size_t>(static_cast<int>(h >> 32) - 1) * sw +
           (static_cast<int>(f >> 32) - 1);
  };
  const auto transparent_px = [&](int x) {
    return taps8_zero(at(fu + dfu * (x - xa), fv + dfv * (x - xa)), sw);
  };
  int x = xa;
  while (x < xb && transparent_px(x)) ++x;
  while (xb > x && transparent_px(xb - 1)) --xb;
  fu += dfu * (x - xa);
  fv += dfv * (x - xa);
  const __m256 k255 = _mm256_set1_ps(255.0f), half = _mm256_set1_ps(0.5f),
               zero = _mm256_setzero_ps();
  for (; x + 2 <= xb; x += 2, fu += 2 * dfu, fv += 2 * dfv) {
    const int64_t fu1 = fu + dfu, fv1 = fv + dfv;
    const uint32_t *pa = at(fu, fv), *pb = at(fu1, fv1);
    // taps u0 | u0 + 1 of each pixel's two rows, 8 channels widened to 32 bits
    const __m256i a0 = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pa)));
    const __m256i a1 =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pa + sw)));
    const __m256i b0 = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pb)));
    const __m256i b1 =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pb + sw)));
    const __m256 c00 = _mm256_cvtepi32_ps(_mm256_permute2x128_si256(a0, b0, 0x20)),
                 c10 = _mm256_cvtepi32_ps(_mm256_permute2x128_si256(a0, b0, 0x31));
    const __m256 c01 = _mm256_cvtepi32_ps(_mm256_permute2x128_si256(a1, b1, 0x20)),
                 c11 = _mm256_cvtepi32_ps(_mm256_permute2x128_si256(a1, b1, 0x31));
    __m256 c = bilinear2(c00, c10, c01, c11, fu, fv, fu1, fv1);
    c = _mm256_min_ps(_mm256_max_ps(c, zero), k255);
    store2_rgba8(_mm256_cvttps_epi32(_mm256_add_ps(c, half)), out + x);
  }
  if (x < xb)  // the odd last pixel
    out[x] = sse_bilinear8(at(fu, fv), sw, static_cast<float>(frac(fu)) * kFrac,
                           static_cast<float>(frac(fv)) * kFrac);
}
#endif

}  // namespace

ImageRgba8 warp_to_final_rgba8(const ImageRgbaF& sbp, const FrameGeometry& g, int out_w, int out_h,
                               int threads, WorkerPool* pool, bool simd, const RowSpans* spans) {
  (void)simd;  // without SSE2, scalar only
  ImageRgba8 out(out_w, out_h);
  const auto px = [&](int u, int v) { return sbp.at(u, v); };
  const int sw = sbp.width, sh = sbp.height;
  // The span of non-zero pixels of each SBP row: outside it, all four taps are zero and
  // the output pixel stays transparent. Found from both ends of the row, so that only the
  // transparent margins are read.
  // (a -0.0 counts as data: harmless). The renderer's bands may have found them already,
  // each in its own rows while they were in its cache (render_sbp_float's spans).
  RowSpans own;
  if (!spans) {
    row_spans(sbp, own);
    spans = &own;
  } else if (spans->lo.size() != static_cast<size_t>(sh) || spans->hi.size() != spans->lo.size()) {
    throw std::invalid_argument("warp_to_final_rgba8: the spans are not one a row of the SBP");
  }
  // with an empty row above and below, for the taps of the edge rows
  std::vector<int> lo(static_cast<size_t>(sh) + 2, sw), hi(static_cast<size_t>(sh) + 2, -1);
  std::copy(spans->lo.begin(), spans->lo.end(), lo.begin() + 1);
  std::copy(spans->hi.begin(), spans->hi.end(), hi.begin() + 1);
  Occupied occ{sw, -1, sh, -1};
  for (int v = 0; v < sh; ++v)
    if (lo[v + 1] <= hi[v + 1]) {
      occ = {std::min(occ.u0, lo[v + 1]), std::max(occ.u1, hi[v + 1]), std::min(occ.v0, v), v};
    }
  if (occ.u0 > occ.u1) {  // nothing to warp (the sizes are still checked)
    scan_checks(sw, sh, g, out_w, out_h);
    return out;
  }
  // rows v0 and v0 + 1 are lo/hi[v0 + 1] and [v0 + 2]; columns u0 and u0 + 1
  const auto transparent = [&](int u0, int v0) {
    return (u0 + 1 < lo[v0 + 1] || u0 > hi[v0 + 1]) && (u0 + 1 < lo[v0 + 2] || u0 > hi[v0 + 2]);
  };
  const auto edge = [&](int x, int y, int u0, int v0, float wu, float wv) {
    if (!transparent(u0, v0)) out.at(x, y) = to_rgba8(bilinear(px, sw, sh, u0, v0, wu, wv));
  };
#if defined(__SSE2__)
  // the same arithmetic as edge() (bilinear, then to_rgba8), four channels at a time
  const auto inner = [&](int x, int y, int u0, int v0, float wu, float wv) {
    if (transparent(u0, v0)) return;
    out.at(x, y) = sse_bilinear_rgba8(&sbp.px[static_cast<size_t>(v0) * sw + u0].x,
                                      4 * static_cast<size_t>(sw), wu, wv);
  };
  if (simd) {
#if defined(SEPIA_WARP_AVX2)
    if (cpu_has_avx512()) {
      scan(
          sw, sh, g, out_w, out_h, edge,
          [&](int y, int xa, int xb, int64_t fu, int64_t fv, int64_t dfu, int64_t dfv) {
            warp_row_float_avx512(sbp.px.data(), sw, lo.data(), hi.data(), &out.at(0, y), xa, xb,
                                  fu, fv, dfu, dfv);
          },
          threads, pool, occ);
      return out;
    }
    if (cpu_has_avx2()) {
      scan(
          sw, sh, g, out_w, out_h, edge,
          [&](int y, int xa, int xb, int64_t fu, int64_t fv, int64_t dfu, int64_t dfv) {
            warp_row_float_avx2(sbp.px.data(), sw, lo.data(), hi.data(), &out.at(0, y), xa, xb, fu,
                                fv, dfu, dfv);
          },
          threads, pool, occ);
      return out;
    }
#endif
    scan(sw, sh, g, out_w, out_h, edge, per_pixel(inner), threads, pool, occ);
    return out;
  }
#endif
  scan(sw, sh, g, out_w, out_h, edge, per_pixel(edge), threads, pool, occ);
  return out;
}

ImageRgba8 warp_to_final(const ImageRgba8& sbp, const FrameGeometry& g, int out_w, int out_h,
                         int threads, WorkerPool* pool, bool simd) {
  (void)simd;  // without SSE2, scalar only
  ImageRgba8 out(out_w, out_h);
  // the box of the non-zero pixels, each row from both ends (only the margins are read)
  const int sw0 = sbp.width, sh0 = sbp.height;
  Occupied occ{sw0, -1, sh0, -1};
  for (int v = 0; v < sh0; ++v) {
    const uint32_t* row = &sbp.px[static_cast<size_t>(v) * sw0];
    int b = 0, e = sw0 - 1;
    while (b < sw0 && row[b] == 0) ++b;
    if (b == sw0) continue;
    while (row[e] == 0) --e;
    occ = {std::min(occ.u0, b), std::max(occ.u1, e), std::min(occ.v0, v), v};
  }
  if (occ.u0 > occ.u1) {  // nothing to warp (the sizes are still checked)
    scan_checks(sw0, sh0, g, out_w, out_h);
    return out;
  }
  const auto px = [&](int u, int v) {
    const uint32_t p = sbp.at(u, v);
    return glm::vec4(channel8(p, 0), channel8(p, 1), channel8(p, 2), channel8(p, 3));
  };
  const auto sample = [&](int x, int y, int u0, int v0, float wu, float wv) {
    const glm::vec4 c = bilinear(px, sbp.width, sbp.height, u0, v0, wu, wv);
    // round to nearest; colour capped at alpha keeps the pixel premultiplied
    auto q = [](float f) { return static_cast<uint32_t>(std::clamp(f, 0.0f, 255.0f) + 0.5f); };
    const uint32_t a = q(c.a);
    out.at(x, y) = pack_rgba8(std::min(a, q(c.r)), std::min(a, q(c.g)), std::min(a, q(c.b)), a);
  };
#if defined(__SSE2__)
  // The same arithmetic as sample() on an inner pixel (bilinear in float, the bounds-free
  // branch of bilinear(), then q()), four channels at a time; a pixel whose four taps are
  // all zero stays zero, as sample() would leave it (0 * w sums to +0, rounds to 0).
  const int sw = sbp.width;
  const auto inner = [&](int x, int y, int u0, int v0, float wu, float wv) {
    const uint32_t* p0 = &sbp.px[static_cast<size_t>(v0) * sw + u0];
    if (taps8_zero(p0, sw)) return;
    out.at(x, y) = sse_bilinear8(p0, sw, wu, wv);
  };
#if defined(SEPIA_WARP_AVX2)
  if (simd && cpu_has_avx2()) {
    scan(
        sbp.width, sbp.height, g, out_w, out_h, sample,
        [&](int y, int xa, int xb, int64_t fu, int64_t fv, int64_t dfu, int64_t dfv) {
          warp_row_8bit_avx2(sbp.px.data(), sw, &out.at(0, y), xa, xb, fu, fv, dfu, dfv);
        },
        threads, pool, occ);
    return out;
  }
#endif
  if (simd)
    scan(sbp.width, sbp.height, g, out_w, out_h, sample, per_pixel(inner), threads, pool, occ);
  else
#endif
    scan(sbp.width, sbp.height, g, out_w, out_h, sample, per_pixel(sample), threads, pool, occ);
  return out;
}

}  // namespace sepia
