// bench_volpack: the software VolumePro against VolPack (Lacroute's shear-warp library)
// on VolPack's own example volume, and raw throughput against the VolumePro 500.
//
//   cmake --build build --target run_bench_volpack
//   (or: build/bench/bench_volpack [--frames N] [--rounds R] [--threads T] [--out DIR])
//
// Part 1, brainsmall.den (128x128x84 MRI head), 256x256 image, N views around the head
// (yaw 130 + 360 k / N, pitch -15), both at their fastest settings for a comparable
// image: VolPack renders its classified, run-length-encoded volume
// (vpClassifyVolume + vpRenderClassifiedVolume, examples' ramps and lookup shader,
// VP_MIN_VOXEL_OPACITY 0.05, VP_MAX_RAY_OPACITY 0.95, no depth cueing); ours renders the
// same classification (ramps, gradient modulation, minimum opacity 0.05, the examples'
// material and light) with early termination 0.95 and empty-space skipping, SBP + warp.
// Classification is done once for both and not timed per frame. Frames/s is the best of
// R rounds over the N views. PSNR of both against the float64 reference ray caster (our
// classification, grey) is measured on every view; VolPack's grey image is matched to
// the reference's orientation once (the flip with the best PSNR on view 0, reported).
//
// Ours is timed with the renderer's and the warp's vector code (the default) and with the
// scalar reference (ShearWarpOptions::simd = false) in the same run; 24 frames (12 views,
// float and fixed) are compared between the two, which must be equal byte for byte.
// Aim lines (met / NOT met, issue 15): float >= 2 x VolPack's frames/s with an image no
// worse; fixed mode >= VolPack's frames/s; 256^3 with nothing to skip >= 1 G samples/s.
//
// Part 2: a 256^3 volume with nothing to skip (every voxel slightly opaque, no ray
// terminates) rendered at 256x256: samples/s = 256^3 / (time of one SBP render), set
// against the VolumePro 500's 500 M samples/s (256^3 at 30 frames/s).
#include <pthread.h>
#include <sched.h>
#include <volpack.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "png_io.h"
#include "scene_render.h"

using namespace sepia;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kBrain = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";
constexpr int kImage = 256;

struct RawVoxel {
  short normal;
  unsigned char density;
  unsigned char gradient;
};

void vp_check(vpContext* vpc, vpResult r, const char* what) {
  if (r != VP_OK)
    throw std::runtime_error(std::string("VolPack ") + what + ": " +
                             vpGetErrorString(vpGetError(vpc)));
}

double process_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A cache line's round trip between the first two CPUs this process may run on: two threads
// pinned there pass an atomic back and forth (the median of 5 runs of up to 20000 trips or
// 20 ms each), or -1 without two CPUs. The two-thread figure depends on it: on the VM of
// bench/README.md it moved between sessions from about 100 to 385 ns, and with it the
// float renderer's two-thread ratio from 2.2 to 1.65 x VolPack, since what one core writes
// costs the other that much more to read.
double core_round_trip_ns() {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return -1;
  int cpu[2], found = 0;
  for (int c = 0; c < CPU_SETSIZE && found < 2; ++c)
    if (CPU_ISSET(c, &allowed)) cpu[found++] = c;
  if (found < 2) return -1;
  const auto pin = [](int c) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(c, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);
  };
  constexpr int kTrips = 20000, kStop = -1;
  std::vector<double> ns;
  for (int run = 0; run < 5; ++run) {
    std::atomic<int> flag{0};
    std::thread pong([&] {
      pin(cpu[1]);
      for (int i = 0;; ++i) {
        int v;
        while ((v = flag.load(std::memory_order_acquire)) != 2 * i + 1 && v != kStop) {
        }
        if (v == kStop) return;
        flag.store(2 * i + 2, std::memory_order_release);
      }
    });
    std::thread ping([&] {
      pin(cpu[0]);
      const auto t0 = Clock::now();
      int i = 0;
      // a time limit too: on a loaded machine a trip can wait for a time slice
      for (; i < kTrips && (i % 256 || seconds_since(t0) < 0.02); ++i) {
        flag.store(2 * i + 1, std::memory_order_release);
        while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
        }
      }
      ns.push_back(seconds_since(t0) / i * 1e9);
      flag.store(kStop, std::memory_order_release);
    });
    ping.join();
    pong.join();
  }
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

ShadingParams volpack_example_shading() {
  ShadingParams s;  // examples/rendervolume.c: material 0 and light 0
  s.ambient = 0.18;
  s.diffuse = 0.35;
  s.specular = 0.39;
  s.shininess = 10.0;
  s.lights = {DirectionalLight{glm::dvec3(0.3, 0.3, 1.0), 1.0}};
  return s;
}

struct VolPackRenderer {
  vpContext* vpc = nullptr;
  std::vector<RawVoxel> voxels;
  std::vector<unsigned char> density;
  std::vector<float> shade_table = std::vector<float>(VP_NORM_MAX + 1);
  std::vector<float> density_ramp = std::vector<float>(256);
  std::vector<float> gradient_ramp = std::vector<float>(VP_GRAD_MAX + 1);
  std::vector<unsigned char> image = std::vector<unsigned char>(kImage * kImage);
  double classify_s = 0.0;

  explicit VolPackRenderer(const Volume& v) {
    vpc = vpCreateContext();
    RawVoxel* dummy = nullptr;
    vp_check(vpc, vpSetVolumeSize(vpc, v.nx, v.ny, v.nz), "vpSetVolumeSize");
    vp_check(vpc, vpSetVoxelSize(vpc, sizeof(RawVoxel), 3, 2, 2), "vpSetVoxelSize");
    vp_check(vpc, vpSetVoxelField(vpc, 0, sizeof(short), vpFieldOffset(dummy, normal), VP_NORM_MAX),
             "field");
    vp_check(vpc, vpSetVoxelField(vpc, 1, 1, vpFieldOffset(dummy, density), 255), "field");
    vp_check(vpc, vpSetVoxelField(vpc, 2, 1, vpFieldOffset(dummy, gradient), VP_GRAD_MAX), "field");
    voxels.resize(v.voxel_count());
    density.resize(v.voxel_count());
    for (size_t i = 0; i < density.size(); ++i) density[i] = static_cast<unsigned char>(v.data[i]);
    vp_check(
        vpc,
        vpSetRawVoxels(vpc, voxels.data(), static_cast<int>(voxels.size() * sizeof(RawVoxel)),
                       sizeof(RawVoxel), v.nx * sizeof(RawVoxel), v.nx * v.ny * sizeof(RawVoxel)),
        "vpSetRawVoxels");
    const auto t0 = Clock::now();
    vp_check(vpc, vpVolumeNormals(vpc, density.data(), static_cast<int>(density.size()), 1, 2, 0),
             "vpVolumeNormals");
    int dx[] = {0, 24, 255};
    float dy[] = {0.0f, 1.0f, 1.0f};
    int gx[] = {0, 5, 20, 221};
    float gy[] = {0.0f, 0.0f, 1.0f, 1.0f};
    vpRamp(density_ramp.data(), sizeof(float), 3, dx, dy);
    vpRamp(gradient_ramp.data(), sizeof(float), 4, gx, gy);
    vp_check(vpc,
             vpSetClassifierTable(vpc, 0, 1, density_ramp.data(),
                                  static_cast<int>(density_ramp.size() * sizeof(float))),
             "table");
    vp_check(vpc,
             vpSetClassifierTable(vpc, 1, 2, gradient_ramp.data(),
                                  static_cast<int>(gradient_ramp.size() * sizeof(float))),
             "table");
    vp_check(vpc, vpSetd(vpc, VP_MIN_VOXEL_OPACITY, 0.05), "min opacity");
    vp_check(vpc, vpClassifyVolume(vpc), "vpClassifyVolume");
    classify_s = seconds_since(t0);
    vp_check(vpc,
             vpSetLookupShader(vpc, 1, 1, 0, shade_table.data(),
                               static_cast<int>(shade_table.size() * sizeof(float)), 0, nullptr, 0),
             "shader");
    vpSetMaterial(vpc, VP_MATERIAL0, VP_AMBIENT, VP_BOTH_SIDES, 0.18, 0.18, 0.18);
    vpSetMaterial(vpc, VP_MATERIAL0, VP_DIFFUSE, VP_BOTH_SIDES, 0.35, 0.35, 0.35);
    vpSetMaterial(vpc, VP_MATERIAL0, VP_SPECULAR, VP_BOTH_SIDES, 0.39, 0.39, 0.39);
    vpSetMaterial(vpc, VP_MATERIAL0, VP_SHINYNESS, VP_BOTH_SIDES, 10.0, 0.0, 0.0);
    vpCurrentMatrix(vpc, VP_MODEL);
    vpIdentityMatrix(vpc);
    vpSetLight(vpc, VP_LIGHT0, VP_DIRECTION, 0.3, 0.3, 1.0);
    vpSetLight(vpc, VP_LIGHT0, VP_COLOR, 1.0, 1.0, 1.0);
    vpEnable(vpc, VP_LIGHT0, 1);
    vpEnable(vpc, VP_DEPTH_CUE, 0);
    vpSeti(vpc, VP_CONCAT_MODE, VP_CONCAT_LEFT);
    vpCurrentMatrix(vpc, VP_PROJECT);
    vpIdentityMatrix(vpc);
    vpWindow(vpc, VP_PARALLEL, -0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
    vpCurrentMatrix(vpc, VP_MODEL);
    vp_check(vpc, vpSetImage(vpc, image.data(), kImage, kImage, kImage, VP_LUMINANCE),
             "vpSetImage");
    vp_check(vpc, vpSetd(vpc, VP_MAX_RAY_OPACITY, 0.95), "max ray opacity");
  }
  ~VolPackRenderer() { vpDestroyContext(vpc); }

  // VolPack's angle conventions relative to ours, found once by matching images.
  int yaw_sign = 1, pitch_sign = 1;

  void render(const ViewParams& view) {
    vpIdentityMatrix(vpc);
    vpRotate(vpc, VP_Y_AXIS, yaw_sign * view.yaw_deg);
    vpRotate(vpc, VP_X_AXIS, pitch_sign * view.pitch_deg);
    vp_check(vpc, vpShadeTable(vpc), "vpShadeTable");
    vp_check(vpc, vpRenderClassifiedVolume(vpc), "vpRenderClassifiedVolume");
  }

  // The grey image as premultiplied RGBA (alpha: grey itself, over black), flipped by `flip`
  // (bit 0: left-right, bit 1: top-bottom).
  ImageRgba8 rgba(int flip) const {
    ImageRgba8 out(kImage, kImage);
    for (int y = 0; y < kImage; ++y)
      for (int x = 0; x < kImage; ++x) {
        const int sx = (flip & 1) ? kImage - 1 - x : x;
        const int sy = (flip & 2) ? kImage - 1 - y : y;
        const uint32_t g = image[static_cast<size_t>(sy) * kImage + sx];
        out.at(x, y) = pack_rgba8(g, g, g, 255);
      }
    return out;
  }
};

// The same volume and classification for us; the zoom makes our framing VolPack's
// (the longest side of the volume spans the image width).
ViewParams our_view(const Volume& v, double yaw, double pitch) {
  const glm::dvec3 sp = normalized_spacing(v.spacing);
  const glm::dvec3 size = glm::dvec3(v.dims()) * sp;
  const double diag = glm::length((glm::dvec3(v.dims()) + 1.0) * sp);
  return ViewParams{yaw, pitch, diag / std::max(size.x, std::max(size.y, size.z))};
}

ImageRgba8 opaque(const ImageRgba8& img) {
  ImageRgba8 o = img;
  for (auto& p : o.px) p = (p & 0x00ffffffu) | 0xff000000u;
  return o;
}

// render_final's path (Over) with the renderer's and the warp's vector code on (simd) or
// off (the scalar reference), so that both are timed in the same run.
ImageRgba8 our_frame(const PreparedScene& s, const ViewParams& v, const RenderSettings& rs,
                     bool simd) {
  const FrameGeometry g = factorize(s, v, rs);
  ShearWarpOptions o = shear_warp_options(rs, s);
  o.simd = simd;
  if (rs.mode == RenderMode::Float) {
    RowSpans spans;
    const ImageRgbaF sbp = render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, o,
                                            nullptr, &spans);
    return warp_to_final_rgba8(sbp, g, rs.image_width, rs.image_height, rs.threads, o.pool, simd,
                               &spans);
  }
  return warp_to_final(render_sbp(s.classified, g, whole_volume(g.dims), s.shading, o), g,
                       rs.image_width, rs.image_height, rs.threads, o.pool, simd);
}

// Part 2's volume: every voxel slightly opaque, so nothing is skipped and no ray ends.
constexpr int kBigN = 256;
constexpr double kBigSamples = static_cast<double>(kBigN) * kBigN * kBigN;  // a render's
PreparedScene big_scene(const RenderSettings& rs) {
  Volume big(kBigN, kBigN, kBigN, 8);
  for (int z = 0; z < kBigN; ++z)
    for (int y = 0; y < kBigN; ++y)
      for (int x = 0; x < kBigN; ++x)
        big.at(x, y, z) =
            static_cast<uint16_t>(128 + 100 * std::sin(x * 0.05) * std::cos(y * 0.07 + z * 0.03));
  const TransferFunction tf =
      make_piecewise_linear({{0.0, {0.8, 0.7, 0.6, 0.001}}, {1.0, {1.0, 1.0, 1.0, 0.003}}});
  return prepare_scene(std::move(big), tf, rs);
}

// --profile: only our renders of one case, for valgrind --tool=callgrind (no VolPack, no
// matching, no reference): brain (float) or brain-fixed renders the N views R times,
// big renders part 2's frame R times; big-sbp renders part 2's SBP alone R times (what its
// aim line times) and prints the median and best wall time of a render and its median CPU
// time (the process's, all threads), which a loaded machine disturbs less than wall time.
// --hash: an FNV-1a hash of the first round's frames, printed, so that a change meant to
// keep every pixel can be checked against the binary before it.
uint64_t fnv1a(uint64_t h, const ImageRgba8& img) {
  const auto* p = reinterpret_cast<const unsigned char*>(img.px.data());
  for (size_t i = 0; i < img.px.size() * sizeof(img.px[0]); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// view k of the brain profiles' orbit of n views
ViewParams profile_view(const PreparedScene& s, int k, int n) {
  return our_view(s.volume, 130.0 + 360.0 * k / n, -15.0);
}

// --profile brain-steps: a float brainsmall frame's two steps timed apart, to see where a
// second thread gains or loses. Each frame: the SBP render on the run's threads; then the
// warp right after it, on the run's threads (even frames) or on one (odd frames); then the
// warp of the same SBP again at once, on the run's threads. Medians over all frames.
int brain_steps(const PreparedScene& s, int frames, int rounds, const RenderSettings& rs,
                bool simd) {
  std::vector<double> render, warp_after, warp1_after, warp_again;
  for (int r = 0; r < rounds; ++r)
    for (int k = 0; k < frames; ++k) {
      const FrameGeometry g = factorize(s, profile_view(s, k, frames), rs);
      ShearWarpOptions o = shear_warp_options(rs, s);
      o.simd = simd;
      RowSpans spans;
      auto t0 = Clock::now();
      const ImageRgbaF sbp =
          render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, o, nullptr, &spans);
      render.push_back(seconds_since(t0));
      const bool one = (r * frames + k) % 2 == 1;
      t0 = Clock::now();
      (void)warp_to_final_rgba8(sbp, g, rs.image_width, rs.image_height, one ? 1 : rs.threads,
                                one ? nullptr : o.pool, simd, &spans);
      (one ? warp1_after : warp_after).push_back(seconds_since(t0));
      t0 = Clock::now();
      (void)warp_to_final_rgba8(sbp, g, rs.image_width, rs.image_height, rs.threads, o.pool, simd,
                                &spans);
      warp_again.push_back(seconds_since(t0));
    }
  const auto median_us = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2] * 1e6;
  };
  std::printf(
      "brain-steps: %zu frames on %d threads, medians: SBP render %.1f us; the warp right after "
      "it %.1f us on %d threads, %.1f us on 1; the same warp again at once %.1f us\n",
      render.size(), resolve_threads(rs.threads), median_us(render), median_us(warp_after),
      resolve_threads(rs.threads), median_us(warp1_after), median_us(warp_again));
  return 0;
}

int run_profile(const std::string& what, int frames, int rounds, int threads, bool simd,
                bool hash) {
  uint64_t h = 14695981039346656037ull;
  auto frame = [&](int r, const PreparedScene& s, const ViewParams& v, const RenderSettings& rs) {
    const ImageRgba8 img = our_frame(s, v, rs, simd);
    if (hash && r == 0) h = fnv1a(h, img);
  };
  auto done = [&] {
    if (hash) std::printf("%s: frames' FNV-1a hash %016llx\n", what.c_str(),
                          static_cast<unsigned long long>(h));
    return 0;
  };
  RenderSettings rs;
  rs.image_width = rs.image_height = kImage;
  rs.early_termination = 0.95;
  rs.threads = threads;
  if (what == "big") {
    rs.early_termination = 1.0;
    const PreparedScene s = big_scene(rs);
    for (int r = 0; r < rounds; ++r) frame(r, s, ViewParams{20.0, 10.0}, rs);
    return done();
  }
  if (what == "big-sbp") {
    rs.early_termination = 1.0;
    const PreparedScene s = big_scene(rs);
    const FrameGeometry g = factorize(s, ViewParams{20.0, 10.0}, rs);
    std::vector<double> wall, cpu;
    for (int r = 0; r < rounds; ++r) {
      ShearWarpOptions o = shear_warp_options(rs, s);
      o.simd = simd;
      const double c0 = process_cpu_seconds();
      const auto t0 = Clock::now();
      (void)render_sbp_float(s.classified, g, whole_volume(g.dims), s.shading, o);
      wall.push_back(seconds_since(t0));
      cpu.push_back(process_cpu_seconds() - c0);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    const size_t mid = wall.size() / 2;
    std::printf(
        "big-sbp: %d renders on %d threads: median %.2f ms = %.0f M samples/s, best %.2f ms = "
        "%.0f M samples/s, CPU time median %.2f ms\n",
        rounds, resolve_threads(threads), wall[mid] * 1e3, kBigSamples / wall[mid] / 1e6,
        wall[0] * 1e3, kBigSamples / wall[0] / 1e6, cpu[mid] * 1e3);
    return 0;
  }
  if (what == "brain-fixed") rs.mode = RenderMode::Fixed;
  PreparedScene s = prepare_scene(load_volume(kBrain), default_transfer_function("brainsmall"), rs);
  s.shading = volpack_example_shading();
  if (what == "brain-steps") return brain_steps(s, frames, rounds, rs, simd);
  for (int r = 0; r < rounds; ++r)
    for (int k = 0; k < frames; ++k)
      frame(r, s, profile_view(s, k, frames), rs);
  return done();
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 36, rounds = 3, threads = 0;
  std::string out_dir, profile;
  bool scalar = false, hash = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--frames")
      frames = std::stoi(next());
    else if (a == "--rounds")
      rounds = std::stoi(next());
    else if (a == "--threads")
      threads = std::stoi(next());
    else if (a == "--out")
      out_dir = next();
    else if (a == "--profile")
      profile = next();
    else if (a == "--scalar")
      scalar = true;
    else if (a == "--hash")
      hash = true;
    else {
      std::fprintf(stderr,
                   "usage: bench_volpack [--frames N] [--rounds R] [--threads T] [--out DIR]\n"
                   "                     [--profile brain|brain-fixed|brain-steps|big|big-sbp [--scalar] [--hash]]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  if (!profile.empty() && profile != "brain" && profile != "brain-fixed" &&
      profile != "brain-steps" && profile != "big" && profile != "big-sbp") {
    std::fprintf(stderr,
                 "bench_volpack: --profile takes brain, brain-fixed, brain-steps, big or big-sbp, "
                 "not %s\n",
                 profile.c_str());
    return 2;
  }
  if ((profile == "big-sbp" || profile == "brain-steps") && (rounds < 1 || hash)) {
    std::fprintf(stderr, "bench_volpack: --profile %s needs --rounds 1 or more, and no --hash\n",
                 profile.c_str());
    return 2;
  }
  try {
    if (!profile.empty()) return run_profile(profile, frames, rounds, threads, !scalar, hash);
    if (!out_dir.empty()) std::filesystem::create_directories(out_dir);
    const Volume brain = load_volume(kBrain);
    std::printf(
        "bench_volpack: %s %dx%dx%d, image %dx%d, %d views, best of %d rounds, %d threads\n",
        kBrain, brain.nx, brain.ny, brain.nz, kImage, kImage, frames, rounds,
        resolve_threads(threads));

    VolPackRenderer vp(brain);
    RenderSettings rs;
    rs.image_width = rs.image_height = kImage;
    rs.early_termination = 0.95;
    rs.threads = threads;
    // Match VolPack's conventions once, on view 0, against the reference: angle signs,
    // image flips, and whether VolPack keeps the volume's aspect or fits each axis to its
    // unit cube (then a z voxel is 128/84 long).
    int flip = 0;
    bool unit_cube = false;
    // both aspects classified once; the matched one is the scene ours renders
    std::vector<PreparedScene> candidates;
    double classify_s[2] = {0.0, 0.0};
    {
      double best = -1.0;
      int best_ys = 1, best_ps = 1;
      for (bool cube : {false, true}) {
        Volume b = brain;
        if (cube) b.spacing = glm::dvec3(1.0, 1.0, static_cast<double>(b.nx) / b.nz);
        const auto t0 = Clock::now();
        candidates.push_back(prepare_scene(b, default_transfer_function("brainsmall"), rs));
        classify_s[cube] = seconds_since(t0);
        PreparedScene& s = candidates.back();
        s.shading = volpack_example_shading();
        const ImageRgba8 ref = opaque(reference_image(s, our_view(s.volume, 130.0, -15.0), rs));
        for (int ys : {1, -1})
          for (int ps : {1, -1}) {
            vp.yaw_sign = ys;
            vp.pitch_sign = ps;
            vp.render(ViewParams{130.0, -15.0});
            for (int f = 0; f < 4; ++f) {
              const double p = psnr(vp.rgba(f), ref);
              if (p > best) {
                best = p;
                flip = f;
                unit_cube = cube;
                best_ys = ys;
                best_ps = ps;
              }
            }
          }
      }
      vp.yaw_sign = best_ys;
      vp.pitch_sign = best_ps;
    }
    std::printf(
        "VolPack conventions matched on view 0: yaw sign %+d, pitch sign %+d, flip %d, %s\n",
        vp.yaw_sign, vp.pitch_sign, flip,
        unit_cube ? "each axis fitted to the unit cube" : "aspect kept");
    PreparedScene scene = std::move(candidates[unit_cube]);
    candidates.clear();
    const Volume& ours_volume = scene.volume;
    const double our_classify = classify_s[unit_cube];

    // Then the framing: VolPack's voxel-corner or voxel-centre extent and pixel-centre
    // conventions differ from ours by a fraction of a pixel; climb from (zoom 1, pan 0) on
    // a lattice of zoom and pan steps, with our own (fast) render on view 0 against
    // VolPack's image, to where no neighbour matches better (no fixed grid whose edge could
    // stop the search short).
    double zoom_scale = 1.0, pan_x = 0.0, pan_y = 0.0;
    {
      vp.render(ViewParams{130.0, -15.0});
      const ImageRgba8 target = vp.rgba(flip);
      auto match = [&](double zs, double px, double py) {
        ViewParams v = our_view(ours_volume, 130.0, -15.0);
        v.zoom *= zs;
        v.pan_x = px;
        v.pan_y = py;
        return psnr(opaque(render_final(scene, v, rs)), target);
      };
      constexpr double kZoomStep = 0.0075, kPanStep = 0.5;
      double best = match(zoom_scale, pan_x, pan_y);
      for (int step = 0; step < 200; ++step) {
        double bz = zoom_scale, bx = pan_x, by = pan_y, bp = best;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
              if (dz == 0 && dx == 0 && dy == 0) continue;
              const double z = zoom_scale + dz * kZoomStep, x = pan_x + dx * kPanStep,
                           y = pan_y + dy * kPanStep;
              const double p = match(z, x, y);
              if (p > bp) {
                bp = p;
                bz = z;
                bx = x;
                by = y;
              }
            }
        if (bp <= best) break;
        best = bp;
        zoom_scale = bz;
        pan_x = bx;
        pan_y = by;
      }
    }
    std::printf("framing matched on view 0: zoom x %.4f, pan (%.1f, %.1f) pixels\n", zoom_scale,
                pan_x, pan_y);
    std::vector<ViewParams> views;
    for (int k = 0; k < frames; ++k) {
      ViewParams v = our_view(ours_volume, 130.0 + 360.0 * k / frames, -15.0);
      v.zoom *= zoom_scale;
      v.pan_x = pan_x;
      v.pan_y = pan_y;
      views.push_back(v);
    }

    // Wall time (frames/s, best round) and process CPU time per frame (best round: less
    // sensitive to other jobs on a shared machine; with 2 threads it adds both threads).
    struct Timing {
      double wall = 1e30, cpu = 1e30;
    };
    auto timed = [&](Timing& t, const auto& body) {
      const double c0 = process_cpu_seconds();
      const auto w0 = Clock::now();
      for (const auto& v : views) body(v);
      t.wall = std::min(t.wall, seconds_since(w0));
      t.cpu = std::min(t.cpu, process_cpu_seconds() - c0);
    };
    RenderSettings one = rs;
    one.threads = 1;
    RenderSettings fx = rs;
    fx.mode = RenderMode::Fixed;
    Timing tv, to, t1, tfx, tos, tfxs;
    for (int r = 0; r < rounds; ++r) {
      timed(tv, [&](const ViewParams& v) { vp.render(v); });
      timed(to, [&](const ViewParams& v) { (void)our_frame(scene, v, rs, true); });
      timed(t1, [&](const ViewParams& v) { (void)our_frame(scene, v, one, true); });
      timed(tfx, [&](const ViewParams& v) { (void)our_frame(scene, v, fx, true); });
      timed(tos, [&](const ViewParams& v) { (void)our_frame(scene, v, rs, false); });
      timed(tfxs, [&](const ViewParams& v) { (void)our_frame(scene, v, fx, false); });
    }
    const double vp_fps = frames / tv.wall;
    std::printf("classification (once): VolPack %.3f s, ours %.3f s\n", vp.classify_s,
                our_classify);
    auto line = [&](const char* what, const Timing& t) {
      std::printf("%-34s %8.1f frames/s (ratio to VolPack %.2f), CPU %.2f ms/frame (ratio %.2f)\n",
                  what, frames / t.wall, (frames / t.wall) / vp_fps, t.cpu / frames * 1e3,
                  tv.cpu / t.cpu);
    };
    line("VolPack (classified, RLE, 1 thread)", tv);
    const std::string n_threads = std::to_string(resolve_threads(threads)) + " threads";
    line(("ours, float, " + n_threads).c_str(), to);
    line("ours, float, 1 thread", t1);
    line(("ours, fixed, " + n_threads).c_str(), tfx);
    line(("ours, float, scalar, " + n_threads).c_str(), tos);
    line(("ours, fixed, scalar, " + n_threads).c_str(), tfxs);

    // accuracy against the float64 reference (grey, over black)
    double sum_ours = 0, sum_vp = 0, min_ours = 1e9, min_vp = 1e9;
    const int step = std::max(1, frames / 12);
    int n = 0, differ = 0;  // views whose vector-code frame is not the scalar one's
    for (int k = 0; k < frames; k += step) {
      const ImageRgba8 ref = opaque(reference_image(scene, views[k], rs));
      const ImageRgba8 fast = our_frame(scene, views[k], rs, true);
      differ += fast.px != our_frame(scene, views[k], rs, false).px;
      differ += our_frame(scene, views[k], fx, true).px != our_frame(scene, views[k], fx, false).px;
      const ImageRgba8 ours = opaque(fast);
      vp.render(views[k]);
      const ImageRgba8 vpi = vp.rgba(flip);
      const double po = psnr(ours, ref), pv = psnr(vpi, ref);
      sum_ours += po;
      sum_vp += pv;
      min_ours = std::min(min_ours, po);
      min_vp = std::min(min_vp, pv);
      ++n;
      if (!out_dir.empty() && k == 0) {
        write_png_over_black(ours, out_dir + "/brainsmall_ours.png");
        write_png_over_black(vpi, out_dir + "/brainsmall_volpack.png");
        write_png_over_black(ref, out_dir + "/brainsmall_reference.png");
      }
    }
    std::printf(
        "PSNR vs float64 reference over %d views (mean / worst): ours %.2f / %.2f dB, VolPack %.2f "
        "/ %.2f dB\n",
        n, sum_ours / n, min_ours, sum_vp / n, min_vp);
    std::printf(
        "vector code against the scalar reference: %d of %d frames differ (float and fixed)\n",
        differ, 2 * n);
    // The aim (issue 15), judged on this run: at least twice VolPack's frames/s with an
    // image no worse against the reference, ours at its fastest float setting (all threads
    // or one: on a shared machine the second core is not always free); per core for the
    // record.
    const bool one_faster = t1.wall < to.wall;
    const double ratio = (frames / std::min(to.wall, t1.wall)) / vp_fps, per_core = tv.cpu / t1.cpu;
    const bool met = ratio >= 2.0 && sum_ours >= sum_vp;
    const double trip = core_round_trip_ns();
    if (trip > 0)
      std::printf("the two-thread figure's machine: a cache line's round trip between two cores "
                  "%.0f ns (pinned ping-pong, median)\n", trip);
    std::printf(
        "aim (ours >= 2 x VolPack in frames/s, image no worse): %s: %.2f x VolPack's frames/s "
        "(float, %s), %.2f x per core (CPU time, 1 thread); %.1f dB against VolPack's %.1f dB; "
        "fixed mode %.2f x\n",
        met ? "met" : "NOT met", ratio, one_faster ? "1 thread" : n_threads.c_str(), per_core,
        sum_ours / n, sum_vp / n, (frames / tfx.wall) / vp_fps);
    // Fixed mode (the VolumePro's widths) at no less than VolPack's frames/s.
    const double fixed_ratio = (frames / tfx.wall) / vp_fps;
    std::printf("aim (fixed mode >= VolPack in frames/s): %s: %.2f x (%s), %.2f x in CPU time\n",
                fixed_ratio >= 1.0 ? "met" : "NOT met", fixed_ratio, n_threads.c_str(),
                tv.cpu / tfx.cpu);

    // Part 2: 256^3 with nothing to skip
    RenderSettings bs = rs;
    bs.early_termination = 1.0;
    auto t0 = Clock::now();
    const PreparedScene bigscene = big_scene(bs);
    const double big_prep = seconds_since(t0);
    const ViewParams bview{20.0, 10.0};
    const FrameGeometry g = factorize(bigscene, bview, bs);
    double best_sbp = 1e30, best_sbp_scalar = 1e30, best_frame = 1e30;
    for (int r = 0; r < std::max(2, rounds); ++r) {
      for (bool simd : {true, false}) {
        ShearWarpOptions o = shear_warp_options(bs, bigscene);
        o.simd = simd;
        t0 = Clock::now();
        const ImageRgbaF sbp =
            render_sbp_float(bigscene.classified, g, whole_volume(g.dims), bigscene.shading, o);
        double& best = simd ? best_sbp : best_sbp_scalar;
        best = std::min(best, seconds_since(t0));
      }
      t0 = Clock::now();
      (void)our_frame(bigscene, bview, bs, true);
      best_frame = std::min(best_frame, seconds_since(t0));
    }
    const double samples = kBigSamples;
    std::printf(
        "256^3, nothing to skip (classification %.2f s once): SBP render %.1f ms = %.0f M "
        "samples/s (%.2f x VolumePro 500's 500 M samples/s; scalar %.0f M), full frame %.1f ms "
        "= %.1f frames/s (VolumePro: 30)\n",
        big_prep, best_sbp * 1e3, samples / best_sbp / 1e6, samples / best_sbp / 500e6,
        samples / best_sbp_scalar / 1e6, best_frame * 1e3, 1.0 / best_frame);
    // The second aim: 256^3 with nothing to skip at 1 G samples/s on 2 cores, twice the
    // VolumePro 500's 500 M.
    const double rate = samples / best_sbp;
    std::printf(
        "aim (256^3, nothing to skip, >= 1 G samples/s on %d threads): %s: %.0f M samples/s "
        "(VolumePro 500: 500 M)\n",
        resolve_threads(threads), rate >= 1e9 ? "met" : "NOT met", rate / 1e6);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_volpack: %s\n", e.what());
    return 1;
  }
  return 0;
}
