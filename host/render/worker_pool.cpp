#include "worker_pool.h"

#include <algorithm>
#include <atomic>

namespace sepia {

namespace {
// How long a hand-off's waits spin before they sleep: longer than a wake-up from a sleep
// takes here, short against a frame (0.5 ms).
constexpr int kSpinMicros = 50;
}  // namespace

WorkerPool::WorkerPool(int threads) {
  for (int w = 1; w < std::max(1, threads); ++w) workers_.emplace_back([this, w] { work(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lk(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkerPool::run(int tasks, const std::function<void(int, int)>& body) {
  std::lock_guard<std::mutex> run_lock(run_mutex_);
  {
    std::lock_guard<std::mutex> lk(mutex_);
    body_ = &body;
    tasks_ = tasks;
    next_ = 0;
    only_ = -1;
    finished_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  for (;;) {
    int task;
    {
      std::lock_guard<std::mutex> lk(mutex_);
      if (next_ >= tasks_) break;
      task = next_++;
    }
    body(task, 0);
  }
  wait_for_workers();
}

void WorkerPool::run_pair(const std::function<void(int)>& body) {
  if (workers_.empty()) {
    body(0);
    body(1);
    return;
  }
  const std::function<void(int, int)> second = [&](int, int) { body(1); };
  std::lock_guard<std::mutex> pair_lock(run_mutex_);
  {
    std::lock_guard<std::mutex> lk(mutex_);
    body_ = &second;
    tasks_ = 1;
    next_ = 0;
    only_ = 1;
    finished_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  body(0);
  bool late;  // worker 1 has not taken body(1)
  {
    std::lock_guard<std::mutex> lk(mutex_);
    late = next_ < tasks_;
    next_ = tasks_;
  }
  if (late) body(1);
  wait_for_workers();
}

void WorkerPool::wait_for_workers() {
  // Every worker takes part in every generation, so none can still be in this one when
  // the next starts. The caller has nothing else to do: it waits a while (kSpinMicros)
  // for the workers' last tasks before it sleeps, since waking from a sleep took longer
  // than that in this VM (20 to 90 us a run of two empty tasks, 2026-12-22), twice a
  // frame, all of it serial.
  const int workers = static_cast<int>(workers_.size());
  spin_until([&] { return finished_.load(std::memory_order_acquire) == workers; }, kSpinMicros);
  std::unique_lock<std::mutex> lk(mutex_);
  done_.wait(lk, [&] { return finished_ == workers; });
  body_ = nullptr;
}

void WorkerPool::work(int worker) {
  uint64_t seen = 0;
  std::unique_lock<std::mutex> lk(mutex_);
  for (;;) {
    // A frame hands the workers two runs (the bands, then the warp) a few microseconds
    // apart, and the next frame's soon after: a worker waits a while (kSpinMicros) for the
    // next run before it sleeps, since a wake-up from a sleep took longer than that in
    // this VM, during which the caller worked alone.
    if (!stop_ && generation_ == seen) {
      lk.unlock();
      spin_until([&] { return stop_ || generation_.load(std::memory_order_relaxed) != seen; },
                 kSpinMicros);
      lk.lock();
    }
    wake_.wait(lk, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const auto* body = body_;
    while (next_ < tasks_ && (only_ < 0 || only_ == worker)) {
      const int task = next_++;
      lk.unlock();
      (*body)(task, worker);
      lk.lock();
    }
    if (++finished_ == static_cast<int>(workers_.size())) done_.notify_one();
  }
}

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hc = std::thread::hardware_concurrency();
  return hc == 0 ? 1 : static_cast<int>(std::min(hc, 64u));
}

void parallel_tasks(int tasks, int threads, WorkerPool* pool,
                    const std::function<void(int)>& body) {
  threads = std::min(resolve_threads(threads), tasks);
  if (threads <= 1) {
    for (int t = 0; t < tasks; ++t) body(t);
  } else if (pool && pool->size() >= threads) {
    pool->run(tasks, [&](int t, int) { body(t); });
  } else {
    std::atomic<int> next{0};
    std::vector<std::thread> spawned;
    for (int w = 0; w < threads; ++w)
      spawned.emplace_back([&] {
        for (int t; (t = next.fetch_add(1)) < tasks;) body(t);
      });
    for (auto& th : spawned) th.join();
  }
}

void run_on_two(WorkerPool* pool, const std::function<void(int)>& body) {
  if (pool && pool->size() >= 2) return pool->run_pair(body);
  std::thread other([&] { body(1); });
  body(0);
  other.join();
}

void run_halves(int tasks, WorkerPool* pool, const std::function<void(int)>& body,
                const std::function<void()>& before) {
  const int mid = tasks / 2;
  TwoEndedQueue halves[2] = {TwoEndedQueue(mid), TwoEndedQueue(tasks - mid)};
  // a half's front is at the middle
  const auto task_of = [&](int half, int i) { return half == 0 ? mid - 1 - i : mid + i; };
  run_on_two(pool, [&](int end) {
    if (before) before();
    for (int i; (i = halves[end].take(0)) >= 0;) body(task_of(end, i));
    for (int i; (i = halves[1 - end].take(1)) >= 0;) body(task_of(1 - end, i));
  });
}

}  // namespace sepia
