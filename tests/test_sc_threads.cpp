// Boards on every core (--threads): pixels, every cycle count and every frame latency are
// the same whatever the number of threads that clock the rtl boards' batches. Each case
// runs the same frames at 1, 2 and 3 threads, on 5 and 7 nodes, as clusters in one
// SystemC simulation (lockstep; clusters of one thread count share a pool, so each count
// has its own), and compares every figure exactly with the one-thread run's.
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "sc_small_orbit.h"

using namespace sepia;

namespace {

constexpr int kThreadCounts[] = {1, 2, 3};

void check_same(const ClusterResult& a, const ClusterResult& b) {
  REQUIRE(a.sbps.size() == b.sbps.size());
  for (size_t f = 0; f < a.sbps.size(); ++f) {
    INFO("frame " << f);
    CHECK(a.sbps[f].px == b.sbps[f].px);
  }
  CHECK(a.latency_ms == b.latency_ms);  // exactly: the same simulated times
  CHECK(a.board_cycles == b.board_cycles);
  CHECK(a.rtl_board_cycles == b.rtl_board_cycles);
  CHECK(a.board_busy_cycles == b.board_busy_cycles);
  CHECK(a.board_busy_cycles_max == b.board_busy_cycles_max);
  CHECK(a.packets == b.packets);
  CHECK(a.contention_waits == b.contention_waits);
  CHECK(a.handshake_violations == b.handshake_violations);
  CHECK(a.simulated_fps == b.simulated_fps);
  CHECK(a.link_utilization_max == b.link_utilization_max);
  CHECK(a.busiest_resource == b.busiest_resource);
}

// rtl: every board rtl, else the transaction model with board 1 rtl (mixed).
void same_at_every_count(bool switched, bool rtl) {
  const std::vector<int> node_counts = {5, 7};
  std::vector<PlannedFrames> planned;
  for (int n : node_counts) planned.push_back(small_orbit(n, switched));
  std::vector<ClusterJob> jobs;
  for (size_t i = 0; i < node_counts.size(); ++i) {
    for (int threads : kThreadCounts) {
      ClusterConfig cfg;
      cfg.network.switched = switched;
      cfg.threads = threads;
      cfg.board_is_rtl.assign(static_cast<size_t>(node_counts[i]), rtl);
      if (!rtl) cfg.board_is_rtl[1] = true;
      jobs.push_back(ClusterJob{&planned[i].frames, &planned[i].plans, cfg});
    }
  }
  const std::vector<ClusterResult> r = run_clusters_lockstep(jobs, false);
  const size_t counts = std::size(kThreadCounts);
  for (size_t i = 0; i < node_counts.size(); ++i) {
    const ClusterResult& one = r[i * counts];
    INFO(node_counts[i] << " nodes");
    REQUIRE(one.sbps.size() == planned[i].golden.size());
    for (size_t f = 0; f < one.sbps.size(); ++f) CHECK(one.sbps[f].px == planned[i].golden[f].px);
    CHECK(one.rtl_board_cycles > 0);
    CHECK(one.worker_batches == 0);  // one thread: SystemC's clocks every batch
    for (size_t t = 1; t < counts; ++t) {
      INFO(kThreadCounts[t] << " threads");
      check_same(one, r[i * counts + t]);
    }
  }
  // Not a vacuous comparison: with workers, workers clocked batches (over two runs of
  // hundreds of batches each, a worker takes some however loaded the machine is).
  uint64_t by_workers = 0;
  for (size_t i = 0; i < r.size(); ++i) by_workers += i % counts ? r[i].worker_batches : 0;
  CHECK(by_workers > 0);
}

}  // namespace

TEST_CASE("threads: rtl, chain, 5 and 7 nodes: the same at 1, 2 and 3 threads", "[sc][threads]") {
  same_at_every_count(false, true);
}

TEST_CASE("threads: rtl, switched, 5 and 7 nodes: the same at 1, 2 and 3 threads",
          "[sc][threads]") {
  same_at_every_count(true, true);
}

TEST_CASE("threads: model level (one rtl board), chain, 5 and 7 nodes: the same at 1, 2, 3",
          "[sc][threads]") {
  same_at_every_count(false, false);
}

TEST_CASE("threads: model level (one rtl board), switched, 5 and 7 nodes: the same at 1, 2, 3",
          "[sc][threads]") {
  same_at_every_count(true, false);
}
