// Worker threads for the rtl boards' batches: a board submits the cycles it clocks until
// its next synchronisation, yields to SystemC for a delta (so every other board due at
// that time submits its own), then joins. A batch touches only its own board's driver
// and Verilated model (each with its own VerilatedContext), so batches run in any order,
// on any thread, with the same result; every SystemC call stays on the kernel's thread.
//
// Hand-offs by round: the batches submitted since the last join (one round: the boards
// due at one time) go to the workers together, at the first join after them, with one
// wake-up, and only when there are two or more. A lone batch is clocked by the kernel's
// thread at once: waking a worker for it costs more than the batch (a board at rest
// stops its batch early, so most are short), and the kernel would only wait for it. In a
// round the kernel's thread takes batches from the front (the order the boards join in),
// a worker from the back, so the kernel waits at most for the one batch a worker is
// still clocking when the kernel's share runs out. (Once, every batch woke a worker as
// it was submitted, and 2 threads ran slower than 1: bench/README.md.)
//
// threads counts the kernel's thread too: 1 spawns no worker and join() runs the batch on
// the caller, by the same path as any other count.
#pragma once

#include <condition_variable>
#include <cstdint>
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

  // Where the time goes. batches, rounds, work and the shared ones are the simulation's (the
  // same at every thread count); the others measure the machine (which thread got there
  // first, and how long things took). Work is what the batches return (board cycles).
  struct Stats {
    uint64_t batches = 0;                          // submitted
    uint64_t rounds = 0;                           // groups of batches submitted before a join
    uint64_t work = 0;                             // of every batch
    uint64_t handoffs = 0;                         // rounds offered to the workers (a wake-up each)
    uint64_t shared_batches = 0, shared_work = 0;  // of the rounds offered (at 1 thread: 0)
    uint64_t by_worker = 0, worker_work = 0;       // batches a worker clocked, their work
    double batch_seconds = 0;        // inside the batches, summed over threads (steady clock)
    uint64_t idle_wakes = 0;         // a worker woke to find its round already clocked
    uint64_t kernel_waits = 0;       // the kernel's thread slept for a worker's batch
    double kernel_wait_seconds = 0;  // ... for so long in all (steady clock)
    Stats& operator+=(const Stats& o);
  };

  explicit BatchPool(int threads);  // 0: one a hardware thread
  ~BatchPool();                     // joins the workers, after the tasks queued
  BatchPool(const BatchPool&) = delete;
  BatchPool& operator=(const BatchPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Holds fn for the next round (the kernel's thread only, as join).
  Ticket submit(std::function<uint64_t()> fn);  // fn returns its work
  // Returns once fn has run: here, if no worker has taken it yet; while a worker runs it,
  // this thread runs other queued tasks, or waits. Rethrows what fn threw. True if a
  // worker ran it (which depends on the machine's load, never on a result).
  bool join(const Ticket& t);

  Stats stats() const;

 private:
  void work();
  void hand_off();            // the round pending_ holds, to the queue (and a worker)
  void run_claimed(Task& t);  // runs t (claimed by this thread), marks it done

  mutable std::mutex mutex_;
  std::condition_variable wake_;  // a round queued, or stop
  std::condition_variable done_;  // a task finished
  std::deque<Ticket> queue_;      // guarded by mutex_; may hold tasks join() claimed
  std::vector<Ticket> pending_;   // the kernel's thread's: submitted, not yet queued
  bool round_open_ = false;       // the kernel's thread's: submitted since the last join
  bool stop_ = false;
  Stats stats_;  // batches, rounds, handoffs, kernel_*: the kernel's thread's; the rest under
                 // mutex_
  std::vector<std::thread> workers_;
};

}  // namespace sepia
