#include "batch_pool.h"

#include <chrono>
#include <utility>

#include "worker_pool.h"

namespace sepia {

struct BatchPool::Task {
  std::function<uint64_t()> fn;
  uint64_t work = 0;  // what fn returned, written by the runner before done
  bool claimed = false, done = false, by_worker = false, shared = false;  // under mutex_
  std::exception_ptr error;  // written by the runner before done
};

BatchPool::Stats& BatchPool::Stats::operator+=(const Stats& o) {
  batches += o.batches;
  rounds += o.rounds;
  work += o.work;
  handoffs += o.handoffs;
  shared_batches += o.shared_batches;
  shared_work += o.shared_work;
  by_worker += o.by_worker;
  worker_work += o.worker_work;
  batch_seconds += o.batch_seconds;
  idle_wakes += o.idle_wakes;
  kernel_waits += o.kernel_waits;
  kernel_wait_seconds += o.kernel_wait_seconds;
  return *this;
}

BatchPool::BatchPool(int threads) {
  for (int w = 1; w < resolve_threads(threads); ++w) workers_.emplace_back([this] { work(); });
}

BatchPool::~BatchPool() {
  {
    std::lock_guard<std::mutex> lk(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

BatchPool::Stats BatchPool::stats() const {
  std::lock_guard<std::mutex> lk(mutex_);
  return stats_;
}

BatchPool::Ticket BatchPool::submit(std::function<uint64_t()> fn) {
  auto t = std::make_shared<Task>();
  t->fn = std::move(fn);
  ++stats_.batches;
  round_open_ = true;
  if (!workers_.empty()) pending_.push_back(t);  // else join() runs it
  return t;
}

void BatchPool::hand_off() {
  if (pending_.size() < 2) {  // a lone batch: join() clocks it here
    pending_.clear();
    return;
  }
  {
    std::lock_guard<std::mutex> lk(mutex_);
    for (Ticket& t : pending_) {
      t->shared = true;
      queue_.push_back(std::move(t));
    }
    ++stats_.handoffs;
    stats_.shared_batches += pending_.size();
  }
  pending_.clear();
  wake_.notify_one();
}

void BatchPool::run_claimed(Task& t) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    t.work = t.fn();
  } catch (...) {
    t.error = std::current_exception();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  {
    std::lock_guard<std::mutex> lk(mutex_);
    t.done = true;
    stats_.work += t.work;
    stats_.batch_seconds += s;
    if (t.shared) stats_.shared_work += t.work;
    if (t.by_worker) stats_.worker_work += t.work;
  }
  done_.notify_all();
}

bool BatchPool::join(const Ticket& t) {
  if (round_open_) {
    round_open_ = false;
    ++stats_.rounds;
    hand_off();
  }
  std::unique_lock<std::mutex> lk(mutex_);
  if (!t->claimed) {
    t->claimed = true;
    lk.unlock();
    run_claimed(*t);
    lk.lock();
  }
  while (!t->done) {
    // A worker has ours: clock the round's others from the front rather than sit idle.
    Ticket other;
    while (!queue_.empty() && !other) {
      other = std::move(queue_.front());
      queue_.pop_front();
      if (other->claimed) other.reset();
    }
    if (other) {
      other->claimed = true;
      lk.unlock();
      run_claimed(*other);
      lk.lock();
    } else {
      const auto w0 = std::chrono::steady_clock::now();
      done_.wait(lk, [&] { return t->done || !queue_.empty(); });
      ++stats_.kernel_waits;
      stats_.kernel_wait_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    }
  }
  const bool by_worker = t->by_worker;
  lk.unlock();
  if (t->error) std::rethrow_exception(t->error);
  return by_worker;
}

void BatchPool::work() {
  std::unique_lock<std::mutex> lk(mutex_);
  for (;;) {
    wake_.wait(lk, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stop_, and nothing left
    bool ran = false;
    // From the back: the kernel's thread clocks the round from the front.
    while (!queue_.empty()) {
      Ticket t = std::move(queue_.back());
      queue_.pop_back();
      if (t->claimed) continue;
      t->claimed = t->by_worker = true;
      ++stats_.by_worker;
      ran = true;
      lk.unlock();
      run_claimed(*t);
      lk.lock();
    }
    if (!ran) ++stats_.idle_wakes;
  }
}

}  // namespace sepia
