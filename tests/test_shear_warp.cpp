// The shear-warp renderer against the float64 reference ray caster, and the properties of
// the factorization it rests on.
//
// PSNR bars (asserted for every view below, 256x256 final image, RGB over black):
//   phantom 64^3:        float mode >= 45 dB, fixed mode >= 45 dB
//   Marschner-Lobb 41^3: float mode >= 28 dB, fixed mode >= 28 dB
// The views include pairs 1 degree apart across every kind of principal-axis switch
// (x<->z, y<->z, x<->y). Measured worst over the views (the [accuracy] cases' WARN
// lines): phantom 49.9 dB float, 49.8 dB fixed; ML 29.5 dB both (the ML signal is near
// the Nyquist limit at 41^3; the axis-aligned view is its worst case).
#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <set>

#include "cpu_features.h"
#include "scene_render.h"

using namespace sepia;

namespace {

const std::vector<ViewParams>& test_views() {
  static const std::vector<ViewParams> v = {
      {0, 0},     {30, 20},    {100, 40},   {200, -60},   {160, 70},    {44.5, 0},    {45.5, 0},
      {134.5, 0}, {135.5, 0},  {224.5, 10}, {225.5, 10},  {314.5, -10}, {315.5, -10}, {0, 44.5},
      {0, 45.5},  {90, -44.5}, {90, -45.5}, {180, -44.6}, {180, -45.4}};
  return v;
}

const PreparedScene& scene(const std::string& name) {
  static const PreparedScene phantom = prepare_builtin_scene("phantom", 64, RenderSettings{});
  static const PreparedScene ml = prepare_builtin_scene("marschner-lobb", 41, RenderSettings{});
  return name == "phantom" ? phantom : ml;
}

void check_accuracy(const std::string& name, double bar_float, double bar_fixed) {
  const PreparedScene& s = scene(name);
  RenderSettings rs;
  double worst_float = 1e9, worst_fixed = 1e9;
  for (const ViewParams& view : test_views()) {
    const ImageRgba8 ref = reference_image(s, view, rs);
    rs.mode = RenderMode::Float;
    const double pf = psnr(render_final(s, view, rs), ref);
    rs.mode = RenderMode::Fixed;
    const double px = psnr(render_final(s, view, rs), ref);
    INFO(name << " view " << view.yaw_deg << "," << view.pitch_deg << ": float " << pf
              << " dB, fixed " << px << " dB");
    CHECK(pf >= bar_float);
    CHECK(px >= bar_fixed);
    worst_float = std::min(worst_float, pf);
    worst_fixed = std::min(worst_fixed, px);
  }
  WARN(name << ": worst PSNR float " << worst_float << " dB, fixed " << worst_fixed << " dB over "
            << test_views().size() << " views");
}

// The whole-volume SBP of a view, with what the render counted.
ImageRgba8 counted_sbp(const PreparedScene& s, const ViewParams& view, const RenderSettings& rs,
                       RenderCounters* counts) {
  const FrameGeometry g = factorize(s, view, rs);
  ShearWarpOptions opt = shear_warp_options(rs);
  opt.counters = counts;
  return render_sbp(s.classified, g, whole_volume(g.dims), s.shading, opt);
}

}  // namespace

TEST_CASE("factorization: rays, warp and SBP bounds", "[shear_warp]") {
  const glm::ivec3 dims(20, 31, 26);
  const glm::dvec3 spacing(1.0, 1.0, 1.5);
  for (double yaw = -170; yaw < 180; yaw += 23)
    for (double pitch = -85; pitch <= 85; pitch += 17) {
      const FrameGeometry g = factorize(dims, spacing, {yaw, pitch}, 200, 160);
      INFO("view " << yaw << "," << pitch << " axis " << g.axis);
      // the principal axis is the one most parallel to the rays
      const glm::dvec3 d = glm::abs(g.ray_dir_object);
      CHECK(d[g.axis] >= d[(g.axis + 1) % 3]);
      CHECK(d[g.axis] >= d[(g.axis + 2) % 3]);
      // one base-plane pixel is one ray: the same image point on every slice, and it is
      // where the warp sends the pixel
      for (double u : {0.0, 7.5, 19.0})
        for (double v : {0.0, 11.25}) {
          const glm::dvec3 w = g.warp * glm::dvec3(u, v, 1.0);
          for (double k : {-1.0, 0.0, 3.5, static_cast<double>(g.nijk.z)}) {
            const glm::dvec4 p = g.object_to_image * glm::dvec4(base_to_object(g, u, v, k), 1.0);
            CHECK(p.x == Approx(w.x).margin(1e-9));
            CHECK(p.y == Approx(w.y).margin(1e-9));
          }
        }
      // front to back: z_eye decreases along the ray as k advances
      const glm::dvec4 a = g.object_to_image * glm::dvec4(base_to_object(g, 5, 5, 0), 1.0);
      const glm::dvec4 b =
          g.object_to_image * glm::dvec4(base_to_object(g, 5, 5, g.k_increasing ? 1 : -1), 1.0);
      CHECK(b.z < a.z);
      // every sample position (-1..n in the slice, -1..nk across) falls inside the SBP
      for (double i : {-1.0, static_cast<double>(g.nijk.x)})
        for (double j : {-1.0, static_cast<double>(g.nijk.y)})
          for (double k : {-1.0, static_cast<double>(g.nijk.z)}) {
            const double u = i + g.shear_i * k + g.trans_i, v = j + g.shear_j * k + g.trans_j;
            CHECK(u >= 0.0);
            CHECK(v >= 0.0);
            CHECK(u <= g.sbp_width - 1);
            CHECK(v <= g.sbp_height - 1);
          }
      // the slice distance is the world length of one slice step along the ray
      CHECK(g.slice_distance >= spacing[g.axis] - 1e-9);
      CHECK(g.slice_distance <= std::sqrt(3.0) * 1.5 + 1e-9);
    }
}

TEST_CASE("views 1 degree apart straddle each principal-axis switch", "[shear_warp]") {
  const auto& v = test_views();
  const glm::ivec3 dims(64);
  std::set<std::pair<int, int>> switches;
  for (size_t i = 5; i + 1 < v.size(); i += 2) {
    const FrameGeometry a = factorize(dims, glm::dvec3(1), v[i], 64, 64);
    const FrameGeometry b = factorize(dims, glm::dvec3(1), v[i + 1], 64, 64);
    INFO("views " << v[i].yaw_deg << "," << v[i].pitch_deg << " and " << v[i + 1].yaw_deg << ","
                  << v[i + 1].pitch_deg);
    CHECK(std::abs(v[i].yaw_deg - v[i + 1].yaw_deg) +
              std::abs(v[i].pitch_deg - v[i + 1].pitch_deg) <=
          1.0);
    CHECK(a.axis != b.axis);
    switches.insert({std::min(a.axis, b.axis), std::max(a.axis, b.axis)});
  }
  CHECK(switches.size() == 3);  // x-y, x-z and y-z switches all covered
}

TEST_CASE("phantom against the float64 reference", "[shear_warp][accuracy]") {
  check_accuracy("phantom", 45.0, 45.0);
}

TEST_CASE("Marschner-Lobb against the float64 reference", "[shear_warp][accuracy]") {
  check_accuracy("marschner-lobb", 28.0, 28.0);
}

TEST_CASE("anisotropic voxels (spacing 1, 1, 2) against the reference", "[shear_warp][accuracy]") {
  // the 48^3 phantom with every other z slice: the same object on 48x48x24 voxels
  const Volume full = make_phantom(48);
  Volume v(48, 48, 24, 12);
  v.spacing = glm::dvec3(1.0, 1.0, 2.0);
  for (int z = 0; z < 24; ++z)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) v.at(x, y, z) = full.at(x, y, 2 * z);
  RenderSettings rs;
  const PreparedScene s = prepare_scene(v, default_transfer_function("phantom"), rs);
  for (const ViewParams& view : {ViewParams{0, 0}, ViewParams{30, 20}, ViewParams{100, 50}}) {
    const double db = psnr(render_final(s, view, rs), reference_image(s, view, rs));
    INFO("view " << view.yaw_deg << "," << view.pitch_deg << ": " << db << " dB");
    CHECK(db >= 40.0);  // measured 45.7-52.6 dB
  }
}

// Skipping is shown to do something by what it saves: the same SBP, from fewer samples.
TEST_CASE("empty-space skipping composites fewer samples for the same SBP", "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
    for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{135.5, 0}}) {
      RenderSettings rs;
      rs.mode = mode;
      RenderCounters skip, all;
      const ImageRgba8 a = counted_sbp(s, view, rs, &skip);
      rs.empty_space_skipping = false;
      const ImageRgba8 b = counted_sbp(s, view, rs, &all);
      INFO("mode " << static_cast<int>(mode) << " view " << view.yaw_deg << "," << view.pitch_deg
                   << ": samples " << skip.samples << " skipping, " << all.samples
                   << " not; voxels shaded " << skip.voxels_shaded << ", " << all.voxels_shaded);
      CHECK(max_abs_diff(a, b) == 0);
      CHECK(skip.samples > 0);
      // measured: 83812 samples skipping, 185981 not (view 30,20, float)
      CHECK(static_cast<double>(skip.samples) < 0.6 * static_cast<double>(all.samples));
      // shading reads only the runs of non-transparent voxels either way
      CHECK(skip.voxels_shaded == all.voxels_shaded);
    }
}

TEST_CASE("empty-space skipping and threads do not change a pixel", "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
    for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{135.5, 0}}) {
      RenderSettings rs;
      rs.mode = mode;
      rs.threads = 1;
      const ImageRgba8 base = render_final(s, view, rs);
      rs.empty_space_skipping = false;
      CHECK(max_abs_diff(render_final(s, view, rs), base) == 0);
      rs.empty_space_skipping = true;
      rs.threads = 3;
      CHECK(max_abs_diff(render_final(s, view, rs), base) == 0);
    }
}

// Two threads take the bands, and the warp's row blocks, from both ends (TwoEndedQueue),
// each ending where they meet: the image is the one thread's, bit for bit, on every test
// view (every principal axis, both directions of the warp's rows over the SBP's), in both
// modes and every compositing, on the scene's pool and on threads started for the call.
TEST_CASE("two threads taking bands and warp rows from both ends give the one-thread image",
          "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  REQUIRE(s.pool);  // the scene's pool, of all hardware threads
  int v_rises = 0, v_falls = 0;
  for (const ViewParams& view : test_views())
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
      for (Composite c : {Composite::Over, Composite::Mip, Composite::Iso}) {
        RenderSettings rs;
        rs.mode = mode;
        rs.composite = c;
        // two threads first: a band they left out would hold what the memory held before,
        // another view's pixels, not the one thread's of this view
        rs.threads = 2;
        const ImageRgba8 two = render_final(s, view, rs);
        rs.threads = 1;
        INFO("view " << view.yaw_deg << "," << view.pitch_deg << " mode "
                     << static_cast<int>(mode) << " " << to_string(c));
        CHECK(max_abs_diff(two, render_final(s, view, rs)) == 0);
        rs.threads = 2;
        // without a pool: run_on_two's thread started for the call
        const FrameGeometry g = factorize(s, view, rs);
        ShearWarpOptions o = shear_warp_options(rs);
        REQUIRE(o.pool == nullptr);
        const ImageRgba8 sbp2 = render_sbp(s.classified, g, whole_volume(g.dims), s.shading, o);
        o.threads = 1;
        CHECK(max_abs_diff(sbp2, render_sbp(s.classified, g, whole_volume(g.dims), s.shading, o)) ==
              0);
        CHECK(max_abs_diff(warp_to_final(sbp2, g, 256, 256, 2, nullptr),
                           warp_to_final(sbp2, g, 256, 256, 1, nullptr)) == 0);
        ((g.inverse_warp * glm::dvec3(0.0, 1.0, 0.0)).y >= 0.0 ? v_rises : v_falls)++;
      }
  CHECK(v_rises > 0);
  CHECK(v_falls > 0);
}

TEST_CASE("a render does not depend on what its threads rendered before", "[shear_warp]") {
  // Each thread keeps its band scratch (slice buffers, open-pixel links) from render to
  // render; renders of other volumes, axes, sizes and modes in between must leave no trace.
  const PreparedScene& a = scene("phantom");
  const PreparedScene& b = scene("marschner-lobb");
  for (int threads : {1, 2}) {
    RenderSettings rs;
    rs.threads = threads;
    RenderSettings other = rs;
    other.supersample = 2;  // the second slice buffer
    other.early_termination = 1.0;
    other.image_width = other.image_height = 64;
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
      rs.mode = mode;
      const ViewParams view{30, 20};
      const ImageRgba8 first = render_final(a, view, rs);
      for (const ViewParams& v :
           {ViewParams{100, 40}, ViewParams{0, 44.5}, ViewParams{90, -45.5}}) {
        other.mode = mode == RenderMode::Float ? RenderMode::Fixed : RenderMode::Float;
        (void)render_final(b, v, other);
        (void)render_final(a, v, rs);
      }
      INFO("threads " << threads << ", mode " << static_cast<int>(mode));
      CHECK(max_abs_diff(render_final(a, view, rs), first) == 0);
    }
  }
}

TEST_CASE("early ray termination changes pixels by at most 1 - threshold", "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  RenderSettings rs;
  rs.early_termination = 1.0;
  const ImageRgba8 full = render_final(s, {60, 25}, rs);
  for (double t : {0.9, 0.95, 0.99}) {
    rs.early_termination = t;
    const int d = max_abs_diff(render_final(s, {60, 25}, rs), full);
    INFO("threshold " << t << " max diff " << d);
    CHECK(d <= static_cast<int>(std::ceil((1.0 - t) * 255)) + 1);
  }
}

// Termination is shown to do something on a view whose rays saturate: at 0.95 the image
// differs from the one at 1.0 (off), and fewer samples and voxels are computed.
TEST_CASE("early ray termination changes the image and saves samples", "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  const ViewParams view{60, 25};
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    RenderSettings rs;
    rs.mode = mode;
    rs.early_termination = 1.0;
    RenderCounters off, on;
    const ImageRgba8 full = counted_sbp(s, view, rs, &off);
    int saturated = 0;
    for (uint32_t p : full.px) saturated += channel8(p, 3) >= 243;  // 0.95 * 255 = 242.25
    rs.early_termination = 0.95;
    const ImageRgba8 cut = counted_sbp(s, view, rs, &on);
    INFO("mode " << static_cast<int>(mode) << ": " << saturated << " rays reach 0.95; samples "
                 << on.samples << " at 0.95, " << off.samples << " at 1.0; voxels shaded "
                 << on.voxels_shaded << ", " << off.voxels_shaded);
    REQUIRE(saturated > 100);
    CHECK(max_abs_diff(full, cut) > 0);
    // measured: 84009 samples at 0.95, 90726 at 1.0 (341 rays reach 0.95), both modes
    CHECK(static_cast<double>(on.samples) < 0.95 * static_cast<double>(off.samples));
    CHECK(on.voxels_shaded < off.voxels_shaded);
  }
}

// Supersampling between slices changes the ML image by little and keeps it within the
// bar: at these sizes the error against the reference is dominated by the in-slice
// bilinear and the 2D warp, not by the slice spacing (measured: +-0.4 dB).
TEST_CASE("trilinear supersampling keeps the image within the bar", "[shear_warp]") {
  const PreparedScene& s = scene("marschner-lobb");
  RenderSettings rs;
  for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{100, 40}}) {
    const ImageRgba8 ref = reference_image(s, view, rs);
    rs.supersample = 1;
    const ImageRgba8 one = render_final(s, view, rs);
    rs.supersample = 3;
    const ImageRgba8 three = render_final(s, view, rs);
    INFO("view " << view.yaw_deg << "," << view.pitch_deg << ": supersample 1: " << psnr(one, ref)
                 << " dB, 3: " << psnr(three, ref) << " dB");
    CHECK(psnr(three, ref) >= 28.0);
    CHECK(std::abs(psnr(three, ref) - psnr(one, ref)) < 1.5);
    CHECK(psnr(three, one) >= 30.0);
    CHECK(max_abs_diff(three, one) > 0);  // yet it is not the same image
  }
}

// Supersampling is shown to do something by its work: s sample planes a slice composite
// about s times the samples (without termination, which would cut the deeper planes).
TEST_CASE("supersampling s composites about s times the samples", "[shear_warp]") {
  const PreparedScene& s = scene("marschner-lobb");
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    RenderSettings rs;
    rs.mode = mode;
    rs.early_termination = 1.0;
    RenderCounters c1;
    const ImageRgba8 one = counted_sbp(s, {30, 20}, rs, &c1);
    for (int ss : {2, 3}) {
      rs.supersample = ss;
      RenderCounters cs;
      const ImageRgba8 img = counted_sbp(s, {30, 20}, rs, &cs);
      const double ratio = static_cast<double>(cs.samples) / static_cast<double>(c1.samples);
      INFO("mode " << static_cast<int>(mode) << " supersample " << ss << ": samples " << cs.samples
                   << " vs " << c1.samples << " (x" << ratio << ")");
      CHECK(max_abs_diff(img, one) > 0);
      CHECK(ratio > ss - 0.25);
      CHECK(ratio < ss + 0.25);
    }
  }
}

// Two different renderers, as their SBPs show (both 8-bit: the final images would differ
// anyway, since float mode warps its float SBP), that agree to a few LSB.
TEST_CASE("fixed and float modes differ by a few LSB", "[shear_warp]") {
  const PreparedScene& s = scene("phantom");
  RenderSettings rs;
  const ImageRgba8 sf = counted_sbp(s, {30, 20}, rs, nullptr);
  const ImageRgba8 f = render_final(s, {30, 20}, rs);
  rs.mode = RenderMode::Fixed;
  const ImageRgba8 sx = counted_sbp(s, {30, 20}, rs, nullptr);
  const ImageRgba8 x = render_final(s, {30, 20}, rs);
  const int d = max_abs_diff(sf, sx);
  INFO("SBP float vs fixed: max " << d << " LSB");
  CHECK(d > 0);
  CHECK(d <= 6);
  CHECK(max_abs_diff(f, x) <= 6);
  CHECK(psnr(f, x) >= 45.0);
}

TEST_CASE("default scene: 128^3 phantom at 256x256 well under a second", "[shear_warp]") {
  RenderSettings rs;
  const auto t0 = std::chrono::steady_clock::now();
  const PreparedScene s = prepare_builtin_scene("phantom", 128, rs);
  const auto t1 = std::chrono::steady_clock::now();
  const ImageRgba8 img = render_final(s, {30, 20}, rs);
  const auto t2 = std::chrono::steady_clock::now();
  const double prep = std::chrono::duration<double>(t1 - t0).count();
  const double frame = std::chrono::duration<double>(t2 - t1).count();
  WARN("phantom 128^3: prepare " << prep << " s, one 256x256 frame " << frame * 1e3 << " ms");
  CHECK(frame < 0.5);
  uint32_t max_alpha = 0;
  for (uint32_t p : img.px) max_alpha = std::max(max_alpha, channel8(p, 3));
  CHECK(max_alpha > 100);
}

// The vector compositing (ShearWarpOptions::simd, AVX2 where the CPU has it) against the
// scalar reference: the same base planes bit for bit, in both modes, with and without
// supersampling (the two-slice path) and early termination, for the whole volume and for
// a subvolume box (ownership at both box faces), over views of every principal axis.
TEST_CASE("vector compositing gives the scalar path's base planes bit for bit",
          "[shear_warp][simd]") {
  // every level the CPU has: the dispatch alone would run only the widest
  const SimdLevel level = GENERATE(SimdLevel::Avx512, SimdLevel::Avx2, SimdLevel::Sse);
  SimdCapScope cap(level);
  WARN("vector compositing capped at " << simd_level_name(level) << ": "
                                       << (render_simd_available() ? "AVX2 or wider runs"
                                                                   : "scalar both times"));
  RenderSettings rs;
  int planes = 0;
  for (const char* name : {"phantom", "marschner-lobb"}) {
    const PreparedScene& s = scene(name);
    for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{100, 40}, ViewParams{0, 45.5},
                                   ViewParams{200, -60}, ViewParams{135.5, 0}}) {
      const FrameGeometry g = factorize(s, view, rs);
      for (const VoxelBox& box : {whole_volume(g.dims), VoxelBox{g.dims / 3, g.dims - g.dims / 5}})
        for (int ss : {1, 2})
          for (double ert : {0.95, 1.0}) {
            ShearWarpOptions o;
            o.supersample = ss;
            o.early_termination = ert;
            o.threads = 1;
            INFO(name << " view " << view.yaw_deg << "," << view.pitch_deg << " box lo " << box.lo.x
                      << " supersample " << ss << " termination " << ert);
            o.simd = false;
            const ImageRgbaF fs = render_sbp_float(s.classified, g, box, s.shading, o);
            o.mode = RenderMode::Fixed;
            const ImageRgba8 xs = render_sbp(s.classified, g, box, s.shading, o);
            o.simd = true;
            const ImageRgba8 xv = render_sbp(s.classified, g, box, s.shading, o);
            o.mode = RenderMode::Float;
            const ImageRgbaF fv = render_sbp_float(s.classified, g, box, s.shading, o);
            REQUIRE(fv.px.size() == fs.px.size());
            CHECK(std::memcmp(fv.px.data(), fs.px.data(), fs.px.size() * sizeof fs.px[0]) == 0);
            CHECK(xv.px == xs.px);
            size_t lit = 0;  // the planes compared hold something
            for (uint32_t p : xs.px) lit += channel8(p, 3) > 0;
            CHECK(lit > 100);
            ++planes;
          }
    }
  }
  CHECK(planes == 80);
}

// The cap lowers what the dispatch may pick, never raises it past the CPU.
TEST_CASE("the SIMD cap limits the vector code the dispatch picks", "[shear_warp][simd]") {
  const bool avx2 = cpu_has_avx2(), avx512 = cpu_has_avx512();  // uncapped (SEPIA_SIMD unset)
  {
    SimdCapScope cap(SimdLevel::Avx2);
    CHECK_FALSE(cpu_has_avx512());
    CHECK(cpu_has_avx2() == avx2);
  }
  {
    SimdCapScope cap(SimdLevel::Sse);
    CHECK_FALSE(cpu_has_avx512());
    CHECK_FALSE(cpu_has_avx2());
    CHECK_FALSE(render_simd_available());
  }
  CHECK(cpu_has_avx512() == avx512);
  CHECK(cpu_has_avx2() == avx2);
  CHECK(std::string(simd_level_name(simd_cap())) == "avx512");
}

// Voxels without a normal (the gradient vanishes: every voxel of a constant volume, whose
// differences are clamped at the border) are lit by the ambient term alone: the shade
// table's last entry, which their code kNoNormal indexes directly. Diffuse and specular
// light must not change the image, in either mode, vector or scalar.
TEST_CASE("voxels without a normal get ambient light only", "[shear_warp][simd]") {
  const SimdLevel level = GENERATE(SimdLevel::Avx512, SimdLevel::Avx2, SimdLevel::Sse);
  SimdCapScope cap(level);
  INFO("vector code capped at " << simd_level_name(level));
  Volume v(12, 10, 8, 8);
  for (int z = 0; z < v.nz; ++z)
    for (int y = 0; y < v.ny; ++y)
      for (int x = 0; x < v.nx; ++x) v.at(x, y, z) = 200;
  const TransferFunction tf = make_piecewise_linear({{0.0, {0.9, 0.6, 0.3, 0.2}}, {1.0, {0.9, 0.6, 0.3, 0.2}}});
  RenderSettings rs;
  const PreparedScene s = prepare_scene(std::move(v), tf, rs);
  const FrameGeometry g = factorize(s, ViewParams{30, 20}, rs);
  ShadingParams lit = s.shading, ambient = s.shading;
  lit.enabled = ambient.enabled = true;
  lit.diffuse = 0.6, lit.specular = 0.5;
  ambient.diffuse = ambient.specular = 0.0;
  for (bool simd : {false, true}) {
    ShearWarpOptions o;
    o.simd = simd;
    o.threads = 1;
    INFO("simd " << simd);
    const ImageRgbaF fl = render_sbp_float(s.classified, g, whole_volume(g.dims), lit, o);
    const ImageRgbaF fa = render_sbp_float(s.classified, g, whole_volume(g.dims), ambient, o);
    REQUIRE(fl.px.size() == fa.px.size());
    CHECK(std::memcmp(fl.px.data(), fa.px.data(), fl.px.size() * sizeof fl.px[0]) == 0);
    size_t lit_px = 0;
    for (const glm::vec4& p : fl.px) lit_px += p.a > 0.1f && p.r > 0.0f;
    CHECK(lit_px > 50);
    o.mode = RenderMode::Fixed;
    CHECK(render_sbp(s.classified, g, whole_volume(g.dims), lit, o).px ==
          render_sbp(s.classified, g, whole_volume(g.dims), ambient, o).px);
  }
}

// The warp's vector code (the inner pixels, all four taps inside the SBP) against the
// scalar code: the same final image bit for bit, from float and 8-bit SBPs, at the
// geometry's size and scaled, over views of every principal axis.
TEST_CASE("vector warp gives the scalar warp's images bit for bit", "[shear_warp][simd]") {
  const SimdLevel level = GENERATE(SimdLevel::Avx512, SimdLevel::Avx2, SimdLevel::Sse);
  SimdCapScope cap(level);
  INFO("vector code capped at " << simd_level_name(level));
  RenderSettings rs;
  int images = 0;
  for (const char* name : {"phantom", "marschner-lobb"}) {
    const PreparedScene& s = scene(name);
    for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{100, 40}, ViewParams{0, 45.5},
                                   ViewParams{200, -60, 1.7, 9.5, -4.25}}) {
      const FrameGeometry g = factorize(s, view, rs);
      ShearWarpOptions o;
      o.threads = 1;
      const ImageRgbaF f = render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, o);
      o.mode = RenderMode::Fixed;
      const ImageRgba8 x = render_sbp(s.classified, g, whole_volume(g.dims), s.shading, o);
      for (glm::ivec2 size : {glm::ivec2(256, 256), glm::ivec2(301, 177)}) {
        INFO(name << " view " << view.yaw_deg << "," << view.pitch_deg << " size " << size.x);
        const ImageRgba8 fv = warp_to_final_rgba8(f, g, size.x, size.y, 1, nullptr, true);
        const ImageRgba8 fs = warp_to_final_rgba8(f, g, size.x, size.y, 1, nullptr, false);
        const ImageRgba8 xv = warp_to_final(x, g, size.x, size.y, 1, nullptr, true);
        const ImageRgba8 xs = warp_to_final(x, g, size.x, size.y, 1, nullptr, false);
        CHECK(fv.px == fs.px);
        CHECK(xv.px == xs.px);
        size_t lit = 0;  // the images compared hold something
        for (uint32_t p : xs.px) lit += channel8(p, 3) > 0;
        CHECK(lit > 1000);
        ++images;
      }
    }
  }
  CHECK(images == 16);
}

// The bands find each SBP row's span of non-zero pixels for the warp, searching only the
// pixels their planes composited: the spans must be those of a search of the whole row, in
// every compositing mode (Minip's identity is not zero), for the whole volume and for a
// subvolume (rows the box never reaches), threads 1 and 2, and the warp given them must
// give the image it gives without them.
TEST_CASE("the render's row spans are those of the whole rows and give the warp's image",
          "[shear_warp][warp]") {
  RenderSettings rs;
  const PreparedScene& s = scene("phantom");
  int compared = 0, empty_rows = 0;
  for (Composite c : {Composite::Over, Composite::Mip, Composite::Minip, Composite::Iso})
    for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{200, -60, 1.7, 9.5, -4.25}})
      for (int threads : {1, 2}) {
        const FrameGeometry g = factorize(s, view, rs);
        ShearWarpOptions o;
        o.threads = threads;
        o.composite = c;
        const glm::ivec3 d = g.dims;
        for (const VoxelBox& box : {whole_volume(d), VoxelBox{d / 4, d / 2}}) {
          INFO(to_string(c) << " view " << view.yaw_deg << " threads " << threads << " box "
                            << box.lo.x);
          RowSpans spans;
          const ImageRgbaF f =
              render_sbp_float(s.classified, g, box, s.shading, o, nullptr, &spans);
          REQUIRE(spans.lo.size() == static_cast<size_t>(f.height));
          REQUIRE(spans.hi.size() == static_cast<size_t>(f.height));
          for (int v = 0; v < f.height; ++v) {
            int lo = 0, hi = 0;
            nonzero_span(f.px.data() + static_cast<size_t>(v) * f.width, f.width, lo, hi);
            CHECK(spans.lo[v] == lo);
            CHECK(spans.hi[v] == hi);
            empty_rows += lo > hi;
          }
          const ImageRgba8 with = warp_to_final_rgba8(f, g, 256, 256, threads, nullptr, true, &spans);
          const ImageRgba8 without = warp_to_final_rgba8(f, g, 256, 256, threads, nullptr, true);
          CHECK(with.px == without.px);
          ++compared;
        }
      }
  CHECK(compared == 32);
  CHECK(empty_rows > 0);  // some rows hold nothing, so the "no pixel" case is exercised
  RowSpans wrong;
  wrong.lo.assign(3, 0);
  wrong.hi.assign(3, 0);
  const FrameGeometry g = factorize(s, ViewParams{30, 20}, rs);
  const ImageRgbaF f = render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, {});
  CHECK_THROWS_AS(warp_to_final_rgba8(f, g, 64, 64, 1, nullptr, true, &wrong),
                  std::invalid_argument);
}

// The warp visits only the output pixels with a tap in the SBP's box of non-zero pixels;
// the rest are left transparent. Two pixels set at opposite corners of the SBP make its box
// the whole SBP: where those two alone warp to nothing, the image must be the SBP's own,
// in both warps (float and 8-bit SBP), vector and scalar code.
TEST_CASE("warp: the SBP's box of non-zero pixels bounds the pixels warped and nothing else",
          "[shear_warp][warp]") {
  RenderSettings rs;
  const PreparedScene& s = scene("phantom");
  int compared = 0;
  for (const ViewParams& view : {ViewParams{30, 20}, ViewParams{100, 40}, ViewParams{0, 45.5},
                                 ViewParams{200, -60}}) {
    const FrameGeometry g = factorize(s, view, rs);
    ShearWarpOptions o;
    o.threads = 1;
    const ImageRgbaF f = render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, o);
    const ImageRgba8 x = to_rgba8(f);
    ImageRgbaF fc = f, fb = f;  // fc: only the corners; fb: the SBP and the corners
    std::fill(fc.px.begin(), fc.px.end(), glm::vec4(0.0f));
    ImageRgba8 xc(x.width, x.height), xb = x;
    for (size_t i : {size_t{0}, f.px.size() - 1}) {
      REQUIRE(f.px[i] == glm::vec4(0.0f));  // the corners are empty in the SBP itself
      fc.px[i] = fb.px[i] = glm::vec4(0.5f);
      xc.px[i] = xb.px[i] = pack_rgba8(128, 128, 128, 128);
    }
    for (bool simd : {true, false}) {
      INFO("view " << view.yaw_deg << "," << view.pitch_deg << " simd " << simd);
      const int w = 256, h = 256;
      const ImageRgba8 a = warp_to_final_rgba8(f, g, w, h, 1, nullptr, simd);
      const ImageRgba8 b = warp_to_final_rgba8(fb, g, w, h, 1, nullptr, simd);
      const ImageRgba8 c = warp_to_final_rgba8(fc, g, w, h, 1, nullptr, simd);
      const ImageRgba8 a8 = warp_to_final(x, g, w, h, 1, nullptr, simd);
      const ImageRgba8 b8 = warp_to_final(xb, g, w, h, 1, nullptr, simd);
      const ImageRgba8 c8 = warp_to_final(xc, g, w, h, 1, nullptr, simd);
      size_t same = 0, lit = 0, corner = 0, bad = 0;
      for (size_t i = 0; i < a.px.size(); ++i) {
        corner += c.px[i] != 0;
        if (c.px[i] != 0 || c8.px[i] != 0) continue;
        bad += a.px[i] != b.px[i];
        bad += a8.px[i] != b8.px[i];
        lit += a.px[i] != 0;
        ++same;
      }
      CHECK(bad == 0);
      CHECK(corner > 0);  // the corners reach the image: the box was the whole SBP
      CHECK(lit > 1000);
      CHECK(same > a.px.size() / 2);
      ++compared;
    }
  }
  CHECK(compared == 8);
}
