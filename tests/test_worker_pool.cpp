// The renderer's worker pool: every task runs once per run, on a named worker, run after
// run, also when two threads share the pool.
#include <atomic>
#include <catch2/catch.hpp>
#include <thread>
#include <vector>

#include "worker_pool.h"

using namespace sepia;

TEST_CASE("worker pool runs every task exactly once, run after run", "[worker_pool]") {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    CHECK(pool.size() == threads);
    for (int round = 0; round < 2000; ++round) {
      const int tasks = round % 7;
      std::vector<std::atomic<int>> hits(static_cast<size_t>(tasks));
      std::atomic<int> bad_worker{0};
      pool.run(tasks, [&](int t, int w) {
        hits[static_cast<size_t>(t)]++;
        if (w < 0 || w >= threads) bad_worker++;
      });
      for (auto& h : hits) REQUIRE(h.load() == 1);
      REQUIRE(bad_worker.load() == 0);
    }
  }
}

TEST_CASE("worker pool shared by two threads serializes their runs", "[worker_pool]") {
  WorkerPool pool(2);
  std::atomic<long> sum{0};
  auto client = [&] {
    for (int r = 0; r < 500; ++r) pool.run(5, [&](int t, int) { sum += t + 1; });
  };
  std::thread a(client), b(client);
  a.join();
  b.join();
  CHECK(sum.load() == 2L * 500 * 15);
}
