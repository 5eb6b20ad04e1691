// Isosurfaces (Composite::Iso, shear_warp_renderer.h): each node's base plane holds, per
// ray, the first sample front to back whose classified opacity reaches iso_threshold (its
// colour, opaque, and its depth, iso_depth), and the planes are z-composited as the boards'
// golden::BlendOp::kDepth does (compose_isos; Lightning-2's and IceT's Z-buffer mode).
//
// Asserted:
// - Partition: 1, 2 and 3 slabs, 2, 7, 8 and 12 bricks z-composited equal the one-volume plane bit
//   for bit, colour and depth, float and fixed mode, supersampling 1 and 2, at pitch 45 and
//   several yaws, on the phantom and on brainsmall.den. Reason: the sample of the ray's
//   first hit belongs to exactly one node and is that node's own first hit, and every
//   other node's hit lies behind it.
// - Ties: no two nodes' planes hold the same finite depth at a pixel (one sample plane,
//   one owner), so any order of composition gives the same plane; the tie rule itself
//   (the earlier plane in the order wins) on planes made to tie.
// - Reference: the base plane against the float64 reference's (same samples, exact
//   arithmetic) and the final image against the reference image, at measured bounds.
// - A slab's closed form (depth and colour), rays without a hit (0 / kIsoFar), the
//   threshold moves the surface, and switches (skipping, early termination, threads,
//   vector code) that must not change the image.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <random>

#include "scene_render.h"

using namespace sepia;

namespace {

const char* kBrainsmall = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";

const PreparedScene& phantom_scene() {
  static const PreparedScene s = prepare_builtin_scene("phantom", 48, RenderSettings{});
  return s;
}

const PreparedScene& brain_scene() {
  static const PreparedScene s = [] {
    RenderSettings rs;
    return prepare_scene(load_volume(kBrainsmall), default_transfer_function("brainsmall"), rs);
  }();
  return s;
}

const char* name(RenderMode m) { return m == RenderMode::Float ? "float" : "fixed"; }

IsoPlane whole_iso(const PreparedScene& scene, const FrameGeometry& g, const RenderSettings& rs) {
  RenderSettings r = rs;
  r.composite = Composite::Iso;
  IsoPlane p;
  p.rgba = render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading,
                      shear_warp_options(r), &p.depth);
  return p;
}

size_t hits(const IsoPlane& p) {
  return static_cast<size_t>(
      std::count_if(p.depth.begin(), p.depth.end(), [](uint32_t d) { return d != kIsoFar; }));
}

// Pixels where two nodes' planes hold the same finite depth (where the tie rule would
// decide between two hits).
size_t finite_ties(const std::vector<IsoPlane>& planes) {
  size_t ties = 0;
  for (size_t i = 0; i < planes[0].depth.size(); ++i) {
    std::vector<uint32_t> d;
    for (const IsoPlane& p : planes)
      if (p.depth[i] != kIsoFar) d.push_back(p.depth[i]);
    std::sort(d.begin(), d.end());
    ties += std::adjacent_find(d.begin(), d.end()) != d.end() ? 1 : 0;
  }
  return ties;
}

// Every pixel is either a hit (opaque, finite depth) or none (0, kIsoFar).
bool well_formed(const IsoPlane& p) {
  for (size_t i = 0; i < p.depth.size(); ++i) {
    const bool hit = p.depth[i] != kIsoFar;
    if (hit ? channel8(p.rgba.px[i], 3) != 255 : p.rgba.px[i] != 0u) return false;
  }
  return p.depth.size() == p.rgba.px.size();
}

void check_partitions(const PreparedScene& scene, const ViewParams& view, const RenderSettings& rs,
                      const char* what) {
  const FrameGeometry g = factorize(scene, view, rs);
  const IsoPlane whole = whole_iso(scene, g, rs);
  INFO(what << " " << name(rs.mode) << " ss " << rs.supersample << " view " << view.yaw_deg << ","
            << view.pitch_deg << ": hits " << hits(whole) << " of " << whole.depth.size());
  REQUIRE(hits(whole) > whole.depth.size() / 20);  // the test sees a surface
  REQUIRE(hits(whole) < whole.depth.size());       // and rays without one
  CHECK(well_formed(whole));
  const PartitionSpec specs[] = {{PartitionKind::Slabs, 1},  {PartitionKind::Slabs, 2},
                                 {PartitionKind::Slabs, 3},  {PartitionKind::Bricks, 2},
                                 {PartitionKind::Bricks, 7}, {PartitionKind::Bricks, 8},
                                 {PartitionKind::Bricks, 12}};
  for (const PartitionSpec& spec : specs) {
    const int n = spec.nodes;
    const Partition p = make_partition(scene.volume.dims(), spec);
    const std::vector<int> order = visibility_order(p, g);
    const std::vector<IsoPlane> planes = render_node_isos(scene, g, p, rs);
    REQUIRE(planes.size() == static_cast<size_t>(n));
    INFO(to_string(spec.kind) << " " << n);
    const IsoPlane z = compose_isos(planes, order);
    CHECK(z.rgba.width == whole.rgba.width);
    CHECK(z.rgba.height == whole.rgba.height);
    CHECK(z.depth == whole.depth);
    CHECK(z.rgba.px == whole.rgba.px);
    CHECK(finite_ties(planes) == 0);
    // the reverse of the visibility order: the same (no ties between hits)
    const std::vector<int> reversed(order.rbegin(), order.rend());
    CHECK(compose_isos(planes, reversed).rgba.px == whole.rgba.px);
    if (n > 1) {
      // a node's plane alone is not the answer: composition does work
      size_t partial = 0;
      for (const IsoPlane& pl : planes) partial += pl.depth == whole.depth ? 0 : 1;
      CHECK(partial >= planes.size() - 1);
    }
  }
}

}  // namespace

TEST_CASE("iso: N nodes z-composited equal 1 node bit for bit, phantom", "[iso]") {
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
    for (int ss : {1, 2}) {
      RenderSettings rs;
      rs.mode = mode;
      rs.composite = Composite::Iso;
      rs.supersample = ss;
      for (const ViewParams& view : {ViewParams{30, 45}, ViewParams{110, 45}, ViewParams{200, 45},
                                     ViewParams{315.3, 44.7}, ViewParams{44.6, 5}}) {
        if (ss == 2 && view.yaw_deg > 100) continue;  // supersampling: fewer views (time)
        check_partitions(phantom_scene(), view, rs, "phantom");
      }
    }
}

TEST_CASE("iso: N nodes z-composited equal 1 node bit for bit, brainsmall.den at pitch 45",
          "[iso]") {
  REQUIRE(std::filesystem::exists(kBrainsmall));
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    RenderSettings rs;
    rs.image_width = rs.image_height = 128;
    rs.mode = mode;
    rs.composite = Composite::Iso;
    for (const ViewParams& view : {ViewParams{30, 45}, ViewParams{-60, 45}, ViewParams{150, 45}})
      check_partitions(brain_scene(), view, rs, "brainsmall");
  }
}

TEST_CASE("iso: any order of composition gives the same plane, the tie rule", "[iso]") {
  const PreparedScene& scene = phantom_scene();
  std::mt19937 rng(11);
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    RenderSettings rs;
    rs.mode = mode;
    rs.composite = Composite::Iso;
    const FrameGeometry g = factorize(scene, {60, 45}, rs);
    const Partition p = make_partition(scene.volume.dims(), {PartitionKind::Bricks, 7});
    const auto planes = render_node_isos(scene, g, p, rs);
    const IsoPlane first = compose_isos(planes, visibility_order(p, g));
    // render_node_isos renders iso whatever rs.composite says
    RenderSettings over = rs;
    over.composite = Composite::Over;
    const IsoPlane from_over = compose_isos(render_node_isos(scene, g, p, over), {});
    CHECK(from_over.depth == first.depth);
    CHECK(from_over.rgba.px == first.rgba.px);
    std::vector<int> perm(planes.size());
    for (size_t n = 0; n < perm.size(); ++n) perm[n] = static_cast<int>(n);
    for (int t = 0; t < 20; ++t) {
      std::shuffle(perm.begin(), perm.end(), rng);
      INFO(name(mode) << " permutation " << t);
      const IsoPlane z = compose_isos(planes, perm);
      CHECK(z.rgba.px == first.rgba.px);
      CHECK(z.depth == first.depth);
    }
  }
  // The tie rule, on planes made to tie: equal depths, different colours. The plane
  // earlier in the order (src) wins; a nearer plane wins whatever the order; without hits
  // the result is 0 at kIsoFar.
  IsoPlane a, b, far;
  a.rgba = ImageRgba8(2, 1, pack_rgba8(255, 0, 0, 255));
  a.depth = {100, 100};
  b.rgba = ImageRgba8(2, 1, pack_rgba8(0, 0, 255, 255));
  b.depth = {100, 99};
  far.rgba = ImageRgba8(2, 1, 0u);
  far.depth = {kIsoFar, kIsoFar};
  const std::vector<IsoPlane> tie{a, b, far};
  const IsoPlane ab = compose_isos(tie, {0, 1, 2}), ba = compose_isos(tie, {2, 1, 0});
  CHECK(ab.rgba.px[0] == a.rgba.px[0]);  // tie: a first, a wins
  CHECK(ba.rgba.px[0] == b.rgba.px[0]);  // tie: b first, b wins
  CHECK(ab.depth[0] == 100u);
  CHECK(ab.rgba.px[1] == b.rgba.px[1]);  // b nearer
  CHECK(ba.rgba.px[1] == b.rgba.px[1]);
  CHECK(ab.depth[1] == 99u);
  CHECK(ba.depth[1] == 99u);
  const IsoPlane none = compose_isos({far, far}, {});
  CHECK(none.rgba.px == std::vector<uint32_t>{0u, 0u});
  CHECK(none.depth == std::vector<uint32_t>{kIsoFar, kIsoFar});
  CHECK(board_op(Composite::Iso) == golden::BlendOp::kDepth);
  CHECK(parse_composite("iso") == Composite::Iso);
  CHECK(std::string(to_string(Composite::Iso)) == "iso");
  CHECK_THROWS_AS(compose_isos({}, {}), std::invalid_argument);
  CHECK_THROWS_AS(compose_isos(tie, {0, 3}), std::invalid_argument);
  IsoPlane small;
  small.rgba = ImageRgba8(1, 1);
  small.depth = {kIsoFar};
  CHECK_THROWS_AS(compose_isos({a, small}, {}), std::invalid_argument);
  CHECK_THROWS_AS(compose_sbps({a.rgba, b.rgba}, {}, Composite::Iso), std::invalid_argument);
}

TEST_CASE("iso: a slab's closed form, depth and colour", "[iso][reference]") {
  // 16^3, scalar 1 in slices z = 5..10, 0 elsewhere; opacity 0.5 at scalar 1, colour
  // (1, 0.5, 0.25), shading off; threshold 0.3. Straight along z, the central ray's
  // samples are the slices; with supersampling 2 the planes between slices 4 and 5 (and 10
  // and 11) are 0.25, below the threshold. So the hit is slice 5 (front at low z) or 10,
  // and the depth counts the planes before it front to back: planes start at k = -1 for
  // increasing k (depth 6 s), at k = 16 - 1 / s for decreasing k (depth 6 s - 1).
  Volume v(16, 16, 16, 8);
  for (int z = 5; z <= 10; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) v.at(x, y, z) = 255;
  RenderSettings rs;
  rs.shading = false;
  rs.composite = Composite::Iso;
  rs.iso_threshold = 0.3;
  const PreparedScene s = prepare_scene(
      std::move(v),
      make_piecewise_linear({{0.0, {1.0, 0.5, 0.25, 0.0}}, {1.0, {1.0, 0.5, 0.25, 0.5}}}), rs);
  bool seen[2] = {false, false};
  for (double yaw : {0.0, 180.0})
    for (int ss : {1, 2})
      for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
        RenderSettings r = rs;
        r.supersample = ss;
        r.mode = mode;
        const FrameGeometry g = factorize(s, {yaw, 0.0}, r);
        REQUIRE(g.axis == 2);
        seen[g.k_increasing ? 1 : 0] = true;
        const IsoPlane p = whole_iso(s, g, r);
        const int u = static_cast<int>(std::lround(7.5 + g.trans_i));
        const int w = static_cast<int>(std::lround(7.5 + g.trans_j));
        INFO("yaw " << yaw << " ss " << ss << " " << name(mode) << " k_increasing "
                    << g.k_increasing);
        const uint32_t want = g.k_increasing ? 6u * ss : 6u * ss - 1u;
        CHECK(p.depth[static_cast<size_t>(w) * g.sbp_width + u] == want);
        CHECK(want == iso_depth(g, ss, g.k_increasing ? 5 * ss : 10 * ss));
        const uint32_t c = p.rgba.at(u, w);
        CHECK(channel8(c, 3) == 255);
        CHECK(channel8(c, 0) == 255);
        CHECK(std::abs(static_cast<int>(channel8(c, 1)) - 128) <= 1);
        CHECK(std::abs(static_cast<int>(channel8(c, 2)) - 64) <= 1);
        CHECK(p.rgba.at(0, 0) == 0u);  // the corner: no voxel, no hit
        CHECK(p.depth[0] == kIsoFar);
        // the reference's base plane: the same plane, the same depth
        ReferenceOptions ro;
        ro.composite = Composite::Iso;
        ro.iso_threshold = r.iso_threshold;
        ro.supersample = ss;
        std::vector<uint32_t> rd;
        const ImageRgbaF ref = reference_sbp(s.volume, s.tf, s.shading, g, ro, &rd);
        CHECK(rd[static_cast<size_t>(w) * g.sbp_width + u] == want);
        CHECK(ref.at(u, w).a == 1.0f);
        CHECK(ref.at(u, w).g == Approx(0.5).margin(1e-6));
      }
  CHECK(seen[0]);  // both directions along z were seen
  CHECK(seen[1]);
  ReferenceOptions ro;
  ro.composite = Composite::Iso;
  ro.iso_threshold = 0.3;
  const ImageRgbaF ref = reference_render(s.volume, s.tf, s.shading, {30.0, 20.0}, 64, 64, ro);
  CHECK(ref.at(32, 32) == glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
  CHECK(ref.at(0, 0) == glm::vec4(0.0f));  // a ray that misses the slab
}

TEST_CASE("iso: rays without a hit, and switches that must not change the image", "[iso]") {
  const PreparedScene& scene = phantom_scene();
  const ViewParams view{37, 45};
  for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed}) {
    INFO(name(mode));
    RenderSettings rs;
    rs.mode = mode;
    rs.composite = Composite::Iso;
    const FrameGeometry g = factorize(scene, view, rs);
    const IsoPlane base = whole_iso(scene, g, rs);
    REQUIRE(hits(base) > base.depth.size() / 20);
    CHECK(base.rgba.at(0, 0) == 0u);  // the SBP's corner sees no voxel
    CHECK(base.depth[0] == kIsoFar);
    CHECK(well_formed(base));
    CHECK(render_final(scene, view, rs).at(0, 0) == 0u);
    // above every opacity of the phantom (at most 0.6): no hit anywhere
    RenderSettings r = rs;
    r.iso_threshold = 0.9;
    const IsoPlane none = whole_iso(scene, g, r);
    CHECK(hits(none) == 0);
    CHECK(std::all_of(none.rgba.px.begin(), none.rgba.px.end(), [](uint32_t p) { return p == 0; }));
    for (int sw = 0; sw < 4; ++sw) {
      r = rs;
      if (sw == 0) r.early_termination = 1.0;  // iso ends its rays at the hit anyway
      if (sw == 1) r.early_termination = 0.3;
      if (sw == 2) r.empty_space_skipping = false;
      if (sw == 3) r.threads = 1;
      INFO("switch " << sw);
      const IsoPlane p = whole_iso(scene, g, r);
      CHECK(p.rgba.px == base.rgba.px);
      CHECK(p.depth == base.depth);
    }
    ShearWarpOptions o = shear_warp_options(rs);
    for (bool simd : {false, true}) {
      o.simd = simd;
      std::vector<uint32_t> d;
      CHECK(render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o, &d).px ==
            base.rgba.px);
      CHECK(d == base.depth);
    }
    // skipping saves work for iso too, and the hit ends the ray: fewer samples than mip
    RenderCounters with, without, mip;
    o.counters = &with;
    render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
    o.counters = &without;
    o.empty_space_skipping = false;
    render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
    o.counters = &mip;
    o.empty_space_skipping = true;
    o.composite = Composite::Mip;
    render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o);
    CHECK(with.samples < without.samples);
    CHECK(with.samples < mip.samples);
    o.composite = Composite::Iso;
    for (double bad : {0.0, -0.1, 1.5}) {
      o.iso_threshold = bad;
      CHECK_THROWS_AS(render_sbp(scene.classified, g, whole_volume(g.dims), scene.shading, o),
                      std::invalid_argument);
    }
  }
  // an empty volume: every ray misses, in every node
  RenderSettings rs;
  rs.composite = Composite::Iso;
  const PreparedScene empty =
      prepare_scene(Volume(12, 10, 8, 8), default_transfer_function("x"), rs);
  const FrameGeometry g = factorize(empty, view, rs);
  const Partition p = make_partition(empty.volume.dims(), {PartitionKind::Bricks, 4});
  const IsoPlane z = compose_isos(render_node_isos(empty, g, p, rs), visibility_order(p, g));
  CHECK(hits(z) == 0);
  CHECK(std::all_of(z.rgba.px.begin(), z.rgba.px.end(), [](uint32_t q) { return q == 0; }));
  CHECK(z.depth.size() == static_cast<size_t>(g.sbp_width) * g.sbp_height);
}

TEST_CASE("iso: the threshold moves the surface", "[iso]") {
  // A higher threshold is reached no nearer on any ray (each sample that reaches it
  // reaches the lower one), and on the phantom it goes from the ball's outer layer to its
  // core: fewer hits, deeper on average.
  for (const PreparedScene* scene : {&phantom_scene(), &brain_scene()}) {
    RenderSettings rs;
    rs.image_width = rs.image_height = 128;
    rs.composite = Composite::Iso;
    const FrameGeometry g = factorize(*scene, {30, 45}, rs);
    const IsoPlane lo = whole_iso(*scene, g, rs);
    RenderSettings r = rs;
    r.iso_threshold = scene == &phantom_scene() ? 0.3 : 0.6;
    const IsoPlane hi = whole_iso(*scene, g, r);
    size_t nearer = 0, deeper = 0, both = 0;
    for (size_t i = 0; i < lo.depth.size(); ++i) {
      if (hi.depth[i] == kIsoFar) continue;
      nearer += hi.depth[i] < lo.depth[i] ? 1 : 0;
      deeper += hi.depth[i] > lo.depth[i] ? 1 : 0;
      both += 1;
    }
    INFO((scene == &phantom_scene() ? "phantom" : "brainsmall")
         << ": hits " << hits(lo) << " -> " << hits(hi) << ", deeper " << deeper << " of " << both);
    CHECK(nearer == 0);
    CHECK(hits(hi) <= hits(lo));
    CHECK(deeper * 2 > both);  // the surface moved on most rays that hit both
    CHECK(hi.rgba.px != lo.rgba.px);
    CHECK(render_final(*scene, {30, 45}, r).px != render_final(*scene, {30, 45}, rs).px);
  }
}

TEST_CASE("iso: against the float64 reference, base plane and final image", "[iso][reference]") {
  // reference_sbp takes the same samples in double (trilinear of the unquantized field at
  // the exact crossing) and the same first-hit rule: what differs is the renderer's 12-bit
  // voxels (and 8-bit weights in fixed mode), which move a hit by a plane where a sample
  // is within that rounding of the threshold, and the 8-bit colour. The final image adds
  // the bilinear 2D warp of the SBP against each image pixel's own ray.
  // Measured (build/tests/test_iso "[reference]" -s, the INFO lines; phantom 48^3 at
  // 256x256, brainsmall.den at 128x128, pitch 45, float and fixed mode): SBP against
  // reference_sbp 45.2-61.8 dB (phantom), 48.4-54.6 dB (brainsmall); hits moved by a plane
  // or flipped on at most 4 of 7310 pixels (phantom) and 10 of 38610 (brainsmall); where
  // both hit the same plane, at most 7 LSB (the colour is the sample's premultiplied colour
  // over its alpha, near the threshold a small 12-bit alpha). Final image against the
  // reference image: 32.6-34.0 dB (phantom), 29.4-30.9 dB (brainsmall), 14.1-19.2 dB below
  // the image's own energy (the PSNR of the reference against black): an iso image is
  // opaque or empty, so the warp's resampling of its silhouette is a full-scale error.
  // Asserted: SBP 44 dB, at most 0.1% of pixels moved or flipped, 8 LSB; final 28 dB and
  // 13 dB below the image.
  struct Case {
    const PreparedScene* scene;
    const char* name;
    int size;
  };
  for (const Case& c :
       {Case{&phantom_scene(), "phantom", 256}, Case{&brain_scene(), "brainsmall", 128}})
    for (RenderMode mode : {RenderMode::Float, RenderMode::Fixed})
      for (const ViewParams& view :
           {ViewParams{30, 45}, ViewParams{-60, 45}, ViewParams{135.5, 44.5}}) {
        RenderSettings rs;
        rs.image_width = rs.image_height = c.size;
        rs.mode = mode;
        rs.composite = Composite::Iso;
        const PreparedScene& scene = *c.scene;
        const FrameGeometry g = factorize(scene, view, rs);
        const IsoPlane sbp = whole_iso(scene, g, rs);
        ReferenceOptions ro;
        ro.composite = Composite::Iso;
        ro.iso_threshold = rs.iso_threshold;
        std::vector<uint32_t> rdepth;
        const ImageRgba8 ref_sbp =
            to_rgba8(reference_sbp(scene.volume, scene.tf, scene.shading, g, ro, &rdepth));
        size_t same_depth = 0, hit_flips = 0, moved = 0, over2 = 0;
        int max_same = 0;  // colour difference where both hit the same plane
        for (size_t i = 0; i < sbp.depth.size(); ++i) {
          const bool h = sbp.depth[i] != kIsoFar, rh = rdepth[i] != kIsoFar;
          if (h != rh) {
            ++hit_flips;
            continue;
          }
          if (sbp.depth[i] != rdepth[i]) {
            ++moved;
            continue;
          }
          ++same_depth;
          int d = 0;
          for (int ch = 0; ch < 4; ++ch)
            d = std::max(d, std::abs(static_cast<int>(channel8(sbp.rgba.px[i], ch)) -
                                     static_cast<int>(channel8(ref_sbp.px[i], ch))));
          max_same = std::max(max_same, d);
          over2 += d > 2 ? 1 : 0;
        }
        const size_t n = sbp.depth.size();
        const double sbp_db = psnr(sbp.rgba, ref_sbp);
        const ImageRgba8 img = render_final(scene, view, rs);
        const ImageRgba8 ref = reference_image(scene, view, rs);
        const double db = psnr(img, ref);
        const double db_black = psnr(ImageRgba8(img.width, img.height), ref);
        INFO(c.name << " " << name(mode) << " view " << view.yaw_deg << "," << view.pitch_deg
                    << ": SBP " << sbp_db << " dB, hits " << hits(sbp) << " of " << n
                    << ", same depth " << same_depth << ", moved " << moved << ", hit flips "
                    << hit_flips << ", max LSB at the same depth " << max_same << " (> 2: " << over2
                    << "); final " << db << " dB (reference vs black " << db_black << " dB)");
        CHECK(hits(sbp) > n / 20);
        CHECK((moved + hit_flips) * 1000 <= n);
        CHECK(max_same <= 8);
        CHECK(sbp_db >= 44.0);
        CHECK(db >= 28.0);
        CHECK(db - db_black >= 13.0);
      }
}
