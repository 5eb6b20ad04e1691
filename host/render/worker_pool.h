// A fixed set of worker threads that run the bands of one render (or the rows of one
// warp) at a time. Spawning and joining two std::threads costs about 0.2 ms here, a
// tenth of a brainsmall frame, so the renderer reuses these instead when it has one.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sepia {

class WorkerPool {
 public:
  // `threads` in all, the calling thread included (so threads - 1 are spawned).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls body(task, worker) for every task in [0, tasks), worker in [0, size()) naming
  // the thread (0 = the caller), and returns when all have returned. Runs from several
  // threads are serialized; body must not call run() on the same pool.
  void run(int tasks, const std::function<void(int, int)>& body);

  // Calls body(0) on the caller and body(1) on worker 1 (the same thread run after run),
  // each once, and returns when both have returned; if worker 1 has not started body(1)
  // when the caller is done with body(0) (it was asleep, or without a core on a loaded
  // machine), the caller runs it. Serialized with run() as runs are with each other.
  void run_pair(const std::function<void(int)>& body);

 private:
  void work(int worker);
  void wait_for_workers();  // the end of a run: until every worker has seen it

  std::mutex run_mutex_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* body_ = nullptr;
  int tasks_ = 0;
  int next_ = 0;  // guarded by mutex_
  int only_ = -1;  // guarded by mutex_: the one worker (other than the caller) that takes tasks, or -1: any
  std::atomic<int> finished_{0};  // written under mutex_; run() also spins on it
  std::atomic<uint64_t> generation_{0};  // written under mutex_; workers also spin on it
  std::atomic<bool> stop_{false};  // written under mutex_
  std::vector<std::thread> workers_;
};

// A spin-wait's pause (the other hardware thread, or a sibling, gets the core's time): some
// 19 ns on the machine of bench/README.md.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Waits until done() holds, for at most about `us` microseconds, and returns done(): 256
// pauses first (a hand-off that comes within some 5 us costs no system call), then yields,
// which give the core to whatever else is runnable on a loaded machine, where a pause would
// keep it from them.
template <class Done>
bool spin_until(Done done, int us) {
  for (int i = 0; i < 256; ++i) {
    if (done()) return true;
    cpu_relax();
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(us);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::yield();
  }
  return true;
}

// 0: all hardware threads (at most 64); otherwise `threads`.
int resolve_threads(int threads);

// Calls body(task) for every task in [0, tasks) on `threads` threads (0: all hardware
// threads): on the caller alone for one, on the pool's when it has at least that many,
// else on threads started for the call. Tasks go out in order as threads free up.
void parallel_tasks(int tasks, int threads, WorkerPool* pool,
                    const std::function<void(int)>& body);

// Tasks [0, tasks) taken from both ends: end 0 takes 0, 1, 2, ..., end 1 takes tasks - 1,
// tasks - 2, ..., each task once, until they meet. With one thread at each end, each
// thread's tasks are one contiguous block, and the same block call after call where the
// tasks' costs change little between calls: what a task writes stays in the cache of the
// core that wrote it the call before, and a later step can read it on that core. Between
// the two vCPUs of bench/README.md's machine, reading 512 KB the other core had just
// written took 21 us against 7.5 us for the core's own (2026-12-22), so a shared counter,
// which sends each task to whichever thread is free, moved the data between the cores.
// run_halves takes each of its halves so: its own thread's from one end, the other
// thread's from the other.
class TwoEndedQueue {
 public:
  explicit TwoEndedQueue(int tasks) : range_(static_cast<uint32_t>(std::max(0, tasks))) {}
  // the next task of `end` (0: the front, else the back), or -1 once none is left
  int take(int end) {
    uint64_t r = range_.load(std::memory_order_relaxed);
    for (;;) {
      const uint32_t lo = static_cast<uint32_t>(r >> 32), hi = static_cast<uint32_t>(r);
      if (lo >= hi) return -1;
      const uint64_t next = end == 0 ? r + (uint64_t{1} << 32) : r - 1;
      if (range_.compare_exchange_weak(r, next, std::memory_order_acq_rel,
                                       std::memory_order_relaxed))
        return static_cast<int>(end == 0 ? lo : hi - 1);
    }
  }

 private:
  std::atomic<uint64_t> range_;  // the tasks left: [high 32 bits, low 32 bits)
};

// Calls body(0) on the caller and body(1) on another thread (the pool's worker 1, the same
// thread call after call, if the pool has two threads or more: WorkerPool::run_pair; else
// a thread started for the call), each once, and returns when both have returned. If the
// pool's worker is late, the caller runs body(1) too, after body(0): the bodies must not
// wait for each other.
void run_on_two(WorkerPool* pool, const std::function<void(int)>& body);

// Tasks [0, tasks) on two threads (run_on_two), each its half: the caller [0, tasks / 2),
// from tasks / 2 - 1 down to 0, the other thread [tasks / 2, tasks), from tasks / 2 up;
// then each takes what is left of the other's half from its far end (tasks - 1 down, or 0
// up), each half a TwoEndedQueue. Each thread keeps its half call after call but for
// what it shares at the end, and where the tasks in the middle cost the most (a render's
// bands through the head, the warp's rows across it) the dear ones go first and the cheap
// edges, shared, last, so both threads end together. Taken from both ends inwards, the
// threads met in the middle, on the dearest tasks, and one ended up to 28 us after the
// other (bench/README.md, 2026-12-22). before(), if set, runs on each thread before its
// tasks.
void run_halves(int tasks, WorkerPool* pool, const std::function<void(int)>& body,
                const std::function<void()>& before = nullptr);

}  // namespace sepia
