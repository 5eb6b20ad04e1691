// Boards on every core (--threads): pixels, every cycle count and every frame latency are
// the same whatever the number of threads that clock the rtl boards' batches. Each case
// runs the same frames at 1, 2 and 3 threads, on 5 and 7 nodes, as clusters in one
// SystemC simulation (lockstep; clusters of one thread count share a pool, so each count
// has its own), and compares every figure exactly with the one-thread run's.
#include <atomic>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <thread>

#include "batch_pool.h"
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
  // The rounds are the simulation's: the same batches due at the same times.
  CHECK(a.batch_stats.batches == b.batch_stats.batches);
  CHECK(a.batch_stats.rounds == b.batch_stats.rounds);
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
    CHECK(one.batch_stats.handoffs == 0);
    CHECK(one.batch_stats.batches > one.batch_stats.rounds);  // some rounds of several
    for (size_t t = 1; t < counts; ++t) {
      // a hand-off a round of two or more batches, never one a batch
      CHECK(r[i * counts + t].batch_stats.handoffs > 0);
      CHECK(r[i * counts + t].batch_stats.handoffs < one.batch_stats.rounds);
    }
    for (size_t t = 1; t < counts; ++t) {
      INFO(kThreadCounts[t] << " threads");
      check_same(one, r[i * counts + t]);
    }
  }
  // Not a vacuous comparison: with workers, workers clocked batches (every board rtl: about
  // 200 rounds handed off over the runs, of which workers take some however loaded the
  // machine is). With one rtl board a cluster, the 8 or so rounds handed off (the two
  // clusters' boards due at once) may all be clocked by SystemC's thread before a worker
  // wakes: the hand-offs, checked above, are what is sure.
  uint64_t by_workers = 0;
  for (size_t i = 0; i < r.size(); ++i) by_workers += i % counts ? r[i].worker_batches : 0;
  if (rtl) CHECK(by_workers > 0);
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

// The pool alone (batch_pool.h): a lone batch stays on the kernel's thread, a round of
// several is one hand-off, and every batch runs once whoever clocks it.
TEST_CASE("threads: batch pool, a lone batch is clocked by the joining thread, never handed off",
          "[sc][threads]") {
  BatchPool pool(2);
  const std::thread::id me = std::this_thread::get_id();
  int on_me = 0;
  for (int i = 0; i < 200; ++i) {
    std::thread::id ran;
    const BatchPool::Ticket t = pool.submit([&] {
      ran = std::this_thread::get_id();
      return uint64_t{1};
    });
    CHECK_FALSE(pool.join(t));
    on_me += ran == me;
  }
  CHECK(on_me == 200);
  const BatchPool::Stats s = pool.stats();
  CHECK(s.batches == 200);
  CHECK(s.rounds == 200);
  CHECK(s.work == 200);
  CHECK(s.handoffs == 0);
  CHECK(s.shared_batches == 0);
  CHECK(s.by_worker == 0);
}

TEST_CASE("threads: batch pool, a round of batches is one hand-off, each batch run once",
          "[sc][threads]") {
  constexpr int kRounds = 40, kPerRound = 6;
  BatchPool pool(3);
  std::vector<std::atomic<int>> runs(kRounds * kPerRound);
  uint64_t by_worker = 0;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<BatchPool::Ticket> ts;
    for (int k = 0; k < kPerRound; ++k) {
      const size_t i = static_cast<size_t>(round * kPerRound + k);
      ts.push_back(pool.submit([&runs, i] {
        // long enough that a worker woken by the hand-off finds some left
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(1000);
        while (std::chrono::steady_clock::now() < until) {
        }
        ++runs[i];
        return uint64_t{i};
      }));
    }
    for (const auto& t : ts) by_worker += pool.join(t);
  }
  for (const auto& r : runs) CHECK(r == 1);
  const BatchPool::Stats s = pool.stats();
  CHECK(s.batches == kRounds * kPerRound);
  CHECK(s.rounds == kRounds);
  CHECK(s.handoffs == kRounds);
  CHECK(s.shared_batches == s.batches);
  const uint64_t n = kRounds * kPerRound;
  CHECK(s.work == n * (n - 1) / 2);  // every batch's work counted once
  CHECK(s.shared_work == s.work);
  CHECK(s.by_worker == by_worker);
  CHECK(s.worker_work < s.work);
  CHECK(by_worker > 0);                    // 40 rounds of 6 ms: the workers wake for some
  CHECK(by_worker < kRounds * kPerRound);  // the joining thread clocks the front itself
}

TEST_CASE("threads: batch pool, a batch's error is rethrown by its join, on any thread",
          "[sc][threads]") {
  BatchPool pool(2);
  for (int i = 0; i < 20; ++i) {
    const BatchPool::Ticket a = pool.submit([] { return uint64_t{0}; });
    const BatchPool::Ticket b =
        pool.submit([]() -> uint64_t { throw std::runtime_error("batch failed"); });
    pool.join(a);
    CHECK_THROWS_WITH(pool.join(b), "batch failed");
  }
}
