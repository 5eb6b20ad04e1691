// The network's conservative windows (window_sync.h) in one process: a cluster whose sends
// are booked window by window, in the canonical order, through LocalExchange (the same code
// an mpirun rank runs, less MPI) gives what the cluster booking each send as it is made
// gives, bit for bit and cycle for cycle, clean and faulted, model and rtl, chain and
// switched. The two run side by side in one SystemC simulation. Across 2 MPI ranks:
// tests/check_mpi_ranks.py (cli.mpi_*).
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "layer_scene.h"
#include "sc_small_orbit.h"

using namespace sepia;

namespace {

void require_same(const ClusterResult& a, const ClusterResult& w) {
  REQUIRE(w.sbps.size() == a.sbps.size());
  for (size_t f = 0; f < a.sbps.size(); ++f) REQUIRE(w.sbps[f].px == a.sbps[f].px);
  REQUIRE(w.latency_ms == a.latency_ms);
  CHECK(w.board_cycles == a.board_cycles);
  CHECK(w.board_busy_cycles == a.board_busy_cycles);
  CHECK(w.board_busy_cycles_max == a.board_busy_cycles_max);
  CHECK(w.board_gated_cycles == a.board_gated_cycles);
  CHECK(w.packets == a.packets);
  CHECK(w.contention_waits == a.contention_waits);
  CHECK(w.simulated_fps == a.simulated_fps);
  CHECK(w.delivery.attempts == a.delivery.attempts);
  CHECK(w.delivery.retries == a.delivery.retries);
  CHECK(w.delivery.crc_errors == a.delivery.crc_errors);
  CHECK(w.delivery.timeouts == a.delivery.timeouts);
  CHECK(w.delivery.failovers == a.delivery.failovers);
  CHECK(w.delivery.duplicates == a.delivery.duplicates);
  CHECK(w.delivery.lost_tiles == a.delivery.lost_tiles);
  CHECK(w.rtl_rx_errors == a.rtl_rx_errors);
  CHECK(w.rtl_answer_csrs.nacks == a.rtl_answer_csrs.nacks);
  CHECK(w.answer_mismatches == a.answer_mismatches);
  CHECK(w.answers == a.answers);
  CHECK(w.frame_status == a.frame_status);
  CHECK(a.sync_windows == 0);
  CHECK(w.sync_windows > 0);  // it did go window by window
}

// The frames run unwindowed and windowed side by side.
std::vector<ClusterResult> both(const PlannedFrames& p, ClusterConfig cfg) {
  static LocalExchange one_rank;
  ClusterConfig windowed = cfg;
  windowed.ranks = &one_rank;
  return run_clusters_lockstep(p.frames, p.plans, {cfg, windowed}, false);
}

ClusterConfig config(int nodes, bool rtl, bool switched) {
  ClusterConfig cfg;
  cfg.network.switched = switched;
  cfg.network.record_answers = true;
  cfg.board_is_rtl.assign(static_cast<size_t>(nodes), rtl);
  return cfg;
}

}  // namespace

TEST_CASE("window: one rank windowed equals unwindowed, model switched, 5 bricks", "[window]") {
  const PlannedFrames p = small_orbit(5, true);
  const auto r = both(p, config(5, false, true));
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed, rtl chain, 5 slabs", "[window]") {
  const PlannedFrames p = small_orbit(5, false);
  const auto r = both(p, config(5, true, false));
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed, rtl switched, 7 bricks", "[window]") {
  const PlannedFrames p = small_orbit(7, true);
  const auto r = both(p, config(7, true, true));
  require_same(r[0], r[1]);
}

// Lost and damaged packets, their answers, resends and failovers: the faults drawn in the
// windows' order are the ones drawn as the sends are made.
void faulted(bool rtl) {
  std::vector<FrameScene> scenes;
  for (int f = 0; f < 6; ++f) scenes.push_back(layer_frame_scene(5, 67, 45, 16, f));
  const PlannedFrames p = plan_frames(std::move(scenes), false);
  ClusterConfig cfg = config(5, rtl, true);
  cfg.network.faults.link_ber = 2e-5;
  cfg.network.faults.drop = 0.05;
  cfg.network.faults.seed = 7;
  const auto r = both(p, cfg);
  REQUIRE(r[0].delivery.retries > 0);  // the faults did strike
  REQUIRE(r[0].delivery.crc_errors > 0);
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed with faults, model", "[window]") {
  faulted(false);
}

TEST_CASE("window: one rank windowed equals unwindowed with faults, rtl", "[window]") {
  faulted(true);
}
