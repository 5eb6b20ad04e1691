#include "shear_warp_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_precision.hpp>
#include <limits>
#include <stdexcept>

#include "golden_blend.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sepia {
namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

struct FrameTables {
  std::vector<float> alpha;      // 4096: corrected opacity of a 12-bit opacity
  std::vector<glm::vec2> shade;  // kNormalCodes + 1 (last: no normal)
};

FrameTables make_tables(const FrameGeometry& g, const ShadingParams& sp, int supersample) {
  FrameTables t;
  // Both tables are rebuilt every frame (VolPack's vpShadeTable does the same), so they are
  // built in float, in loops over the entries that the compiler vectorizes.
  t.alpha.resize(4096);
  const float len = static_cast<float>(g.slice_distance / supersample);
  static const std::vector<float> log1m = [] {  // ln(1 - a / 4095), constant
    std::vector<float> l(4096);
    for (int a = 0; a < 4096; ++a)
      l[a] = a == 4095 ? -std::numeric_limits<float>::infinity()
                       : static_cast<float>(std::log1p(-a / 4095.0));
    return l;
  }();
  for (int a = 0; a < 4096; ++a) {
    // 1 - e^x, with a series where e^x's rounding would swamp a small opacity
    const float x = len * log1m[a];
    t.alpha[a] = x > -1.0f / 64.0f ? -x * (1.0f + x * (0.5f + x * (1.0f / 6.0f + x * (1.0f / 24.0f))))
                                   : 1.0f - std::exp(x);
  }
  t.alpha[0] = 0.0f;  // not -0: the transparent voxels that runs bridge shade to +0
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
  t.shade.resize(kNormalCodes + 1);
  if (!sp.enabled) {
    std::fill(t.shade.begin(), t.shade.end(), glm::vec2(1.0f / 255.0f, 0.0f));
    return t;
  }
  std::vector<float> diff(kNormalCodes, 0.0f), spec(kNormalCodes, 0.0f), x(kNormalCodes),
      r(kNormalCodes);
  const glm::dmat3 eye_to_world = glm::transpose(g.world_to_eye);
  const bool whole = whole_exponent(sp.shininess);
  const float shin = static_cast<float>(sp.shininess);
  for (const auto& l : sp.lights) {
    const double ll = glm::length(l.direction_eye);
    if (!(ll > 0.0)) continue;
    const glm::dvec3 ld = l.direction_eye / ll;
    const glm::vec3 lw(eye_to_world * ld);
    const glm::vec3 hw(eye_to_world * half_vector(ld));
    const float li = static_cast<float>(l.intensity);
    const float *nx = normals.x.data(), *ny = normals.y.data(), *nz = normals.z.data();
    for (int c = 0; c < kNormalCodes; ++c) {
      diff[c] += std::abs(nx[c] * lw.x + ny[c] * lw.y + nz[c] * lw.z) * li;
      x[c] = std::abs(nx[c] * hw.x + ny[c] * hw.y + nz[c] * hw.z);
      r[c] = 1.0f;
    }
    if (whole) {
      for (unsigned e = static_cast<unsigned>(sp.shininess); e; e >>= 1) {
        if (e & 1u)
          for (int c = 0; c < kNormalCodes; ++c) r[c] *= x[c];
        for (int c = 0; c < kNormalCodes; ++c) x[c] *= x[c];
      }
    } else {
      for (int c = 0; c < kNormalCodes; ++c) r[c] = std::pow(x[c], shin);
    }
    for (int c = 0; c < kNormalCodes; ++c) spec[c] += r[c] * li;
  }
  const float ka = static_cast<float>(sp.ambient), kd = static_cast<float>(sp.diffuse),
              ks = static_cast<float>(sp.specular);
  for (int c = 0; c < kNormalCodes; ++c)
    t.shade[c] = glm::vec2((ka + kd * diff[c]) / 255.0f, ks * spec[c]);
  // no normal (vanishing gradient): ambient only
  t.shade[kNormalCodes] = glm::vec2(static_cast<float>(sp.ambient / 255.0), 0.0f);
  return t;
}

inline int shade_index(uint16_t code) { return code == kNoNormal ? kNormalCodes : code; }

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
    const __m128i c32 =
        _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(static_cast<int>(rgbx)), zero), zero);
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
  static float threshold(double t) { return static_cast<float>(t); }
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
      acc[c] = static_cast<uint16_t>(
          golden::add_sat(acc[c], golden::mul_round(inv, s16, 16), 16));
    }
    return acc.a >= threshold;
  }
  static uint32_t threshold(double t) {
    return t >= 1.0 ? 65536u : static_cast<uint32_t>(std::lround(std::max(0.0, t) * 65535.0));
  }
};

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
  double threshold;
};

template <class Mode>
struct BandScratch {
  std::vector<typename Mode::Vox> buf[2];
  std::vector<int> next;  // per band row: W + 1 entries
  // per buffer row, the voxels [b, e) along i that this sample plane shaded (b >= e: none);
  // the buffer is zero outside them
  std::vector<Interval> shaded[2];
};

inline int find_open(int* next, int u) {
  while (next[u] != u) {
    next[u] = next[next[u]];
    u = next[u];
  }
  return u;
}

// Shades the voxels of buffer rows [0, rows) (voxel rows j_first + r of slice k) that
// some still-open pixel of this band will read: voxel (i, j) feeds pixels
// u in {i - di - 1, i - di} of rows v in {j - dj - 1, j - dj}. Opaque pixels are found
// through the band's next-open links, so voxels hidden behind terminated rays are never
// shaded (VolPack gets the same effect from its run-length-encoded opaque-pixel lists).
template <class Mode>
void shade_rows(const Job& job, int k, int j_first, int rows, int i_lo, int i_hi, int W2, int di,
                int dj, int v0, int v1, int* next_rows, int W, std::vector<typename Mode::Vox>& buf,
                Interval* shaded) {
  const ClassifiedAxis& ax = *job.ax;
  const FrameTables& t = *job.tab;
  const bool ert = job.threshold < 1.0;
  for (int r = 0; r < rows; ++r) {
    const int j = j_first + r;
    if (j < 0 || j >= ax.n.y) continue;
    // the (up to) two pixel rows this voxel row feeds, as next-open link arrays
    int* links[2] = {nullptr, nullptr};
    int nl = 0;
    for (int v = j - dj - 1; v <= j - dj; ++v)
      if (v >= v0 && v < v1) links[nl++] = next_rows + static_cast<size_t>(v - v0) * (W + 1);
    if (nl == 0) continue;
    typename Mode::Vox* dst = buf.data() + static_cast<size_t>(r) * W2 + 1;
    // voxels below need_from feed only opaque pixels; [need_from, known_end) are needed
    int need_from = std::numeric_limits<int>::min(), known_end = need_from;
    auto fill = [&](const VoxelRun& run) {
      const ClassifiedVoxel* run_voxels = ax.packed.data() + run.offset;
      int b = std::max(run.begin, i_lo);
      int e = run.end;
      e = std::min(e, i_hi + 1);
      if (b >= e || (ert && e <= need_from)) return;  // the whole run is hidden
      int first = e, last = b;
      auto shade_span = [&](int from, int to) {  // voxels [from, to) of this run
        for (int i = from; i < to; ++i) {
          const ClassifiedVoxel& v = run_voxels[i - run.begin];
          dst[i] = Mode::shade(v, t.alpha[v.alpha], t.shade[shade_index(v.normal)]);
        }
        first = std::min(first, from);
        last = to;
      };
      if (!ert) {
        shade_span(b, e);
      } else {
        int i = std::max(b, need_from);
        while (i < e) {
          if (i >= known_end) {
            // the first pixel at or after the ones voxel i feeds that is open in either row,
            // then the stretch of pixels open in either row from there (up to the run's end)
            int p = find_open(links[0], std::max(0, i - di - 1));
            if (nl == 2) p = std::min(p, find_open(links[1], std::max(0, i - di - 1)));
            int q = p + 1;
            const int q_end = std::min(W, e - di);
            while (q < q_end && (links[0][q] == q || (nl == 2 && links[1][q] == q))) ++q;
            need_from = p + di;
            known_end = q + di + 1;  // pixel q - 1 is fed by voxels q - 1 + di and q + di
            i = std::max(i, need_from);
            if (i >= e) break;
          }
          const int to = std::min(e, known_end);
          shade_span(i, to);
          i = to;
        }
      }
      if (first < last) {
        shaded[r].b = std::min(shaded[r].b, first);
        shaded[r].e = last;  // runs come in ascending order
      }
    };
    const size_t rowi = static_cast<size_t>(j) + static_cast<size_t>(ax.n.y) * k;
    for (uint32_t q = ax.row_first_run[rowi]; q < ax.row_first_run[rowi + 1]; ++q) fill(ax.runs[q]);
  }
}

template <class Mode>
void render_band(const Job& job, int v0, int v1, typename Mode::Acc* out, int W,
                 BandScratch<Mode>& sc) {
  using Vox = typename Mode::Vox;
  const ClassifiedAxis& ax = *job.ax;
  const FrameGeometry& g = *job.g;
  const int ni = ax.n.x, nk = ax.n.z;
  const int W2 = ni + 2;
  const int band = v1 - v0;
  // The slice buffers are all zero between sample planes (each plane clears what it
  // shaded), so they are zeroed only when first made; the second only for supersampling.
  for (int q = 0; q < (job.s > 1 ? 2 : 1); ++q)
    if (sc.buf[q].size() < static_cast<size_t>(band + 1) * W2)
      sc.buf[q].assign(static_cast<size_t>(band + 1) * W2, Vox(0));
  sc.next.resize(static_cast<size_t>(band) * (W + 1));
  for (int r = 0; r < band; ++r)
    for (int u = 0; u <= W; ++u) sc.next[static_cast<size_t>(r) * (W + 1) + u] = u;
  const auto thr = Mode::threshold(job.threshold);
  const bool ert = job.threshold < 1.0;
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
      if (slices[q] < 0) continue;
      sc.shaded[q].assign(static_cast<size_t>(rows), Interval{std::numeric_limits<int>::max(), 0});
      shade_rows<Mode>(job, slices[q], j_first, rows, i_lo, i_hi, W2, di, dj, vA, vB,
                       sc.next.data() + static_cast<size_t>(vA - v0) * (W + 1), W, sc.buf[q],
                       sc.shaded[q].data());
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
      int* next = sc.next.data() + static_cast<size_t>(v - v0) * (W + 1);
      typename Mode::Acc* orow = out + static_cast<size_t>(v) * W;
      const Vox* a0 = sc.buf[0].data() + static_cast<size_t>(r) * W2 + 1 + di;  // index by u
      const Vox* a1 = a0 + W2;
      const Vox* b0 = two ? sc.buf[1].data() + static_cast<size_t>(r) * W2 + 1 + di : nullptr;
      const Vox* b1 = two ? b0 + W2 : nullptr;
      int u = ert ? find_open(next, ub) : ub;
      while (u < ue) {
        Vox s = Mode::bilerp(a0 + u, a1 + u, w);
        if (two) s = Mode::lerp_k(s, Mode::bilerp(b0 + u, b1 + u, w), w);
        if (Mode::over(orow[u], s, thr) && ert) next[u] = u + 1;
        u = ert ? find_open(next, u + 1) : u + 1;
      }
    }
    for (int q = 0; q < 2; ++q) {
      if (slices[q] < 0) continue;
      for (int r = 0; r < rows; ++r) {
        const Interval& x = sc.shaded[q][static_cast<size_t>(r)];
        if (x.b < x.e)  // Vox(0) is all zero bytes in both modes
          std::memset(static_cast<void*>(sc.buf[q].data() + static_cast<size_t>(r) * W2 + 1 + x.b),
                      0, sizeof(Vox) * static_cast<size_t>(x.e - x.b));
      }
    }
  }
}

template <class Mode>
std::vector<typename Mode::Acc> render_impl(const ClassifiedVolume& cv, const FrameGeometry& g,
                                            const VoxelBox& box, const ShadingParams& shading,
                                            const ShearWarpOptions& opt) {
  if (cv.dims != g.dims) throw std::invalid_argument("render_sbp: geometry is for another volume");
  if (opt.supersample < 1 || opt.supersample > 8)
    throw std::invalid_argument("render_sbp: supersample must be 1..8");
  const int W = g.sbp_width, H = g.sbp_height;
  std::vector<typename Mode::Acc> out(static_cast<size_t>(W) * H, typename Mode::Acc(0));
  if (glm::any(glm::lessThan(box.lo, glm::ivec3(0))) || glm::any(glm::greaterThan(box.hi, g.dims)))
    throw std::invalid_argument("render_sbp: box outside the volume");
  if (glm::any(glm::lessThanEqual(box.hi, box.lo))) return out;
  const FrameTables tab = make_tables(g, shading, opt.supersample);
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
  job.threshold = opt.early_termination;
  const int threads = resolve_threads(opt.threads);
  const int band_h = std::max(4, std::min(32, H / (4 * threads) + 1));
  const int bands = (H + band_h - 1) / band_h;
  // Each thread keeps its scratch from frame to frame: allocating it afresh costs page
  // faults every frame (worker threads' malloc arenas give memory back eagerly). The slice
  // buffers are all zero between renders, as between sample planes.
  parallel_tasks(bands, threads, opt.pool, [&](int b) {
    static thread_local BandScratch<Mode> sc;
    render_band<Mode>(job, b * band_h, std::min(H, (b + 1) * band_h), out.data(), W, sc);
  });
  return out;
}

}  // namespace

ImageRgbaF render_sbp_float(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                            const ShadingParams& shading, const ShearWarpOptions& opt) {
  ImageRgbaF img;
  img.width = g.sbp_width;
  img.height = g.sbp_height;
  img.px = render_impl<FloatMode>(cv, g, box, shading, opt);
  return img;
}

ImageRgba8 render_sbp(const ClassifiedVolume& cv, const FrameGeometry& g, const VoxelBox& box,
                      const ShadingParams& shading, const ShearWarpOptions& opt) {
  if (opt.mode == RenderMode::Float) return to_rgba8(render_sbp_float(cv, g, box, shading, opt));
  const auto acc = render_impl<FixedMode>(cv, g, box, shading, opt);
  ImageRgba8 img(g.sbp_width, g.sbp_height);
  for (size_t i = 0; i < acc.size(); ++i) {
    auto q = [&](int c) { return (static_cast<uint32_t>(acc[i][c]) * 255u + 32767u) / 65535u; };
    const uint32_t a = q(3);
    img.px[i] = pack_rgba8(std::min(a, q(0)), std::min(a, q(1)), std::min(a, q(2)), a);
  }
  return img;
}

}  // namespace sepia
