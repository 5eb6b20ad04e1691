// Worker threads for the rtl boards' batches: a board submits the cycles it clocks until
// its next synchronisation, yields to SystemC for a delta (so every other board due at
// that time submits its own), then joins. A batch touches only its own board's driver
// and Verilated model (each with its own VerilatedContext), so batches run in any order,
// on any thread, with the same result; every SystemC call stays on the kernel's thread.
//
// threads counts the kernel's thread too: 1 spawns no worker and join() runs the batch on
// the caller, by the same path as any other count.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace sepia {

class BatchPool {
 public:
  struct Task;
  using Ticket = std::shared_ptr<Task>;

  explicit BatchPool(int threads);  // 0: one a hardware thread
  ~BatchPool();                     // joins the workers, after the tasks queued
  BatchPool(const BatchPool&) = delete;
  BatchPool& operator=(const BatchPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Queues fn for a worker.
  Ticket submit(std::function<void()> fn);
  // Returns once fn has run: here, if no worker has taken it yet; while a worker runs it,
  // this thread runs other queued tasks, or waits. Rethrows what fn threw. True if a
  // worker ran it (which depends on the machine's load, never on a result).
  bool join(const Ticket& t);

 private:
  void work();
  void run_claimed(Task& t);  // runs t (claimed by this thread), marks it done

  std::mutex mutex_;
  std::condition_variable wake_;  // a task queued, or stop
  std::condition_variable done_;  // a task finished
  std::deque<Ticket> queue_;      // guarded by mutex_; may hold tasks join() claimed
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace sepia
