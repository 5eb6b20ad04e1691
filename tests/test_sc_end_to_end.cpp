// End to end: real volumes rendered by the software VolumePro, split over 1, 2, 4 and 8
// nodes as slabs (daisy chain) and bricks (switched network), over an orbit that crosses
// every principal-axis switch. In one SystemC run, two clusters in lockstep, one with
// every board at rtl and one at model level: every frame of both is bit-identical to the
// golden composition, and the model's frame latency is within a clock a node (plus one)
// of the RTL's at quantum 1.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <set>

#include "cluster_run.h"
#include "volume_frames.h"

using namespace sepia;

namespace {

// A board clock at 66 MHz, in ms.
constexpr double kClockMs = 15.152e-6;

const char* kBrainsmall = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";

// Yaw steps of 47 degrees cross the x/z switches at 45, 135, 225 and 315; every fourth
// frame is pitched to 65 degrees, where y is the principal axis.
std::vector<ViewParams> orbit_views() {
  std::vector<ViewParams> v;
  for (int f = 0; f < 8; ++f) v.push_back(ViewParams{10.0 + 47.0 * f, f % 4 == 3 ? 65.0 : 20.0});
  return v;
}

struct E2E {
  std::vector<VolumeFrame> frames;
  std::vector<PipelinePlan> plans;
  std::vector<ImageRgba8> golden;
};

E2E build(const PreparedScene& scene, const RenderSettings& rs, PartitionKind kind, int nodes) {
  E2E e;
  const bool chain = kind == PartitionKind::Slabs;
  int f = 0;
  for (const ViewParams& view : orbit_views()) {
    OrbitSpec one{view, 0.0, 1};
    auto vf = render_volume_frames(scene, one, PartitionSpec{kind, nodes}, rs, 16);
    vf[0].scene.frame = f++;
    e.plans.push_back(plan_pipeline(vf[0].scene, chain));
    e.golden.push_back(golden_compose_sbp(vf[0].scene, e.plans.back()));
    e.frames.push_back(std::move(vf[0]));
  }
  return e;
}

void check_levels_agree(const PreparedScene& scene, const RenderSettings& rs, PartitionKind kind,
                        int nodes) {
  const E2E e = build(scene, rs, kind, nodes);
  std::vector<FrameScene> scenes;
  for (const auto& vf : e.frames) scenes.push_back(vf.scene);
  ClusterConfig rtl, model;
  rtl.network.switched = model.network.switched = kind == PartitionKind::Bricks;
  rtl.board_is_rtl.assign(static_cast<size_t>(nodes), true);
  rtl.board.quantum_cycles = 1;  // cycle-exact: the timing the model is held against
  const auto results = run_clusters_lockstep(scenes, e.plans, {rtl, model}, false);
  const ClusterResult& r = results[0];
  const ClusterResult& m = results[1];
  REQUIRE(r.sbps.size() == e.golden.size());
  REQUIRE(m.sbps.size() == e.golden.size());
  CHECK(r.rtl_board_cycles == r.board_cycles);
  CHECK(m.rtl_board_cycles == 0);
  // Busy cycles (a tile in the board, or CSR writes) are one measure at both levels:
  // measured worst 0.03% apart (8 nodes), as the cycle grid shifts spans by a clock; the
  // frames' cycles (clocked, or gated at rest) also hold idle ones, which busy cycles
  // leave out.
  CHECK(std::abs(static_cast<double>(r.board_busy_cycles) -
                 static_cast<double>(m.board_busy_cycles)) <= 0.001 * r.board_busy_cycles);
  CHECK(r.board_busy_cycles < r.board_cycles + r.board_gated_cycles);
  CHECK(r.busiest_resource == m.busiest_resource);
  for (size_t f = 0; f < e.golden.size(); ++f) {
    INFO("frame " << f << ", view yaw " << e.frames[f].view.yaw_deg << " pitch "
                  << e.frames[f].view.pitch_deg << ", principal axis "
                  << e.frames[f].geometry.axis);
    CHECK(r.sbps[f].px == e.golden[f].px);
    CHECK(m.sbps[f].px == e.golden[f].px);
    // The model charges each tile the board top's cycles (systemc/board.h); what it does
    // not model is the cycle grid: a tile reaching a board waits up to a clock for its next
    // edge, at most a clock a hop. Dropping any one stage (receive 260 clocks, blend 267,
    // the transmitter's rate) moves a frame by far more; measured worst: 7 clocks at 8.
    CHECK(std::abs(r.latency_ms[f] - m.latency_ms[f]) <= (nodes + 1) * kClockMs);
  }
  // The orbit did cross every principal axis.
  std::set<int> axes;
  for (const auto& vf : e.frames) axes.insert(vf.geometry.axis);
  CHECK(axes.size() == 3);
}

const PreparedScene& phantom() {
  static const PreparedScene s = [] {
    RenderSettings rs;
    rs.image_width = rs.image_height = 96;
    return prepare_builtin_scene("phantom", 48, rs);
  }();
  return s;
}

const PreparedScene& brainsmall() {
  static const PreparedScene s = [] {
    REQUIRE(std::filesystem::exists(kBrainsmall));
    RenderSettings rs;
    rs.image_width = rs.image_height = 128;
    return prepare_scene(load_volume(kBrainsmall), default_transfer_function("brainsmall"), rs);
  }();
  return s;
}

RenderSettings settings(int size) {
  RenderSettings rs;
  rs.image_width = rs.image_height = size;
  rs.threads = 1;  // ctest runs two tests at once on two cores
  return rs;
}

}  // namespace

// One SystemC simulation per process: one test case per scene, partition and node count.
#define E2E_CASE(scene, size, kind, nodes)                                               \
  TEST_CASE("end to end: " #scene ", " #kind ", " #nodes " nodes: rtl = model = golden", \
            "[e2e]") {                                                                   \
    check_levels_agree(scene(), settings(size), PartitionKind::kind, nodes);             \
  }
E2E_CASE(phantom, 96, Slabs, 1)
E2E_CASE(phantom, 96, Slabs, 2)
E2E_CASE(phantom, 96, Slabs, 4)
E2E_CASE(phantom, 96, Slabs, 8)
E2E_CASE(phantom, 96, Bricks, 1)
E2E_CASE(phantom, 96, Bricks, 2)
E2E_CASE(phantom, 96, Bricks, 4)
E2E_CASE(phantom, 96, Bricks, 8)
E2E_CASE(brainsmall, 128, Slabs, 1)
E2E_CASE(brainsmall, 128, Slabs, 2)
E2E_CASE(brainsmall, 128, Slabs, 4)
E2E_CASE(brainsmall, 128, Slabs, 8)
E2E_CASE(brainsmall, 128, Bricks, 1)
E2E_CASE(brainsmall, 128, Bricks, 2)
E2E_CASE(brainsmall, 128, Bricks, 4)
E2E_CASE(brainsmall, 128, Bricks, 8)

// The cluster's final image against the float64 reference of the one volume: the bar is
// the renderer's own (8 nodes compose within a few LSB of one), measured here at 8 bricks.
TEST_CASE("end to end: 8 bricks, final image against the float64 reference", "[e2e]") {
  const bool brain = GENERATE(false, true);  // no SystemC here: generators are safe
  const PreparedScene& scene = brain ? brainsmall() : phantom();
  const RenderSettings rs = settings(brain ? 128 : 96);
  const double bar_db = 35.0;
  const E2E e = build(scene, rs, PartitionKind::Bricks, 8);
  for (size_t f = 0; f < e.frames.size(); f += 3) {
    const ImageRgba8 final_image =
        warp_to_final(e.golden[f], e.frames[f].geometry, rs.image_width, rs.image_height);
    const double db = psnr(final_image, reference_image(scene, e.frames[f].view, rs));
    INFO((brain ? "brainsmall" : "phantom") << " frame " << f << ": " << db << " dB");
    CHECK(db > bar_db);
  }
}
