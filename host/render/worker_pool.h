// A fixed set of worker threads that run the bands of one render (or the rows of one
// warp) at a time. Spawning and joining two std::threads costs about 0.2 ms here, a
// tenth of a brainsmall frame, so the renderer reuses these instead when it has one.
#pragma once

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

 private:
  void work(int worker);

  std::mutex run_mutex_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* body_ = nullptr;
  int tasks_ = 0;
  int next_ = 0;  // guarded by mutex_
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

}  // namespace sepia
