// The renderer's worker pool: every task runs once per run, on a named worker, run after
// run, also when two threads share the pool (their runs never interleave); and the
// hand-off's bounded wait, spin_until.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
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
  // Each task notes which client's run it belongs to and whether a task of the other
  // client's run was in flight meanwhile; the tasks spin briefly so that runs which
  // were not serialized would overlap. The log of (client, run) per task, in the order
  // the tasks started, must hold each run's tasks as one unbroken block.
  WorkerPool pool(2);
  std::atomic<long> sum{0};
  std::atomic<int> in_flight[2] = {{0}, {0}};
  std::atomic<int> overlaps{0};
  std::mutex log_mutex;
  std::vector<std::pair<int, int>> log;
  constexpr int kRuns = 1000, kTasks = 5;
  std::atomic<int> ready{0};
  auto client = [&](int c) {
    // both clients start calling run() together
    ++ready;
    while (ready.load() < 2) {
    }
    for (int r = 0; r < kRuns; ++r)
      pool.run(kTasks, [&, c, r](int t, int) {
        ++in_flight[c];
        {
          std::lock_guard<std::mutex> lk(log_mutex);
          log.emplace_back(c, r);
        }
        if (in_flight[1 - c].load() > 0) ++overlaps;
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
        while (std::chrono::steady_clock::now() < until) {
        }
        if (in_flight[1 - c].load() > 0) ++overlaps;
        sum += t + 1;
        --in_flight[c];
      });
  };
  // A pool that does not serialize may deadlock instead: that ends the test with a
  // message rather than hanging it.
  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool done = false;
  std::thread watchdog([&] {
    std::unique_lock<std::mutex> lk(done_mutex);
    if (!done_cv.wait_for(lk, std::chrono::seconds(30), [&] { return done; })) {
      std::fprintf(stderr, "two clients' runs did not finish in 30 s: deadlock\n");
      std::_Exit(1);
    }
  });
  std::thread a(client, 0), b(client, 1);
  a.join();
  b.join();
  {
    std::lock_guard<std::mutex> lk(done_mutex);
    done = true;
  }
  done_cv.notify_one();
  watchdog.join();
  CHECK(sum.load() == 2L * kRuns * (kTasks * (kTasks + 1) / 2));
  CHECK(overlaps.load() == 0);
  REQUIRE(log.size() == static_cast<size_t>(2 * kRuns * kTasks));
  std::set<std::pair<int, int>> finished;  // runs whose block has ended
  int switches = 0;
  for (size_t i = 1; i < log.size(); ++i) {
    if (log[i] == log[i - 1]) continue;
    finished.insert(log[i - 1]);
    INFO("task " << i << ": run (" << log[i].first << ", " << log[i].second
                 << ") starts again after its block ended");
    REQUIRE(finished.count(log[i]) == 0);
    switches += log[i].first != log[i - 1].first;
  }
  // both clients ran, and the pool went back and forth between them
  CHECK(switches > 0);
}

// The hand-off's bounded wait: true as soon as the condition holds (set by another thread
// after the pauses, so the yields see it), false once its time is up, and not before.
TEST_CASE("spin_until returns when its condition holds and false once its time is up",
          "[worker_pool]") {
  using clock = std::chrono::steady_clock;
  CHECK(spin_until([] { return true; }, 0));
  const auto t0 = clock::now();
  CHECK_FALSE(spin_until([] { return false; }, 2000));
  CHECK(clock::now() - t0 >= std::chrono::microseconds(2000));
  std::atomic<bool> flag{false};
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    flag = true;
  });
  CHECK(spin_until([&] { return flag.load(); }, 10000000));
  CHECK(flag.load());
  setter.join();
}
