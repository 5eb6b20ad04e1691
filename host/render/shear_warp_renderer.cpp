#include "shear_warp_renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_precision.hpp>
#include <limits>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "cpu_features.h"
#include "golden_blend.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include "x86_intrinsics.h"

namespace sepia {
namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

struct ShadeLight {
  glm::vec3 l, h;  // light and half vector in world space
  float intensity;
};
struct ShadeConstants {
  float ka, kd, ks, shininess;
  unsigned exponent;  // the shininess if whole
  bool whole;
};

struct FrameTables {
  std::vector<float> alpha;      // 4096: corrected opacity of a 12-bit opacity
  std::vector<glm::vec2> shade;  // kNormalCodes + 1 (last: no normal)
  // the end of the principal axis's packed voxels: the vector shading reads whole blocks
  // of 8 voxels past a run's end while they lie before it
  const ClassifiedVoxel* voxels_end = nullptr;
  // what make_table_part needs (set by prepare_tables)
  float len = 1.0f;   // the sample distance in slices (opacity correction)
  bool correct = true;
  bool shading = true;
  std::vector<ShadeLight> lights;
  ShadeConstants k{};
};

// The shade table's entries [c0, c1): per light two dot products and a power (by squaring
// for a whole-number shininess), summed over the lights, then (ambient + diffuse) / 255
// and specular. One pass over blocks of 256 normals with the per-light factors in arrays
// of one block (in L1; the whole table's passes over 64 KB arrays, one per operation, were
// 4% of a brainsmall frame), each entry's operations in the order of one normal at a time,
// so that any vector width gives the same floats (no FMA: it rounds once where this
// rounds twice).
__attribute__((always_inline)) inline void shade_table_block(const float* nx, const float* ny,
                                                             const float* nz,
                                                             const std::vector<ShadeLight>& lights,
                                                             const ShadeConstants& k,
                                                             glm::vec2* out, int c0, int c1) {
  constexpr int kBlock = 256;
  float diff[kBlock], spec[kBlock], x[kBlock], r[kBlock];
  for (int b = c0; b < c1; b += kBlock) {
    const int n = std::min(kBlock, c1 - b);
    for (int c = 0; c < n; ++c) diff[c] = spec[c] = 0.0f;
    for (const ShadeLight& L : lights) {
      const float *px = nx + b, *py = ny + b, *pz = nz + b;
      for (int c = 0; c < n; ++c) {
        diff[c] += std::abs(px[c] * L.l.x + py[c] * L.l.y + pz[c] * L.l.z) * L.intensity;
        x[c] = std::abs(px[c] * L.h.x + py[c] * L.h.y + pz[c] * L.h.z);
        r[c] = 1.0f;
      }
      if (k.whole) {
        for (unsigned e = k.exponent; e; e >>= 1) {
          if (e & 1u)
            for (int c = 0; c < n; ++c) r[c] *= x[c];
          for (int c = 0; c < n; ++c) x[c] *= x[c];
        }
      } else {
        for (int c = 0; c < n; ++c) r[c] = std::pow(x[c], k.shininess);
      }
      for (int c = 0; c < n; ++c) spec[c] += r[c] * L.intensity;
    }
    for (int c = 0; c < n; ++c)
      out[b + c] = glm::vec2((k.ka + k.kd * diff[c]) / 255.0f, k.ks * spec[c]);
  }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
// The same loops, vectorized eight wide (AVX2 without FMA: the same floats)
__attribute__((target("avx2"))) void shade_table_avx2(const float* nx, const float* ny,
                                                      const float* nz,
                                                      const std::vector<ShadeLight>& lights,
                                                      const ShadeConstants& k, glm::vec2* out,
                                                      int c0, int c1) {
  shade_table_block(nx, ny, nz, lights, k, out, c0, c1);
}
#endif

// correct: the opacity correction for the sample distance (Over); else the classified
// opacity as it is (Mip, Minip: extrema of the field's values, not an integral).
// Into t, whose storage is reused from frame to frame (every entry is written: sizing
// the shade table afresh zeroed 128 KB a frame, 1% of a brainsmall frame's instructions).
// Both tables are rebuilt every frame (VolPack's vpShadeTable does the same), in float, in
// loops over the entries that the compiler vectorizes, in kTableParts parts
// (make_table_part) that the frame's threads share: built on one thread they were 6% of
// a brainsmall frame's instructions while the other thread waited.
constexpr int kAlphaParts = 2, kShadeParts = 4, kTableParts = kAlphaParts + kShadeParts;

void prepare_tables(FrameTables& t, const FrameGeometry& g, const ShadingParams& sp,
                    int supersample, bool correct) {
  t.alpha.resize(4096);
  t.len = static_cast<float>(g.slice_distance / supersample);
  t.correct = correct;
  t.shade.resize(kNormalCodes + 1);
  t.shading = sp.enabled;
  t.lights.clear();
  const glm::dmat3 eye_to_world = glm::transpose(g.world_to_eye);
  for (const auto& l : sp.lights) {
    const double ll = glm::length(l.direction_eye);
    if (!(ll > 0.0)) continue;
    const glm::dvec3 ld = l.direction_eye / ll;
    t.lights.push_back(ShadeLight{glm::vec3(eye_to_world * ld),
                                  glm::vec3(eye_to_world * half_vector(ld)),
                                  static_cast<float>(l.intensity)});
  }
  t.k = ShadeConstants{static_cast<float>(sp.ambient), static_cast<float>(sp.diffuse),
                       static_cast<float>(sp.specular), static_cast<float>(sp.shininess),
                       whole_exponent(sp.shininess) ? static_cast<unsigned>(sp.shininess) : 0u,
                       whole_exponent(sp.shininess)};
  // no normal (vanishing gradient): ambient only
  t.shade[kNormalCodes] = glm::vec2(sp.enabled ? static_cast<float>(sp.ambient / 255.0)
                                               : 1.0f / 255.0f,
                                    0.0f);
}

// Part `part` of kTableParts: entries of the opacity table (the first kAlphaParts), or of
// the shade table (the rest; blocks of 256 normals, as one pass over the table makes them,
// so the same floats).
void make_table_part(FrameTables& t, int part) {
  static const std::vector<float> log1m = [] {  // ln(1 - a / 4095), constant
    std::vector<float> l(4096);
    for (int a = 0; a < 4096; ++a)
      l[a] = a == 4095 ? -std::numeric_limits<float>::infinity()
                       : static_cast<float>(std::log1p(-a / 4095.0));
    return l;
  }();
  if (part < kAlphaParts) {
    const int a0 = 4096 / kAlphaParts * part, a1 = a0 + 4096 / kAlphaParts;
    const float len = t.len;
    if (t.correct)
      for (int a = a0; a < a1; ++a) {
        // 1 - e^x, with a series where e^x's rounding would swamp a small opacity
        const float x = len * log1m[a];
        t.alpha[a] = x > -1.0f / 64.0f
                         ? -x * (1.0f + x * (0.5f + x * (1.0f / 6.0f + x * (1.0f / 24.0f))))
                         : 1.0f - std::exp(x);
      }
    else
      for (int a = a0; a < a1; ++a) t.alpha[a] = static_cast<float>(a / 4095.0);
    if (a0 == 0) t.alpha[0] = 0.0f;  // not -0: the transparent voxels that runs bridge shade to +0
    return;
  }
  static_assert(kNormalCodes % (256 * kShadeParts) == 0);
  const int c0 = kNormalCodes / kShadeParts * (part - kAlphaParts),
            c1 = c0 + kNormalCodes / kShadeParts;
  if (!t.shading) {
    std::fill(t.shade.begin() + c0, t.shade.begin() + c1, glm::vec2(1.0f / 255.0f, 0.0f));
    return;
  }
  // Decoded normals are a constant table (structure of arrays). Per frame, the lights (not
  // the 2^14 normals) are rotated into world space: n_eye . l = n_world . (R^T l). Then per
  // normal two dot products and a power (by squaring for whole-number shininess).
  struct Normals {
    std::vector<float> x, y, z;
  };
  static const Normals normals = [] {
    Normals n{std::vector<float>(kNormalCodes), std::vector<float>(kNormalCodes),
              std::vector<float>(kNormalCodes)};
    for (int c = 0; c < kNormalCodes; ++c) {
      const glm::dvec3 d = decode_normal(static_cast<uint16_t>(c));
      n.x[c] = static_cast<float>(d.x);
      n.y[c] = static_cast<float>(d.y);
      n.z[c] = static_cast<float>(d.z);
    }
    return n;
  }();
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  if (__builtin_cpu_supports("avx2")) {
    shade_table_avx2(normals.x.data(), normals.y.data(), normals.z.data(), t.lights, t.k,
                     t.shade.data(), c0, c1);
  } else
#endif
    shade_table_block(normals.x.data(), normals.y.data(), normals.z.data(), t.lights, t.k,
                      t.shade.data(), c0, c1);
}

// the shade table's entry of a normal code: the code itself (kNoNormal is the last entry)
static_assert(kNoNormal == kNormalCodes);
inline int shade_index(uint16_t code) { return code; }

// base colour * (ambient + diffuse) + specular, capped at 1 (before the opacity)
inline glm::vec3 shaded_colour(const ClassifiedVoxel& v, glm::vec2 sh) {
  return glm::min(glm::vec3(v.r, v.g, v.b) * sh.x + sh.y, glm::vec3(1.0f));
}

struct FloatMode {
  using Vox = glm::vec4;
  using Acc = glm::vec4;
  struct W {
    float w00, w10, w01, w11, wk;
  };
  static W weights(double fu, double fv, double wk) {
    const float a = static_cast<float>(fu), b = static_cast<float>(fv);
    return {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b, static_cast<float>(wk)};
  }
#if defined(__SSE2__)
  // The same operations, in the same order, as the generic shade() below.
  static Vox shade(const ClassifiedVoxel& v, float a, glm::vec2 sh) {
    uint32_t rgbx;
    std::memcpy(&rgbx, &v.r, 4);
    const __m128i zero = _mm_setzero_si128();
    const __m128i c32 = _mm_unpacklo_epi16(
        _mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(rgbx)), zero), zero);
    __m128 c = _mm_add_ps(_mm_mul_ps(_mm_cvtepi32_ps(c32), _mm_set1_ps(sh.x)), _mm_set1_ps(sh.y));
    c = _mm_min_ps(c, _mm_set1_ps(1.0f));
    // alpha lane: 1, so that the product below is (c a, a)
    const __m128 rgb_mask = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
    c = _mm_or_ps(_mm_and_ps(c, rgb_mask), _mm_set_ps(1.0f, 0.0f, 0.0f, 0.0f));
    Vox out;
    _mm_storeu_ps(&out.x, _mm_mul_ps(c, _mm_set1_ps(a)));
    return out;
  }
  // The same operations, in the same order, four channels at a time.
  static Vox bilerp(const Vox* r0, const Vox* r1, const W& w) {
    __m128 s = _mm_mul_ps(_mm_loadu_ps(&r0[0].x), _mm_set1_ps(w.w00));
    s = _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(&r0[1].x), _mm_set1_ps(w.w10)));
    s = _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(&r1[0].x), _mm_set1_ps(w.w01)));
    s = _mm_add_ps(s, _mm_mul_ps(_mm_loadu_ps(&r1[1].x), _mm_set1_ps(w.w11)));
    Vox out;
    _mm_storeu_ps(&out.x, s);
    return out;
  }
  static Vox lerp_k(const Vox& a, const Vox& b, const W& w) {
    const __m128 va = _mm_loadu_ps(&a.x);
    const __m128 d = _mm_sub_ps(_mm_loadu_ps(&b.x), va);
    Vox out;
    _mm_storeu_ps(&out.x, _mm_add_ps(va, _mm_mul_ps(d, _mm_set1_ps(w.wk))));
    return out;
  }
  static bool over(Acc& acc, const Vox& s, float threshold) {
    const __m128 a = _mm_loadu_ps(&acc.x);
    const __m128 t = _mm_sub_ps(_mm_set1_ps(1.0f), _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 3, 3, 3)));
    _mm_storeu_ps(&acc.x, _mm_add_ps(a, _mm_mul_ps(t, _mm_loadu_ps(&s.x))));
    return acc.a >= threshold;
  }
#else
  static Vox bilerp(const Vox* r0, const Vox* r1, const W& w) {
    return r0[0] * w.w00 + r0[1] * w.w10 + r1[0] * w.w01 + r1[1] * w.w11;
  }
  static Vox lerp_k(const Vox& a, const Vox& b, const W& w) { return a + (b - a) * w.wk; }
  static Vox shade(const ClassifiedVoxel& v, float a, glm::vec2 sh) {
    return glm::vec4(shaded_colour(v, sh) * a, a);
  }
  static bool over(Acc& acc, const Vox& s, float threshold) {
    acc += (1.0f - acc.a) * s;
    return acc.a >= threshold;
  }
#endif
  static void mip(Acc& acc, const Vox& s) { acc = glm::max(acc, s); }
  static void minip(Acc& acc, const Vox& s, float sel) {
    if (s.a > 0.0f && s.a >= sel) acc = glm::min(acc, s);
  }
  static float threshold(double t) { return static_cast<float>(t); }
  static float select(double t) { return static_cast<float>(t); }
  static Acc identity(Composite c) { return Acc(c == Composite::Minip ? 1.0f : 0.0f); }
  // Iso: a hit (sel > 0, so s.a > 0 below) and its colour, unpremultiplied and opaque
  static bool iso_hit(const Vox& s, float sel) { return s.a >= sel; }
  static Acc iso_colour(const Vox& s) {
    return Acc(glm::min(glm::vec3(s) / s.a, glm::vec3(1.0f)), 1.0f);
  }
};

struct FixedMode {
  using Vox = glm::u16vec4;  // 12-bit channels
  using Acc = glm::u16vec4;  // 16-bit channels
  struct W {
    uint32_t w00, w10, w01, w11, wk;
  };
  static W weights(double fu, double fv, double wk) {
    const uint32_t a = static_cast<uint32_t>(std::lround(fu * 256.0));
    const uint32_t b = static_cast<uint32_t>(std::lround(fv * 256.0));
    return {(256 - a) * (256 - b), a * (256 - b), (256 - a) * b, a * b,
            static_cast<uint32_t>(std::lround(wk * 256.0))};
  }
  static Vox shade(const ClassifiedVoxel& v, float a, glm::vec2 sh) {
    const glm::vec3 c = shaded_colour(v, sh) * a;
    auto q = [](float x) {
      return static_cast<uint16_t>(std::lround(std::clamp(x, 0.0f, 1.0f) * 4095.0f));
    };
    return Vox(q(c.r), q(c.g), q(c.b), q(a));
  }
  static Vox bilerp(const Vox* r0, const Vox* r1, const W& w) {
    Vox out;
    for (int c = 0; c < 4; ++c)
      out[c] = static_cast<uint16_t>(
          (w.w00 * r0[0][c] + w.w10 * r0[1][c] + w.w01 * r1[0][c] + w.w11 * r1[1][c] + 32768u) >>
          16);
    return out;
  }
  static Vox lerp_k(const Vox& a, const Vox& b, const W& w) {
    Vox out;
    for (int c = 0; c < 4; ++c)
      out[c] = static_cast<uint16_t>(((256 - w.wk) * a[c] + w.wk * b[c] + 128u) >> 8);
    return out;
  }
  static bool over(Acc& acc, const Vox& s, uint32_t threshold) {
    const uint32_t inv = 65535u - acc.a;
    for (int c = 0; c < 4; ++c) {
      const uint32_t s16 = (static_cast<uint32_t>(s[c]) << 4) | (s[c] >> 8);
      acc[c] = static_cast<uint16_t>(golden::add_sat(acc[c], golden::mul_round(inv, s16, 16), 16));
    }
    return acc.a >= threshold;
  }
  static uint32_t threshold(double t) {
    return t >= 1.0 ? 65536u : static_cast<uint32_t>(std::lround(std::max(0.0, t) * 65535.0));
  }
  // 12-bit sample to the accumulator's 16 bits, as over() widens it
  static uint16_t widen(uint16_t x) { return static_cast<uint16_t>((x << 4) | (x >> 8)); }
  static void mip(Acc& acc, const Vox& s) {
    for (int c = 0; c < 4; ++c) acc[c] = std::max(acc[c], widen(s[c]));
  }
  static void minip(Acc& acc, const Vox& s, uint32_t sel) {
    if (s.a < sel) return;
    for (int c = 0; c < 4; ++c) acc[c] = std::min(acc[c], widen(s[c]));
  }
  // the least 12-bit sample alpha that counts for Minip (at least 1: alpha above 0)
  static uint32_t select(double t) {
    return std::max(1u, static_cast<uint32_t>(std::ceil(std::clamp(t, 0.0, 1.0) * 4095.0)));
  }
  static Acc identity(Composite c) { return Acc(c == Composite::Minip ? 65535 : 0); }
  // Iso: sel is at least 1 (select()); colour channel c / a to 16 bits, rounded (the
  // samples' colour never exceeds their alpha, so no cap is needed beyond the min)
  static bool iso_hit(const Vox& s, uint32_t sel) { return s.a >= sel; }
  static Acc iso_colour(const Vox& s) {
    Acc out;
    const uint32_t a = s.a;
    for (int c = 0; c < 3; ++c)
      out[c] = static_cast<uint16_t>(std::min(65535u, (s[c] * 65535u + a / 2) / a));
    out.a = 65535;
    return out;
  }
};

// One base-plane row's compositing over the pixels [b, e), all open: slice buffer rows
// a0, a1 (and b0, b1 of the next slice when supersampling), indexed by pixel. A pixel
// whose ray reaches the threshold is closed in the row's bit mask (close()) when ert. The scalar
// loop is the reference; the vector ones do the same operations in the same order on two pixels at
// once, so their images are the same bit for bit.
template <class Mode>
struct Span;

// Per band row, one bit per pixel, set once the pixel's ray has ended (early
// termination): word w holds pixels [64 w, 64 w + 64). Row pointers point at word 0; word
// -1 is all ones (pixels left of the row count as closed, as a clamped search made them)
// and the words past the row's width are zero (pixels right of it count as open).
inline void close(uint64_t* closed, int u) { closed[u >> 6] |= uint64_t{1} << (u & 63); }

// bits of pixels [p, p + 64), p >= -64
inline uint64_t bits_at(const uint64_t* c, int p) {
  const int w = p >> 6, o = p & 63;  // floor division, also for p < 0
  return o == 0 ? c[w] : (c[w] >> o) | (c[w + 1] << (64 - o));
}

// Calls f(from, to) for each maximal stretch [from, to) of [b, e) whose bits are set in
// mask(i), the bits of positions [i, i + 64): 64 positions a step, no branch per position.
template <class Mask, class F>
inline void for_each_stretch(int b, int e, Mask mask, F f) {
  int ps = b, pe = b;  // the pending stretch, joined across steps
  for (int i = b; i < e; i += 64) {
    uint64_t m = mask(i);
    if (e - i < 64) m &= (uint64_t{1} << (e - i)) - 1;
    while (m) {
      const int s0 = __builtin_ctzll(m);
      const uint64_t rest = ~(m >> s0);
      const int len = rest ? __builtin_ctzll(rest) : 64;
      const int from = i + s0, to = from + len;
      if (from == pe) {
        pe = to;
      } else {
        if (pe > ps) f(ps, pe);
        ps = from;
        pe = to;
      }
      m = s0 + len >= 64 ? 0 : m & (~uint64_t{0} << (s0 + len));
    }
  }
  if (pe > ps) f(ps, pe);
}

template <class Mode>
struct Span {
  typename Mode::Acc* acc;
  uint64_t* closed;                             // the row's closed-pixel bits (ClosedRows)
  const typename Mode::Vox *a0, *a1, *b0, *b1;  // b0, b1: null without a second slice
  typename Mode::W w;
  decltype(Mode::threshold(0.0)) thr;
  bool ert;
  decltype(Mode::select(0.0)) sel;  // the least sample alpha that counts (Minip), or hits (Iso)
  uint32_t* depth = nullptr;        // Iso: the row's depths, indexed by pixel
  uint32_t d = 0;                   // Iso: this sample plane's depth (iso_depth)
};

template <class Mode, Composite C = Composite::Over>
void composite_scalar(const Span<Mode>& sp, int b, int e) {
  for (int u = b; u < e; ++u) {
    typename Mode::Vox s = Mode::bilerp(sp.a0 + u, sp.a1 + u, sp.w);
    if (sp.b0) s = Mode::lerp_k(s, Mode::bilerp(sp.b0 + u, sp.b1 + u, sp.w), sp.w);
    if constexpr (C == Composite::Mip) {
      Mode::mip(sp.acc[u], s);
    } else if constexpr (C == Composite::Minip) {
      Mode::minip(sp.acc[u], s, sp.sel);
    } else if constexpr (C == Composite::Iso) {
      // only open pixels come here (Iso always closes): the ray's first hit
      if (Mode::iso_hit(s, sp.sel)) {
        sp.acc[u] = Mode::iso_colour(s);
        sp.depth[u] = sp.d;
        close(sp.closed, u);
      }
    } else {
      if (Mode::over(sp.acc[u], s, sp.thr) && sp.ert) close(sp.closed, u);
    }
  }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SEPIA_AVX2 1
// GCC vector extensions, compiled for AVX2 in the functions marked so (no FMA: a fused
// multiply-add rounds once, the scalar code twice, and the images would differ).
typedef float f32x8 __attribute__((vector_size(32)));
typedef int32_t i32x8 __attribute__((vector_size(32)));
typedef uint32_t u32x8 __attribute__((vector_size(32)));
typedef uint16_t u16x8 __attribute__((vector_size(16)));
typedef float f32x4 __attribute__((vector_size(16)));
typedef uint32_t u32x4 __attribute__((vector_size(16)));
typedef uint16_t u16x4 __attribute__((vector_size(8)));
#define SEPIA_TARGET_AVX2 __attribute__((target("avx2")))

// two RGBA float pixels (8 floats) from p, p + 1
SEPIA_TARGET_AVX2 inline f32x8 load2(const glm::vec4* p) {
  f32x8 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
// one RGBA float pixel, for a span's odd last pixel
SEPIA_TARGET_AVX2 inline f32x4 load1(const glm::vec4* p) {
  f32x4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SEPIA_TARGET_AVX2 inline f32x4 bilerp1(const glm::vec4* r0, const glm::vec4* r1,
                                       const FloatMode::W& w) {
  f32x4 s = load1(r0) * w.w00;
  s = s + load1(r0 + 1) * w.w10;
  s = s + load1(r1) * w.w01;
  s = s + load1(r1 + 1) * w.w11;
  return s;
}
SEPIA_TARGET_AVX2 inline f32x8 bilerp2(const glm::vec4* r0, const glm::vec4* r1, f32x8 w00,
                                       f32x8 w10, f32x8 w01, f32x8 w11) {
  f32x8 s = load2(r0) * w00;
  s = s + load2(r0 + 1) * w10;
  s = s + load2(r1) * w01;
  s = s + load2(r1 + 1) * w11;
  return s;
}

// Sets the closed bits of pixels u and u + 1 from bits 0 and 1 of `two` (either may be in
// the next word): two ORs, no branch.
inline void close2(uint64_t* closed, int u, uint64_t two) {
  closed[u >> 6] |= (two & 1u) << (u & 63);
  closed[(u + 1) >> 6] |= (two >> 1) << ((u + 1) & 63);
}

// The vector loops return where they stopped, and composite_span finishes the span in
// scalar code, inlined with them into render_band_avx2 (so VEX code too). The scalar tail
// must not be an SSE function called from an AVX2 one: GCC tail-called it without
// vzeroupper, and on Intel cores every SSE instruction after that (the tail, the rest of
// the band's loop) ran with dirty upper halves of the ymm registers, each with a false
// dependency on them: this made the vector path slower than the scalar one
// (bench/README.md, 2026-12-15).
template <bool Two>
SEPIA_TARGET_AVX2 int composite_float_avx2_part(const Span<FloatMode>& span, int b, int e) {
  // a local copy: the accumulator stores cannot alias it, so its pointers and flags stay
  // in registers (through the reference they were reloaded every step)
  const Span<FloatMode> sp = span;
  const f32x8 w00 = f32x8{} + sp.w.w00, w10 = f32x8{} + sp.w.w10, w01 = f32x8{} + sp.w.w01,
              w11 = f32x8{} + sp.w.w11, wk = f32x8{} + sp.w.wk, thr = f32x8{} + sp.thr;
  int u = b;
  for (; u + 2 <= e; u += 2) {
    f32x8 s = bilerp2(sp.a0 + u, sp.a1 + u, w00, w10, w01, w11);
    if (Two) s = s + (bilerp2(sp.b0 + u, sp.b1 + u, w00, w10, w01, w11) - s) * wk;
    f32x8 a = load2(sp.acc + u);
    const f32x8 aa = __builtin_shuffle(a, i32x8{3, 3, 3, 3, 7, 7, 7, 7});
    a = a + (1.0f - aa) * s;
    std::memcpy(static_cast<void*>(sp.acc + u), &a, sizeof a);
    if (sp.ert) {
      const int m = _mm256_movemask_ps(_mm256_cmp_ps(a, thr, _CMP_GE_OQ));
      close2(sp.closed, u, static_cast<uint64_t>(((m >> 3) & 1) | ((m >> 6) & 2)));
    }
  }
  if (u < e) {  // the odd last pixel, the same operations four lanes wide
    f32x4 s = bilerp1(sp.a0 + u, sp.a1 + u, sp.w);
    if (Two) s = s + (bilerp1(sp.b0 + u, sp.b1 + u, sp.w) - s) * sp.w.wk;
    f32x4 a = load1(sp.acc + u);
    a = a + (1.0f - a[3]) * s;
    std::memcpy(static_cast<void*>(sp.acc + u), &a, sizeof a);
    if (sp.ert && a[3] >= sp.thr) close(sp.closed, u);
    ++u;
  }
  return u;
}

#define SEPIA_TARGET_AVX512 __attribute__((target("avx512f,avx512bw,avx512dq,avx512vl")))

// four RGBA float pixels (16 floats) from p .. p + 3
SEPIA_TARGET_AVX512 inline __m512 load4(const glm::vec4* p) { return _mm512_loadu_ps(&p->x); }
SEPIA_TARGET_AVX512 inline __m512 bilerp4(const glm::vec4* r0, const glm::vec4* r1, __m512 w00,
                                          __m512 w10, __m512 w01, __m512 w11) {
  __m512 s = _mm512_mul_ps(load4(r0), w00);
  s = _mm512_add_ps(s, _mm512_mul_ps(load4(r0 + 1), w10));
  s = _mm512_add_ps(s, _mm512_mul_ps(load4(r1), w01));
  return _mm512_add_ps(s, _mm512_mul_ps(load4(r1 + 1), w11));
}

// Pixels [b, e) four at a time (one per 128-bit lane), the same operations in the same
// order as composite_float_avx2_part's two; returns where it stopped (fewer than four
// left). The closed bits of the four pixels: two ORs (the second word's when they cross
// one), no branch.
template <bool Two>
SEPIA_TARGET_AVX512 int composite_float_avx512_part(const Span<FloatMode>& span, int b, int e) {
  const Span<FloatMode> sp = span;
  const __m512 w00 = _mm512_set1_ps(sp.w.w00), w10 = _mm512_set1_ps(sp.w.w10),
               w01 = _mm512_set1_ps(sp.w.w01), w11 = _mm512_set1_ps(sp.w.w11),
               wk = _mm512_set1_ps(sp.w.wk), thr = _mm512_set1_ps(sp.thr),
               one = _mm512_set1_ps(1.0f);
  int u = b;
  for (; u + 4 <= e; u += 4) {
    __m512 s = bilerp4(sp.a0 + u, sp.a1 + u, w00, w10, w01, w11);
    if (Two)
      s = _mm512_add_ps(
          s, _mm512_mul_ps(_mm512_sub_ps(bilerp4(sp.b0 + u, sp.b1 + u, w00, w10, w01, w11), s), wk));
    __m512 a = _mm512_loadu_ps(&sp.acc[u].x);
    const __m512 aa = _mm512_permute_ps(a, _MM_SHUFFLE(3, 3, 3, 3));
    a = _mm512_add_ps(a, _mm512_mul_ps(_mm512_sub_ps(one, aa), s));
    _mm512_storeu_ps(&sp.acc[u].x, a);
    if (sp.ert) {
      const uint32_t m = _mm512_cmp_ps_mask(a, thr, _CMP_GE_OQ);  // alpha: bits 3, 7, 11, 15
      const uint64_t four = ((m >> 3) & 1u) | ((m >> 6) & 2u) | ((m >> 9) & 4u) | ((m >> 12) & 8u);
      const int o = u & 63;
      sp.closed[u >> 6] |= four << o;
      sp.closed[(u >> 6) + 1] |= (four >> 1) >> (63 - o);
    }
  }
  return u;
}

// two 12-bit (voxel) or 16-bit (accumulator) pixels, widened to 32 bits a channel
SEPIA_TARGET_AVX2 inline u32x8 load2(const glm::u16vec4* p) {
  u16x8 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, u32x8);
}
SEPIA_TARGET_AVX2 inline u32x4 load1(const glm::u16vec4* p) {
  u16x4 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, u32x4);
}
SEPIA_TARGET_AVX2 inline u32x4 bilerp1(const glm::u16vec4* r0, const glm::u16vec4* r1,
                                       const FixedMode::W& w) {
  return (w.w00 * load1(r0) + w.w10 * load1(r0 + 1) + w.w01 * load1(r1) + w.w11 * load1(r1 + 1) +
          32768u) >>
         16;
}
SEPIA_TARGET_AVX2 inline u32x8 bilerp2(const glm::u16vec4* r0, const glm::u16vec4* r1,
                                       const FixedMode::W& w) {
  return (w.w00 * load2(r0) + w.w10 * load2(r0 + 1) + w.w01 * load2(r1) + w.w11 * load2(r1 + 1) +
          32768u) >>
         16;
}

template <bool Two>
SEPIA_TARGET_AVX2 int composite_fixed_avx2_part(const Span<FixedMode>& span, int b, int e) {
  // a local copy: the accumulator stores cannot alias it, so its pointers and flags stay
  // in registers (through the reference they were reloaded every step)
  const Span<FixedMode> sp = span;
  const FixedMode::W& w = sp.w;
  int u = b;
  for (; u + 2 <= e; u += 2) {
    u32x8 s = bilerp2(sp.a0 + u, sp.a1 + u, w);
    if (Two) s = ((256u - w.wk) * s + w.wk * bilerp2(sp.b0 + u, sp.b1 + u, w) + 128u) >> 8;
    const u32x8 s16 = (s << 4) | (s >> 8);
    u32x8 a = load2(sp.acc + u);
    const u32x8 inv = 65535u - __builtin_shuffle(a, u32x8{3, 3, 3, 3, 7, 7, 7, 7});
    const u32x8 t = inv * s16 + 32768u;  // golden::mul_round(inv, s16, 16), add_sat
    a = a + ((t + (t >> 16)) >> 16);
    a = a > 65535u ? u32x8{} + 65535u : a;
    const u16x8 a16 = __builtin_convertvector(a, u16x8);
    std::memcpy(static_cast<void*>(sp.acc + u), &a16, sizeof a16);
    if (sp.ert) {
      const u32x8 ge = a >= sp.thr;  // all ones where the ray ends
      close2(sp.closed, u, (ge[3] & 1u) | (ge[7] & 2u));
    }
  }
  if (u < e) {  // the odd last pixel, the same operations four lanes wide
    u32x4 s = bilerp1(sp.a0 + u, sp.a1 + u, w);
    if (Two) s = ((256u - w.wk) * s + w.wk * bilerp1(sp.b0 + u, sp.b1 + u, w) + 128u) >> 8;
    const u32x4 s16 = (s << 4) | (s >> 8);
    u32x4 a = load1(sp.acc + u);
    const u32x4 t = (65535u - a[3]) * s16 + 32768u;
    a = a + ((t + (t >> 16)) >> 16);
    a = a > 65535u ? u32x4{} + 65535u : a;
    const u16x4 a16 = __builtin_convertvector(a, u16x4);
    std::memcpy(static_cast<void*>(sp.acc + u), &a16, sizeof a16);
    if (sp.ert && a[3] >= sp.thr) close(sp.closed, u);
    ++u;
  }
  return u;
}

#endif

// The voxels kPrefetchBytes past v, into L1, called once every 8 voxels (a cache line) by
// the shading loops. A band reads each slice's rows in one contiguous range (classify()
// stores the runs row by row, slice by slice), which the shading outran: on 256^3 with
// nothing to skip, a fifth of the vector shading's time went to the loads of the voxels.
// This replaced a prefetch of the next sample plane's rows into L2, made in one burst of
// a thousand prefetches (a 256^3 band's 67 KB) before each plane, which was slower on
// 256^3 and on brainsmall once the stream was prefetched (bench/README.md, 2026-12-22).
// A prefetch past the end of the voxels is harmless (a hint, never a fault).
constexpr int kPrefetchBytes = 1024;
inline void prefetch_ahead(const ClassifiedVoxel* v) {
#if defined(__SSE2__)
  _mm_prefetch(reinterpret_cast<const char*>(v) + kPrefetchBytes, _MM_HINT_T0);
#else
  (void)v;
#endif
}

// Shading of n voxels into dst: the scalar reference, and eight voxels at a time
// (shade_avx2: the table entries by scalar loads, the arithmetic of Mode::shade lane by
// lane in the same order, then transposed to RGBA pixels).
template <class Mode>
inline void shade_scalar(const ClassifiedVoxel* v, int n, typename Mode::Vox* dst,
                         const FrameTables& t) {
  for (int i = 0; i < n; ++i) {
    if ((i & 7) == 0) prefetch_ahead(v + i);
    dst[i] = Mode::shade(v[i], t.alpha[v[i].alpha], t.shade[shade_index(v[i].normal)]);
  }
}

#if defined(SEPIA_AVX2)
// min(c * sx + sy, 1) * a, as shaded_colour() and Mode::shade, eight lanes
SEPIA_TARGET_AVX2 inline __m256 shade8(__m256i c, __m256 sx, __m256 sy, __m256 a) {
  const __m256 f = _mm256_cvtepi32_ps(c);
  return _mm256_mul_ps(_mm256_min_ps(_mm256_add_ps(_mm256_mul_ps(f, sx), sy), _mm256_set1_ps(1.0f)),
                       a);
}

// std::lround(clamp(x, 0, 1) * 4095) exactly, as FixedMode::shade's q(): the product is
// >= 0, so truncate and add one where the fraction (exact in float) is at least one half
SEPIA_TARGET_AVX2 inline __m256i q12(__m256 x) {
  x = _mm256_mul_ps(_mm256_min_ps(_mm256_max_ps(x, _mm256_setzero_ps()), _mm256_set1_ps(1.0f)),
                    _mm256_set1_ps(4095.0f));
  const __m256i k = _mm256_cvttps_epi32(x);
  const __m256 f = _mm256_sub_ps(x, _mm256_cvtepi32_ps(k));
  const __m256i up = _mm256_castps_si256(_mm256_cmp_ps(f, _mm256_set1_ps(0.5f), _CMP_GE_OQ));
  return _mm256_sub_epi32(k, up);
}

// lanes l of 8 with base + l / per < count: all ones, else zero (masked loads and stores)
SEPIA_TARGET_AVX2 inline __m256i lanes_below(int count, int base, int per) {
  const __m256i l = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i q =
      _mm256_add_epi32(_mm256_set1_epi32(base), _mm256_srli_epi32(l, per == 4 ? 2 : 1));
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(count), q);
}

// The table entries of voxels v[0..8) (Tail: v[0..count), the other lanes read entry 0):
// corrected opacity a, and the shade table's (ambient + diffuse, specular) as sx, sy. By
// scalar loads: a gather of eight lanes took 3.6 ns on this CPU, eight loads and inserts
// 1.5 ns, and the three gathers were most of a 256^3 frame's shading (bench/README.md,
// 2026-12-22, 07:30 UTC). The same floats as the gathers loaded.
template <bool Tail>
SEPIA_TARGET_AVX2 inline void table_entries(const ClassifiedVoxel* v, int count,
                                            const FrameTables& t, __m256& a, __m256& sx,
                                            __m256& sy) {
  const float* alpha = t.alpha.data();
  const glm::vec2* shade = t.shade.data();
  int ai[8], ni[8];
  for (int q = 0; q < 8; ++q) {
    const bool in = !Tail || q < count;  // nothing past the run's voxels is read
    ai[q] = in ? v[q].alpha : 0;
    ni[q] = in ? shade_index(v[q].normal) : 0;
  }
  a = _mm256_setr_ps(alpha[ai[0]], alpha[ai[1]], alpha[ai[2]], alpha[ai[3]], alpha[ai[4]],
                     alpha[ai[5]], alpha[ai[6]], alpha[ai[7]]);
  // entries as 64-bit pairs: q0 holds voxels 0, 1 | 4, 5, q1 voxels 2, 3 | 6, 7, so that
  // the even and odd floats of each 128-bit lane are sx and sy in voxel order
  const auto pair = [&](int i, int j) {
    const __m128 lo = _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(shade + i)));
    return _mm_loadh_pi(lo, reinterpret_cast<const __m64*>(shade + j));
  };
  const __m256 q0 = _mm256_set_m128(pair(ni[4], ni[5]), pair(ni[0], ni[1]));
  const __m256 q1 = _mm256_set_m128(pair(ni[6], ni[7]), pair(ni[2], ni[3]));
  sx = _mm256_shuffle_ps(q0, q1, 0x88);
  sy = _mm256_shuffle_ps(q0, q1, 0xdd);
}

// Voxels v[0..8) into dst[0..8); Tail: only the first `count` (masked loads and stores:
// nothing past them is read or written, a run's voxels may end the array).
template <class Mode, bool Tail = false>
SEPIA_TARGET_AVX2 inline void shade8_block(const ClassifiedVoxel* v, typename Mode::Vox* dst,
                                           const FrameTables& t, int count = 8) {
  static_assert(sizeof(ClassifiedVoxel) == 8);
  const int i = 0;
  {
    // dwords: voxel q's (alpha | normal << 16) at 2q, (r | g << 8 | b << 16) at 2q + 1
    const auto* src = reinterpret_cast<const int*>(v);
    // (a masked load measured slow here: half the shading's time went to it)
    const bool whole = !Tail || v + 8 <= t.voxels_end;
    const __m256i x0 = whole ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i))
                             : _mm256_maskload_epi32(src, lanes_below(count, 0, 2));
    const __m256i x1 = whole ? _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + i + 4))
                             : _mm256_maskload_epi32(src + 8, lanes_below(count, 4, 2));
    const __m256i order = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256i y0 = _mm256_permutevar8x32_epi32(x0, order);  // lo 0-3 | hi 0-3
    const __m256i y1 = _mm256_permutevar8x32_epi32(x1, order);  // lo 4-7 | hi 4-7
    const __m256i hi = _mm256_permute2x128_si256(y0, y1, 0x31);
    const __m256i byte = _mm256_set1_epi32(0xff);
    __m256 a, sx, sy;
    table_entries<Tail>(v, count, t, a, sx, sy);
    const __m256 r = shade8(_mm256_and_si256(hi, byte), sx, sy, a);
    const __m256 g = shade8(_mm256_and_si256(_mm256_srli_epi32(hi, 8), byte), sx, sy, a);
    const __m256 b = shade8(_mm256_and_si256(_mm256_srli_epi32(hi, 16), byte), sx, sy, a);
    // transpose: p_q holds pixels q (low half) and q + 4 (high half)
    const __m256 t0 = _mm256_unpacklo_ps(r, g), t1 = _mm256_unpackhi_ps(r, g);
    const __m256 t2 = _mm256_unpacklo_ps(b, a), t3 = _mm256_unpackhi_ps(b, a);
    const __m256 p[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee),
                         _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xee)};
    if constexpr (std::is_same_v<Mode, FloatMode>) {
      float* d = &dst[i].x;
      const __m256 o[4] = {
          _mm256_permute2f128_ps(p[0], p[1], 0x20), _mm256_permute2f128_ps(p[2], p[3], 0x20),
          _mm256_permute2f128_ps(p[0], p[1], 0x31), _mm256_permute2f128_ps(p[2], p[3], 0x31)};
      for (int q = 0; q < 4; ++q)
        if (Tail)
          _mm256_maskstore_ps(d + 8 * q, lanes_below(count, 2 * q, 4), o[q]);
        else
          _mm256_storeu_ps(d + 8 * q, o[q]);
    } else {
      const __m256i A = _mm256_packus_epi32(q12(p[0]), q12(p[1]));  // pixels 0 1 | 4 5
      const __m256i B = _mm256_packus_epi32(q12(p[2]), q12(p[3]));  // pixels 2 3 | 6 7
      if (Tail) {  // pixels 0 1 2 3 | 4 5 6 7 in two masked stores
        int* d = reinterpret_cast<int*>(dst + i);
        const __m256i lo4 = _mm256_permute2x128_si256(A, B, 0x20);
        const __m256i hi4 = _mm256_permute2x128_si256(A, B, 0x31);
        _mm256_maskstore_epi32(d, lanes_below(count, 0, 2), lo4);
        _mm256_maskstore_epi32(d + 8, lanes_below(count, 4, 2), hi4);
      } else {
        auto* d = reinterpret_cast<__m128i*>(dst + i);
        _mm_storeu_si128(d, _mm256_castsi256_si128(A));
        _mm_storeu_si128(d + 1, _mm256_castsi256_si128(B));
        _mm_storeu_si128(d + 2, _mm256_extracti128_si256(A, 1));
        _mm_storeu_si128(d + 3, _mm256_extracti128_si256(B, 1));
      }
    }
  }
}

// Float mode shades runs of fewer voxels than this one at a time (FloatMode::shade, SSE: the
// scalar reference itself), not in a masked block of 8: brainsmall's calls shade 3.9 voxels
// on average, nine in ten of them at most 8. Against the block's three gathers this took
// 4% off a brainsmall frame's CPU time; against its scalar table loads (which replaced the
// gathers) 3% (bench/README.md, 2026-12-22).
constexpr int kBlockMinVoxels = 9;

// All n voxels in vector code, the last (n % 8) by masked loads and stores: short runs are
// common (brainsmall: a scalar tail took 5 times the vector part's time, and a copy to a
// padded block called memmove). Float mode's short runs: see kBlockMinVoxels.
template <class Mode>
SEPIA_TARGET_AVX2 void shade_avx2(const ClassifiedVoxel* v, int n, typename Mode::Vox* dst,
                                  const FrameTables& t) {
  if constexpr (std::is_same_v<Mode, FloatMode>) {
    if (n < kBlockMinVoxels) {
      shade_scalar<Mode>(v, n, dst, t);
      return;
    }
  }
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    prefetch_ahead(v + i);
    shade8_block<Mode>(v + i, dst + i, t);
  }
  if (i < n) shade8_block<Mode, true>(v + i, dst + i, t, n - i);
}
#endif

// Vec: the vector code (AVX2; 2: also AVX-512), called only from render_band_avx2 and
// render_band_avx512, where it is inlined; 0: the scalar reference.
template <class Mode, int Vec>
inline void shade_voxels(const ClassifiedVoxel* v, int n, typename Mode::Vox* dst,
                         const FrameTables& t) {
#if defined(SEPIA_AVX2)
  if constexpr (Vec) {
    shade_avx2<Mode>(v, n, dst, t);
    return;
  }
#endif
  shade_scalar<Mode>(v, n, dst, t);
}

// Pixels [b, e) of a span composited (Over in vector code where Vec, the rest and
// Mip, Minip and Iso by the scalar code). two: the span has a second slice (sp.b0).
template <class Mode, int Vec>
inline void composite_span(const Span<Mode>& sp, int b, int e, bool two, Composite comp) {
  if (comp == Composite::Mip) return composite_scalar<Mode, Composite::Mip>(sp, b, e);
  if (comp == Composite::Minip) return composite_scalar<Mode, Composite::Minip>(sp, b, e);
  if (comp == Composite::Iso) return composite_scalar<Mode, Composite::Iso>(sp, b, e);
#if defined(SEPIA_AVX2)
  if constexpr (Vec >= 2 && std::is_same_v<Mode, FloatMode>)
    b = two ? composite_float_avx512_part<true>(sp, b, e)
            : composite_float_avx512_part<false>(sp, b, e);
  if constexpr (Vec) {
    if constexpr (std::is_same_v<Mode, FloatMode>)
      b = two ? composite_float_avx2_part<true>(sp, b, e) : composite_float_avx2_part<false>(sp, b, e);
    else
      b = two ? composite_fixed_avx2_part<true>(sp, b, e) : composite_fixed_avx2_part<false>(sp, b, e);
  }
#else
  (void)two;
#endif
  if (b < e) composite_scalar<Mode>(sp, b, e);
}

struct Interval {
  int b, e;
};

struct Job {
  const ClassifiedAxis* ax;
  const FrameGeometry* g;
  const FrameTables* tab;
  glm::ivec3 lo, hi;  // ownership in (i, j, k), lo may be -1
  int s;
  bool ess;
  // the band loop's vector code, chosen once a render on the caller's thread (so that
  // SEPIA_SIMD is read, and a bad value throws, there): 0 scalar, 1 AVX2, 2 AVX-512
  int vec;
  double threshold;  // early termination (>= 1: off, as for Mip and Minip; Iso: 0, on)
  Composite comp;
  double minip_threshold;
  double iso_threshold;
  uint32_t* depth;  // Iso: the base plane's depths (W x H), else null
};

template <class Mode>
struct BandScratch {
  std::vector<typename Mode::Vox> buf[2];
  std::vector<uint64_t> closed;  // per band row: closed_words(W) words (Span::closed)
  // per buffer row, the voxels [b, e) along i that this sample plane shaded (b >= e: none)
  std::vector<Interval> shaded[2];
  // Per buffer row (all rows of buf[q]), the voxels [b, e) that may be non-zero: the
  // buffer is zero outside them, and inside them but for the stretches shaded last. A row
  // is cleaned when it is next shaded (shade_rows zeroes only what the new stretches do
  // not overwrite), not after every sample plane: on a volume with nothing to skip the
  // clearing after each plane was a memset of every shaded voxel (16 bytes each, 270 MB
  // a 256^3 frame).
  std::vector<Interval> dirty[2];
  int stride = 0;  // the row stride (W2) the buffers and dirty[] are laid out in
  std::vector<uint64_t> hidden2;  // closed_words(W): shade_rows' per-row scratch (word -1 first)
  // per band row, the pixels [b, e) that some sample plane composited: the band's output
  // row is the identity outside them
  std::vector<Interval> touched;
};

// words per band row of the closed-pixel bits: one before, two after the row's width
inline size_t closed_words(int W) { return static_cast<size_t>(W + 63) / 64 + 3; }

// Shades the voxels of buffer rows [0, rows) (voxel rows j_first + r of slice k) that
// some still-open pixel of this band will read: voxel (i, j) feeds pixels
// u in {i - di - 1, i - di} of rows v in {j - dj - 1, j - dj}. Opaque pixels are read
// from the band's closed-pixel bits, 64 at a time, so voxels hidden behind terminated rays
// are never shaded (VolPack gets the same effect from its run-length-encoded opaque-pixel
// lists).
template <class Mode, int Vec>
void shade_rows(const Job& job, int k, int j_first, int rows, int i_lo, int i_hi, int W2, int di,
                int dj, int v0, int v1, uint64_t* closed_rows, int W,
                std::vector<typename Mode::Vox>& buf, Interval* shaded, uint64_t& voxels_shaded,
                uint64_t* hidden2, Interval* dirty) {
  const ClassifiedAxis& ax = *job.ax;
  const FrameTables& t = *job.tab;
  const bool ert = job.threshold < 1.0;
  // Shades row r's stretches into dst, each after zero_to(from, to), which cleans the row's
  // dirty voxels before it.
  const auto shade_row = [&](int r, typename Mode::Vox* dst, const auto& zero_to) {
    const int j = j_first + r;
    if (j < 0 || j >= ax.n.y) return;
    // the (up to) two pixel rows this voxel row feeds, as closed-pixel bits (one row twice
    // if it feeds only one)
    const uint64_t* rows_fed[2] = {nullptr, nullptr};
    int nl = 0;
    for (int v = j - dj - 1; v <= j - dj; ++v)
      if (v >= v0 && v < v1)
        rows_fed[nl++] = closed_rows + static_cast<size_t>(v - v0) * closed_words(W) + 1;
    if (nl == 0) return;
    if (nl == 1) rows_fed[1] = rows_fed[0];
    const uint64_t *c0 = rows_fed[0], *c1 = rows_fed[1];
    const size_t rowi = static_cast<size_t>(j) + static_cast<size_t>(ax.n.y) * k;
    const uint32_t q0 = ax.row_first_run[rowi], q1 = ax.row_first_run[rowi + 1];
    if (q0 == q1) return;
    // Pixel p is "hidden" when closed in both rows fed; voxel i is needed unless pixels
    // i - di - 1 and i - di are both hidden. hidden2 bit p: p and p + 1 hidden, made once a
    // row over the words its runs' voxels read (bits_at(hidden2, p) reads words p >> 6 and
    // the next, for p from the first voxel's i - di - 1 >= -1 to the last one's <= W - 1),
    // so that a run's test is one bits_at, not four.
    if (ert) {
      const int rb = std::max<int>(ax.runs[q0].begin, i_lo);
      const int re = std::min<int>(ax.runs[q1 - 1].end, i_hi + 1);
      if (rb < re) {
        const int w_lo = (rb - di - 1) >> 6, w_hi = ((re - di - 2) >> 6) + 1;
        for (int w = w_lo; w <= w_hi; ++w) {
          const uint64_t n0 = c0[w] & c1[w], n1 = c0[w + 1] & c1[w + 1];
          hidden2[w] = n0 & ((n0 >> 1) | (n1 << 63));
        }
      }
    }
    // voxels [i, i + 64) that feed an open pixel
    const auto needed = [&](int i) { return ~bits_at(hidden2, i - di - 1); };
    const ClassifiedVoxel* row_voxels = ax.packed.data() + ax.row_first_voxel[rowi];
    auto fill = [&](const VoxelRun& run) {
      // a run's voxels follow those of the row's runs before it
      const ClassifiedVoxel* run_voxels = row_voxels;
      row_voxels += run.end - run.begin;
      int b = std::max<int>(run.begin, i_lo);
      int e = run.end;
      e = std::min(e, i_hi + 1);
      if (b >= e) return;
      int first = e, last = b;
      auto shade_span = [&](int from, int to) {  // voxels [from, to) of this run
        zero_to(from, to);
        shade_voxels<Mode, Vec>(run_voxels + (from - run.begin), to - from, dst + from, t);
        first = std::min(first, from);
        last = to;
        voxels_shaded += static_cast<uint64_t>(to - from);
      };
      if (!ert)
        shade_span(b, e);
      else
        for_each_stretch(b, e, needed, shade_span);
      if (first < last) {
        shaded[r].b = std::min(shaded[r].b, first);
        shaded[r].e = last;  // runs come in ascending order
      }
    };
    for (uint32_t q = q0; q < q1; ++q) fill(ax.runs[q]);
  };
  for (int r = 0; r < rows; ++r) {
    typename Mode::Vox* dst = buf.data() + static_cast<size_t>(r) * W2 + 1;
    Interval& d = dirty[r];
    int z = d.b;  // zeroes the dirty voxels [z, to), and moves z past `next`
    const auto zero_to = [&](int to, int next) {
      to = std::min(to, d.e);
      if (z < to)
        std::memset(static_cast<void*>(dst + z), 0, sizeof(typename Mode::Vox) * (to - z));
      z = std::max(z, next);
    };
    shade_row(r, dst, zero_to);
    zero_to(d.e, d.e);  // the dirty voxels after the row's last stretch
    d = shaded[r].b < shaded[r].e ? shaded[r] : Interval{0, 0};
  }
}

template <class Mode, int Vec>
void render_band(const Job& job, int v0, int v1, typename Mode::Acc* out, int W,
                 BandScratch<Mode>& sc, RenderCounters& counts) {
  using Vox = typename Mode::Vox;
  const ClassifiedAxis& ax = *job.ax;
  const FrameGeometry& g = *job.g;
  const int ni = ax.n.x, nk = ax.n.z;
  const int W2 = ni + 2;
  const int band = v1 - v0;
  // The slice buffers are zero outside their rows' dirty voxels (BandScratch::dirty), so
  // they are zeroed only when made or laid out anew (another row stride: another principal
  // axis); the second only for supersampling.
  const size_t buf_rows = static_cast<size_t>(band + 1);
  if (sc.stride != W2) {
    for (int q = 0; q < 2; ++q) {
      std::fill(sc.buf[q].begin(), sc.buf[q].end(), Vox(0));
      sc.dirty[q].assign(sc.dirty[q].size(), Interval{0, 0});
    }
    sc.stride = W2;
  }
  for (int q = 0; q < (job.s > 1 ? 2 : 1); ++q)
    if (sc.buf[q].size() < buf_rows * W2 || sc.dirty[q].size() < buf_rows) {
      sc.buf[q].assign(buf_rows * W2, Vox(0));
      sc.dirty[q].assign(buf_rows, Interval{0, 0});
    }
  const size_t cw = closed_words(W);
  sc.closed.assign(static_cast<size_t>(band) * cw, 0);
  sc.hidden2.resize(cw);
  for (int r = 0; r < band; ++r) sc.closed[static_cast<size_t>(r) * cw] = ~uint64_t{0};
  sc.touched.assign(static_cast<size_t>(band), Interval{W, 0});
  const auto thr = Mode::threshold(job.threshold);
  const bool iso = job.comp == Composite::Iso;
  const auto sel = Mode::select(iso ? job.iso_threshold : job.minip_threshold);
  const bool ert = job.threshold < 1.0;
  uint64_t samples = 0;  // a local, so the compositing loop keeps it in a register
  const int m_lo = job.lo.z * job.s, m_hi = job.hi.z * job.s;  // planes [m_lo, m_hi)
  const int count = m_hi - m_lo;
  for (int step = 0; step < count; ++step) {
    const int m = g.k_increasing ? m_lo + step : m_hi - 1 - step;
    const int k0 = floor_div(m, job.s);
    const int rem = m - k0 * job.s;
    const bool two = rem != 0 && k0 + 1 < nk;
    const bool have0 = k0 >= 0 && k0 < nk;
    if (!have0 && !two) continue;
    const double kk = static_cast<double>(m) / job.s;
    const double off_i = g.shear_i * kk + g.trans_i;
    const double off_j = g.shear_j * kk + g.trans_j;
    const int di = static_cast<int>(std::floor(-off_i));
    const int dj = static_cast<int>(std::floor(-off_j));
    const double fu = -off_i - di, fv = -off_j - dj;
    const int uA = std::max(0, job.lo.x - di), uB = std::min(W, job.hi.x - di);
    const int vA = std::max(v0, job.lo.y - dj), vB = std::min(v1, job.hi.y - dj);
    if (uA >= uB || vA >= vB) continue;
    const typename Mode::W w = Mode::weights(fu, fv, static_cast<double>(rem) / job.s);
    const int rows = vB - vA + 1;
    const int j_first = vA + dj;
    const int i_lo = std::max(0, uA + di), i_hi = std::min(ni - 1, uB + di);
    // shade slices into buffers
    int slices[2] = {have0 ? k0 : -1, two ? k0 + 1 : -1};
    bool any = false;
    for (int q = 0; q < 2; ++q) {
      if (slices[q] < 0) {
        // a slice outside the volume (the zero border) reads buffer 0 as it is: cleaned
        if (q == 0)
          for (int r = 0; r < rows; ++r) {
            Interval& d = sc.dirty[0][static_cast<size_t>(r)];
            if (d.b < d.e)
              std::memset(
                  static_cast<void*>(sc.buf[0].data() + static_cast<size_t>(r) * W2 + 1 + d.b), 0,
                  sizeof(Vox) * static_cast<size_t>(d.e - d.b));
            d = Interval{0, 0};
          }
        continue;
      }
      sc.shaded[q].assign(static_cast<size_t>(rows), Interval{std::numeric_limits<int>::max(), 0});
      shade_rows<Mode, Vec>(job, slices[q], j_first, rows, i_lo, i_hi, W2, di, dj, vA, vB,
                       sc.closed.data() + static_cast<size_t>(vA - v0) * cw, W, sc.buf[q],
                       sc.shaded[q].data(), counts.voxels_shaded, sc.hidden2.data() + 1,
                       sc.dirty[q].data());
      for (const Interval& x : sc.shaded[q]) any |= x.b < x.e;
    }
    if (!any) continue;
    for (int v = vA; v < vB; ++v) {
      const int r = v - vA;  // buffer rows r and r + 1
      // The pixels [ub, ue) that read any shaded voxel: voxel i feeds pixels i - di - 1 and
      // i - di. Pixels between the shaded runs in there read zeros, which leave the ray as
      // it is: compositing them costs less than keeping a list of runs to merge.
      int ub = uA, ue = uB;
      if (job.ess) {
        int b = std::numeric_limits<int>::max(), e = std::numeric_limits<int>::min();
        for (int q = 0; q < 2; ++q) {
          if (slices[q] < 0) continue;
          for (int dr = 0; dr < 2; ++dr) {
            const Interval& x = sc.shaded[q][static_cast<size_t>(r + dr)];
            if (x.b >= x.e) continue;
            b = std::min(b, x.b);
            e = std::max(e, x.e);
          }
        }
        if (b >= e) continue;  // no shaded run in rows r, r + 1 (b, e still the sentinels)
        ub = std::max(uA, b - 1 - di);
        ue = std::min(uB, e - di);
        if (ub >= ue) continue;
      }
      Interval& touched = sc.touched[static_cast<size_t>(v - v0)];
      touched = {std::min(touched.b, ub), std::max(touched.e, ue)};
      uint64_t* closed = sc.closed.data() + static_cast<size_t>(v - v0) * cw + 1;
      typename Mode::Acc* orow = out + static_cast<size_t>(v) * W;
      const Vox* a0 = sc.buf[0].data() + static_cast<size_t>(r) * W2 + 1 + di;  // index by u
      const Vox* a1 = a0 + W2;
      const Vox* b0 = two ? sc.buf[1].data() + static_cast<size_t>(r) * W2 + 1 + di : nullptr;
      const Vox* b1 = two ? b0 + W2 : nullptr;
      const Span<Mode> sp{orow,
                          closed,
                          a0,
                          a1,
                          b0,
                          b1,
                          w,
                          thr,
                          ert,
                          sel,
                          iso ? job.depth + static_cast<size_t>(v) * W : nullptr,
                          iso ? iso_depth(g, job.s, m) : 0u};
      if (!ert) {
        composite_span<Mode, Vec>(sp, ub, ue, two, job.comp);
        samples += static_cast<uint64_t>(ue - ub);
        continue;
      }
      // stretches of open pixels, each composited in one call (a ray that ends in one is
      // closed for the next sample plane)
      for_each_stretch(
          ub, ue, [&](int u) { return ~bits_at(closed, u); },
          [&](int from, int to) {
            composite_span<Mode, Vec>(sp, from, to, two, job.comp);
            samples += static_cast<uint64_t>(to - from);
          });
    }
  }
  counts.samples += samples;
}

#if defined(SEPIA_AVX2)
// The band loop compiled for AVX2 with every call in it inlined (flatten): the vector
// shading and compositing, called once a stretch (7 500 and 7 300 times a brainsmall
// frame, on 3.9 voxels and 4.8 pixels on average), were calls through pointers to
// functions that reloaded the frame's constants each time. No scalar (SSE) code runs in
// it with the ymm registers' upper halves dirty: see composite_float_avx2_part.
template <class Mode>
__attribute__((target("avx2"), flatten)) void render_band_avx2(const Job& job, int v0, int v1,
                                                               typename Mode::Acc* out, int W,
                                                               BandScratch<Mode>& sc,
                                                               RenderCounters& counts) {
  render_band<Mode, 1>(job, v0, v1, out, W, sc, counts);
}

// The same with the float compositing four pixels a step in AVX-512 (its last pixels two
// a step and one, as in render_band_avx2). The whole file is compiled with
// -ffp-contract=off: in here GCC would otherwise contract the inlined float code's
// a * b + c into AVX-512F's fused multiply-adds, which round once where the scalar code
// rounds twice.
template <class Mode>
__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl"), flatten)) void render_band_avx512(
    const Job& job, int v0, int v1, typename Mode::Acc* out, int W, BandScratch<Mode>& sc,
    RenderCounters& counts) {
  render_band<Mode, 2>(job, v0, v1, out, W, sc, counts);
}
#endif

// The RowSpans of a band's output rows [v0, v1), for the warp. Only the pixels some plane
// composited (touched, per band row) are searched when the rest is the identity and that
// is all zero bits: the margins need no reading, where the warp would read them again on
// one thread (12% of a brainsmall frame's L2 misses, when they were found there).
void band_spans(const glm::vec4* out, int W, int v0, int v1, const std::vector<Interval>& touched,
                bool zero_identity, RowSpans& spans) {
  for (int v = v0; v < v1; ++v) {
    const glm::vec4* row = out + static_cast<size_t>(v) * W;
    int& lo = spans.lo[static_cast<size_t>(v)];
    int& hi = spans.hi[static_cast<size_t>(v)];
    const Interval t = touched[static_cast<size_t>(v - v0)];
    if (!zero_identity) {
      nonzero_span(row, W, lo, hi);
    } else if (t.b >= t.e) {
      lo = W, hi = -1;
    } else {
      nonzero_span(row + t.b, t.e - t.b, lo, hi);
      if (lo > hi)
        lo = W, hi = -1;
      else
        lo += t.b, hi += t.b;
    }
  }
}

// The base plane's accumulators, left unset when made: each band sets its own rows to the
// identity before compositing them (render_impl), so the fill is shared by the threads.
template <class Mode>
using Accumulators = std::vector<typename Mode::Acc, DefaultInitAllocator<typename Mode::Acc>>;

template <class Mode>
Accumulators<Mode> render_impl(const ClassifiedVolume& cv, const FrameGeometry& g,
                               const VoxelBox& box, const ShadingParams& shading,
                               const ShearWarpOptions& opt, std::vector<uint32_t>* depth,
                               RowSpans* spans = nullptr) {
  if (cv.dims != g.dims) throw std::invalid_argument("render_sbp: geometry is for another volume");
  if (opt.supersample < 1 || opt.supersample > 8)
    throw std::invalid_argument("render_sbp: supersample must be 1..8");
  if (!(opt.minip_threshold >= 0.0 && opt.minip_threshold <= 1.0))
    throw std::invalid_argument("render_sbp: minip_threshold must be 0..1");
  const bool iso = opt.composite == Composite::Iso;
  // above 0: skipped (transparent) samples must not be hits
  if (iso && !(opt.iso_threshold > 0.0 && opt.iso_threshold <= 1.0))
    throw std::invalid_argument("render_sbp: iso_threshold must be in (0, 1]");
  if (iso &&
      static_cast<uint64_t>(g.dims[g.axis] + 1) * static_cast<uint64_t>(opt.supersample) > kIsoFar)
    throw std::invalid_argument("render_sbp: too many sample planes for a 24-bit depth");
  const int W = g.sbp_width, H = g.sbp_height;
  const typename Mode::Acc identity = Mode::identity(opt.composite);
  Accumulators<Mode> out(static_cast<size_t>(W) * H);
  std::vector<uint32_t> own_depth;
  if (iso) {
    if (!depth) depth = &own_depth;
    depth->assign(out.size(), kIsoFar);
  }
  if (glm::any(glm::lessThan(box.lo, glm::ivec3(0))) || glm::any(glm::greaterThan(box.hi, g.dims)))
    throw std::invalid_argument("render_sbp: box outside the volume");
  if (glm::any(glm::lessThanEqual(box.hi, box.lo))) {
    std::fill(out.begin(), out.end(), identity);
    return out;
  }
  const bool over = opt.composite == Composite::Over;
  // per calling thread (renders may run concurrently), read by the band workers
  static thread_local FrameTables tab;
  prepare_tables(tab, g, shading, opt.supersample, over);
  tab.voxels_end = cv.axes[g.axis].packed.data() + cv.axes[g.axis].packed.size();
  Job job;
  job.ax = &cv.axes[g.axis];
  job.g = &g;
  job.tab = &tab;
  for (int t = 0; t < 3; ++t) {
    const int a = g.perm[t];
    job.lo[t] = box.lo[a] == 0 ? -1 : box.lo[a];
    job.hi[t] = box.hi[a];
  }
  job.s = opt.supersample;
  job.ess = opt.empty_space_skipping;
  job.vec = 0;
#if defined(SEPIA_AVX2)
  if (opt.simd) job.vec = std::is_same_v<Mode, FloatMode> && cpu_has_avx512() ? 2 : cpu_has_avx2();
#endif
  // every sample counts for an extremum; an iso ray ends at its hit
  job.threshold = over ? opt.early_termination : iso ? 0.0 : 1.0;
  job.comp = opt.composite;
  job.minip_threshold = opt.minip_threshold;
  job.iso_threshold = opt.iso_threshold;
  job.depth = iso ? depth->data() : nullptr;
  const int threads = resolve_threads(opt.threads);
  const int band_h = std::max(4, std::min(32, H / (4 * threads) + 1));
  const int bands = (H + band_h - 1) / band_h;
  // Each thread keeps its scratch from frame to frame: allocating it afresh costs page
  // faults every frame (worker threads' malloc arenas give memory back eagerly). The slice
  // buffers are all zero between renders, as between sample planes.
  std::atomic<uint64_t> samples{0}, voxels_shaded{0};
  const bool zero_identity = opt.composite != Composite::Minip;
  if (spans) {
    spans->lo.resize(static_cast<size_t>(H));
    spans->hi.resize(static_cast<size_t>(H));
  }
  std::atomic<int> parts_done{0};
  FrameTables* const tables = &tab;  // the caller's: in the workers, tab names their own
  const auto table_part = [&](int part) {
    make_table_part(*tables, part);
    parts_done.fetch_add(1, std::memory_order_release);
  };
  const auto wait_for_tables = [&] {
    // a part takes some 10 us; one whose thread lost its core may take a time slice, so
    // the wait yields the core after a while rather than spin through it
    while (!spin_until([&] { return parts_done.load(std::memory_order_acquire) == kTableParts; },
                       1000)) {
    }
  };
  const auto band_of = [&](const Job& job, int b) {
    static thread_local BandScratch<Mode> sc;
    RenderCounters counts;
    const int v0 = b * band_h, v1 = std::min(H, (b + 1) * band_h);
    std::fill(out.data() + static_cast<size_t>(v0) * W, out.data() + static_cast<size_t>(v1) * W,
              identity);
#if defined(SEPIA_AVX2)
    if (job.vec == 2)
      render_band_avx512<Mode>(job, v0, v1, out.data(), W, sc, counts);
    else if (job.vec == 1)
      render_band_avx2<Mode>(job, v0, v1, out.data(), W, sc, counts);
    else
#endif
      render_band<Mode, 0>(job, v0, v1, out.data(), W, sc, counts);
    if constexpr (std::is_same_v<typename Mode::Acc, glm::vec4>)
      if (spans) band_spans(out.data(), W, v0, v1, sc.touched, zero_identity, *spans);
    samples += counts.samples;
    voxels_shaded += counts.voxels_shaded;
  };
  if (threads == 2 && bands >= 2) {
    // Two threads, each with its half of the base plane's rows (run_halves): the caller
    // the top half, the other thread (a pool's worker 1, the same thread every frame) the
    // bottom half, so that a band's rows, written every frame, stay in the cache of the
    // core that wrote them the frame before, and the warp (warp2d.cpp) gives each thread
    // the output rows that read its rows. With bands handed to whichever thread was free,
    // every band's rows moved between the two cores, which on the machine of
    // bench/README.md, when its two vCPUs lay far apart, cost as much again as reading
    // one's own. For the same reason each thread builds the whole of the frame's tables
    // for itself (the caller in tab, the other thread in its own), though that is twice
    // the work: the bands read the 144 KB at random, and with the parts shared half of the
    // reads crossed to the other core. With the vCPUs far apart (a 300 to 430 ns round
    // trip) that took the SBP render from 455-464 us to 367-370 us (bench/README.md,
    // 2026-12-22 12:00).
    static thread_local FrameTables own_tab;
    static thread_local Job own_job;
    static thread_local const Job* thread_job = nullptr;
    const std::thread::id caller = std::this_thread::get_id();
    run_halves(
        bands, opt.pool, [&](int b) { band_of(*thread_job, b); },
        [&] {
          if (std::this_thread::get_id() == caller) {
            for (int p = 0; p < kTableParts; ++p) make_table_part(tab, p);
            thread_job = &job;
            return;
          }
          prepare_tables(own_tab, g, shading, opt.supersample, over);
          own_tab.voxels_end = tab.voxels_end;
          for (int p = 0; p < kTableParts; ++p) make_table_part(own_tab, p);
          own_job = job;
          own_job.tab = &own_tab;
          thread_job = &own_job;
        });
  } else {
    // The first kTableParts tasks build the frame's tables, the bands wait for them: tasks
    // are handed out in order, so every part is under way before the first band starts (no
    // second hand-off to the threads a frame).
    parallel_tasks(kTableParts + bands, threads, opt.pool, [&](int task) {
      if (task < kTableParts) return table_part(task);
      wait_for_tables();
      band_of(job, task - kTableParts);
    });
  }
  if (opt.counters) {
    opt.counters->samples += samples;
    opt.counters->voxels_shaded += voxels_shaded;
  }
  return out;
}

}  // namespace

const char* to_string(Composite c) {
  switch (c) {
    case Composite::Over:
      return "over";
    case Composite::Mip:
      return "mip";
    case Composite::Minip:
      return "minip";
    case Composite::Iso:
      return "iso";
  }
  return "?";
}

Composite parse_composite(const std::string& name) {
  for (Composite c : {Composite::Over, Composite::Mip, Composite::Minip, Composite::Iso})
    if (name == to_string(c)) return c;
  throw std::invalid_argument("unknown compositing mode '" + name +
                              "' (valid: over, mip, minip, iso)");
}

uint32_t iso_depth(const FrameGeometry& g, int supersample, int m) {
  const int nk = g.dims[g.axis];
  return static_cast<uint32_t>(g.k_increasing ? m + supersample : nk * supersample - 1 - m);
}

bool render_simd_available() {
#if defined(SEPIA_AVX2)
  return cpu_has_avx2();
#else
  return false;
#endif
}

ImageRgbaF render_sbp_float(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                            const ShadingParams& shading, const ShearWarpOptions& opt,
                            std::vector<uint32_t>* depth, RowSpans* spans) {
  ImageRgbaF img;
  img.width = g.sbp_width;
  img.height = g.sbp_height;
  if (spans) spans->lo.clear();
  img.px = render_impl<FloatMode>(cv, g, box, shading, opt, depth, spans);
  // a render that ran no bands (nothing of the box in view) left them to be found here
  if (spans && spans->lo.size() != static_cast<size_t>(img.height)) row_spans(img, *spans);
  return img;
}

ImageRgba8 render_sbp(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                      const ShadingParams& shading, const ShearWarpOptions& opt,
                      std::vector<uint32_t>* z) {  // z: Iso's depths
  if (opt.mode == RenderMode::Float) return to_rgba8(render_sbp_float(cv, g, box, shading, opt, z));
  const auto acc = render_impl<FixedMode>(cv, g, box, shading, opt, z);
  ImageRgba8 img(g.sbp_width, g.sbp_height);
  static_assert(sizeof(acc[0]) == 8);
  const uint16_t* a16 = &acc[0][0];
  if (!opt.simd) {  // the reference: round(x * 255 / 65535) by division
    for (size_t i = 0; i < acc.size(); ++i) {
      auto q = [&](int c) {
        return (static_cast<uint32_t>(a16[4 * i + c]) * 255u + 32767u) / 65535u;
      };
      const uint32_t a = q(3);
      img.px[i] = pack_rgba8(std::min(a, q(0)), std::min(a, q(1)), std::min(a, q(2)), a);
    }
    return img;
  }
  // y / 65535 = (y + (y >> 16)) >> 16 exactly for every y = x * 255 + 32767 of a 16-bit
  // x (checked for all 65536; y >> 16 alone is off by one for 128 of them; the [simd] test
  // compares both), no division, so that the loop vectorizes
  for (size_t i = 0; i < acc.size(); ++i) {
    auto q = [&](int c) {
      const uint32_t y = static_cast<uint32_t>(a16[4 * i + c]) * 255u + 32767u;
      return (y + (y >> 16)) >> 16;
    };
    const uint32_t a = q(3);
    img.px[i] = pack_rgba8(std::min(a, q(0)), std::min(a, q(1)), std::min(a, q(2)), a);
  }
  return img;
}

}  // namespace sepia
