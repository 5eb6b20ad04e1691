// The renderer's worker pool: every task runs once per run, on a named worker, run after
// run, also when two threads share the pool (their runs never interleave); and the
// hand-off's bounded wait, spin_until.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <memory>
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

// Two threads taking tasks from both ends: every task once, the front's a prefix taken in
// order (0, 1, ...) and the back's the rest, taken backwards, so each thread's tasks are
// one contiguous block.
TEST_CASE("a two-ended queue gives each task once: the front a prefix and the back the rest",
          "[worker_pool]") {
  for (int round = 0; round < 3000; ++round) {
    const int tasks = round % 13;
    TwoEndedQueue queue(tasks);
    std::vector<int> taken[2];
    std::atomic<int> ready{0};
    auto taker = [&](int end) {
      ++ready;
      while (ready.load() < 2) {
      }
      for (int t; (t = queue.take(end)) >= 0;) taken[end].push_back(t);
    };
    std::thread back(taker, 1);
    taker(0);
    back.join();
    INFO("round " << round << ": " << taken[0].size() << " from the front, " << taken[1].size()
                  << " from the back");
    REQUIRE(static_cast<int>(taken[0].size() + taken[1].size()) == tasks);
    for (size_t i = 0; i < taken[0].size(); ++i) REQUIRE(taken[0][i] == static_cast<int>(i));
    for (size_t i = 0; i < taken[1].size(); ++i)
      REQUIRE(taken[1][i] == tasks - 1 - static_cast<int>(i));
    CHECK(queue.take(0) == -1);
    CHECK(queue.take(1) == -1);
  }
}

// run_on_two: both ends once a call; end 0 on the caller; end 1 on the pool's worker 1
// (the same thread every time, also in a pool of three) unless the caller ran it, and on
// another thread without a pool.
TEST_CASE("run_on_two runs each end once: end 0 on the caller and end 1 on one other thread",
          "[worker_pool]") {
  const std::thread::id caller = std::this_thread::get_id();
  for (int threads : {0, 2, 3}) {
    std::unique_ptr<WorkerPool> pool = threads ? std::make_unique<WorkerPool>(threads) : nullptr;
    std::set<std::thread::id> end1_threads;
    int on_other = 0;
    for (int r = 0; r < 300; ++r) {
      std::atomic<int> runs[2] = {{0}, {0}};
      std::thread::id where[2];
      run_on_two(pool.get(), [&](int end) {
        REQUIRE((end == 0 || end == 1));
        ++runs[end];
        where[end] = std::this_thread::get_id();
        // End 0 gives end 1 some time to start elsewhere (a loaded machine's scheduler may
        // take milliseconds to run the worker), never forever: the caller may be the one
        // to run it, after this.
        if (end == 0) spin_until([&] { return runs[1].load() > 0; }, 20000);
      });
      REQUIRE(runs[0].load() == 1);
      REQUIRE(runs[1].load() == 1);
      REQUIRE(where[0] == caller);
      if (where[1] != caller) {
        ++on_other;
        end1_threads.insert(where[1]);
      }
      if (!pool) REQUIRE(where[1] != caller);
    }
    INFO("pool of " << threads << ": end 1 on another thread in " << on_other << " of 300");
    CHECK(on_other > 0);
    // a pool's worker 1, whatever the pool's size (run_pair)
    if (threads) CHECK(end1_threads.size() == 1);
  }
}

// run_halves: every task once a call; the caller's tasks are its half from the middle down
// (mid - 1, mid - 2, ...) and then the other half's from the top end down (tasks - 1, ...),
// the other thread's its half from the middle up and then the caller's half from 0 up;
// before() once on each thread of the call.
TEST_CASE("run_halves runs each task once: each thread its half from the middle out and then the other's far end",
          "[worker_pool]") {
  const std::thread::id caller = std::this_thread::get_id();
  for (int threads : {0, 2}) {
    std::unique_ptr<WorkerPool> pool = threads ? std::make_unique<WorkerPool>(threads) : nullptr;
    for (int round = 0; round < 600; ++round) {
      const int tasks = round % 12, mid = tasks / 2;
      std::mutex m;
      std::vector<int> order[2];  // [0]: the caller's tasks, [1]: the other thread's
      std::vector<std::atomic<int>> hits(static_cast<size_t>(tasks));
      std::atomic<int> befores{0};
      run_halves(
          tasks, pool.get(),
          [&](int t) {
            hits[static_cast<size_t>(t)]++;
            std::lock_guard<std::mutex> lk(m);
            order[std::this_thread::get_id() == caller ? 0 : 1].push_back(t);
          },
          [&] { ++befores; });
      INFO("pool of " << threads << ", " << tasks << " tasks");
      for (auto& h : hits) REQUIRE(h.load() == 1);
      CHECK(befores.load() == 2);
      // The caller: mid - 1 down to some a, then (perhaps) tasks - 1 down to some b >= mid.
      // If the caller also ran the other end (its thread was late), that end's tasks come
      // after, in the other thread's order: only the other thread's order is checked then.
      const std::vector<int>& c = order[0];
      if (order[1].empty()) continue;
      size_t i = 0;
      for (int want = mid - 1; i < c.size() && c[i] == want && want >= 0; --want) ++i;
      for (int want = tasks - 1; i < c.size() && c[i] == want && want >= mid; --want) ++i;
      CHECK(i == c.size());
      const std::vector<int>& o = order[1];
      size_t j = 0;
      for (int want = mid; j < o.size() && o[j] == want && want < tasks; ++want) ++j;
      for (int want = 0; j < o.size() && o[j] == want && want < mid; ++want) ++j;
      CHECK(j == o.size());
    }
  }
}
