// Faults at the wider channel widths (README, "Faults" and "Channel widths"): a damaged
// packet is built, flipped and checked in 4W-bit link words, at the model (golden's parse)
// and at rtl (the Verilated board top at W, whose net_rx must drop and count each), and both
// count the same for the same seed. One SystemC simulation per test case.
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "golden_sbp.h"
#include "sim_frames.h"

using namespace sepia;

namespace {

void check_faults_at(unsigned bits) {
  SimOptions o;
  o.scene = "phantom";
  o.volume_size = 32;
  o.width = o.height = 64;
  o.nodes = 5;
  o.partition = PartitionKind::Bricks;
  o.frames = 3;
  o.orbit_deg = 40.0;
  o.tile_size = 16;
  o.channel_bits = bits;
  o.threads = 1;
  const RunScene scene(o);
  const auto [scenes, plans] = scene.make_frames(o.frames);
  ClusterConfig rtl, model;
  for (ClusterConfig* c : {&rtl, &model}) {
    c->board.set_channel_bits(bits);
    c->network.faults.link_ber = 1e-5;
    c->network.faults.drop = 5e-3;
    c->network.faults.seed = 3;
  }
  rtl.board_is_rtl.assign(static_cast<size_t>(o.nodes), true);
  const auto results = run_clusters_lockstep(scenes, plans, {rtl, model}, false);
  const ClusterResult &r = results[0], &m = results[1];
  CHECK(r.delivery.crc_errors > 0);
  CHECK(r.delivery.lost_tiles == 0);
  CHECK(m.delivery == r.delivery);
  CHECK(r.rtl_damaged > 0);
  CHECK(r.rtl_rx_errors == r.rtl_damaged);
  REQUIRE(r.wide_sbps.size() == scenes.size());
  REQUIRE(m.wide_sbps.size() == scenes.size());
  for (size_t f = 0; f < scenes.size(); ++f) {
    INFO("frame " << f);
    CHECK(m.status(static_cast<int>(f)) == r.status(static_cast<int>(f)));
    const ImageWide golden = golden_compose_sbp_wide(scenes[f], plans[f]);
    CHECK(r.wide_sbps[f].px == golden.px);
    CHECK(m.wide_sbps[f].px == golden.px);
  }
}

}  // namespace

TEST_CASE("widths faults: 12 bits, BER 1e-5: every damaged packet resent, rtl = model",
          "[widths]") {
  check_faults_at(12);
}
TEST_CASE("widths faults: 16 bits, BER 1e-5: every damaged packet resent, rtl = model",
          "[widths]") {
  check_faults_at(16);
}
