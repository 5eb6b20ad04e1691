// The scale claim with the cluster itself: chart 2's fog column (--scene fog-column, as
// sepia-sim makes its frames: RunScene) on 1024 slabs at model level and on 64 slabs at
// rtl, at 8, 12 and 16-bit channels. Each run's SBP equals golden at its width, and its
// accuracy (chart 2's measure, sbp_accuracy) is chart 2's figure for that depth and width
// (docs/blend_depth.csv, compiled in as channel_bits_table.h), to the table's 3 decimals.
// So the chart is what the cluster computes, and the claims read off it hold: 8-bit
// blending falls below 40 dB past 32 stages, 12 bits hold 40 dB to 512, 16 bits to 1024.
// --channel-bits auto is checked against the same table.
#include <catch2/catch.hpp>
#include <cmath>

#include "channel_bits_auto.h"
#include "cluster_run.h"
#include "fog_column.h"
#include "sim_frames.h"
#include "sim_options.h"

using namespace sepia;

namespace {

double table_db(int nodes, unsigned bits) {
  for (const auto& r : kBlendDepthTable) {
    if (r.nodes == nodes && r.bits == bits) return r.psnr_db;
  }
  FAIL("no table row for " << nodes << " nodes at " << bits << " bits");
  return 0;
}

// The fog column on `nodes` slabs at `bits`, one frame: its accuracy, and the SBP checked
// against golden at the width.
SbpAccuracy fog_run(int nodes, unsigned bits, bool rtl) {
  SimOptions o;
  o.scene = "fog-column";
  o.partition = PartitionKind::Slabs;
  o.topology = Topology::Switched;
  o.nodes = nodes;
  o.yaw_deg = o.pitch_deg = 0.0;
  o.width = o.height = 96;
  o.early_termination = 1.0;
  o.shading = false;
  o.threads = 1;
  o.channel_bits = bits;
  const RunScene scene(o);
  const ClusterFramePtr cf = scene.make_frame(0);
  ClusterConfig cfg;
  cfg.network.switched = true;
  cfg.board.set_channel_bits(bits);
  cfg.board_is_rtl.assign(static_cast<size_t>(nodes), rtl);
  const ClusterResult r = run_cluster({cf->scene}, {cf->plan}, cfg, false);
  CHECK(r.rtl_board_cycles == (rtl ? r.board_cycles : 0));
  REQUIRE(r.sbps.size() == 1);
  const ImageWide golden = golden_compose_sbp_wide(cf->scene, cf->plan);
  if (bits == 8) {
    CHECK(r.sbps[0].px == to_rgba8(golden).px);
  } else {
    REQUIRE(r.wide_sbps.size() == 1);
    CHECK(r.wide_sbps[0].px == golden.px);
  }
  const auto& vv = *std::static_pointer_cast<const VolumeView>(cf->host_data);
  return sbp_accuracy(r.sbps[0], float_truth_sbp(scene.prepared(), vv.geometry, scene.settings()));
}

void check_depth(int nodes, unsigned bits, bool rtl) {
  const SbpAccuracy a = fog_run(nodes, bits, rtl);
  INFO(nodes << " stages at " << bits << " bits: " << a.psnr_db << " dB, max error "
             << a.max_abs_err);
  CHECK(std::abs(a.psnr_db - table_db(nodes, bits)) < 0.0005);
  // chart 2's claims (README): 40 dB lost past 32 stages at 8 bits, kept to 512 at 12 and
  // to 1024 at 16
  const int keeps_40db_to = bits == 8 ? 32 : bits == 12 ? 512 : 1024;
  CHECK((a.psnr_db >= 40.0) == (nodes <= keeps_40db_to));
}

}  // namespace

// One SystemC simulation per process: one case per depth, width and fidelity.
TEST_CASE("widths depth: 1024 stages, 8 bits, model, chart 2's figure", "[widths]") {
  check_depth(1024, 8, false);
}
TEST_CASE("widths depth: 1024 stages, 12 bits, model, chart 2's figure", "[widths]") {
  check_depth(1024, 12, false);
}
TEST_CASE("widths depth: 1024 stages, 16 bits, model, chart 2's figure", "[widths]") {
  check_depth(1024, 16, false);
}
TEST_CASE("widths depth: 64 stages, 8 bits, rtl, chart 2's figure", "[widths]") {
  check_depth(64, 8, true);
}
TEST_CASE("widths depth: 64 stages, 12 bits, rtl, chart 2's figure", "[widths]") {
  check_depth(64, 12, true);
}
TEST_CASE("widths depth: 64 stages, 16 bits, rtl, chart 2's figure", "[widths]") {
  check_depth(64, 16, true);
}

// auto: for every depth the table samples and between, the width it picks keeps 40 dB
// at the sampled depth that bounds the run's, and the next narrower one does not; past
// the table, 16 bits.
TEST_CASE("widths: --channel-bits auto picks the narrowest width keeping 40 dB", "[widths]") {
  for (int stages = 1; stages <= 1024; stages += stages < 70 ? 1 : 37) {
    int depth = 1;
    while (depth < stages) depth *= 2;
    const ChannelBitsChoice c = auto_channel_bits(stages);
    INFO(stages << " stages: " << c.bits << " bits (" << c.reason << ")");
    CHECK(table_db(depth, c.bits) >= 40.0);
    if (c.bits > 8) CHECK(table_db(depth, c.bits - 4) < 40.0);
    CHECK(c.reason.find(std::to_string(stages) + " pipeline stages") != std::string::npos);
  }
  CHECK(auto_channel_bits(4096).bits == 16);
  CHECK(auto_channel_bits(4096).reason.find("no width") != std::string::npos);
}
