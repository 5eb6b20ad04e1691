#include "batch_pool.h"

#include <utility>

#include "worker_pool.h"

namespace sepia {

struct BatchPool::Task {
  std::function<void()> fn;
  bool claimed = false, done = false, by_worker = false;  // guarded by the pool's mutex_
  std::exception_ptr error;                               // written by the runner before done
};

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

BatchPool::Ticket BatchPool::submit(std::function<void()> fn) {
  auto t = std::make_shared<Task>();
  t->fn = std::move(fn);
  if (workers_.empty()) return t;  // join() runs it
  {
    std::lock_guard<std::mutex> lk(mutex_);
    queue_.push_back(t);
  }
  wake_.notify_one();
  return t;
}

void BatchPool::run_claimed(Task& t) {
  try {
    t.fn();
  } catch (...) {
    t.error = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lk(mutex_);
    t.done = true;
  }
  done_.notify_all();
}

bool BatchPool::join(const Ticket& t) {
  std::unique_lock<std::mutex> lk(mutex_);
  if (!t->claimed) {
    t->claimed = true;
    lk.unlock();
    run_claimed(*t);
    lk.lock();
  }
  while (!t->done) {
    // A worker has ours: help with the others rather than sit idle.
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
      done_.wait(lk);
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
    Ticket t = std::move(queue_.front());
    queue_.pop_front();
    if (t->claimed) continue;
    t->claimed = t->by_worker = true;
    lk.unlock();
    run_claimed(*t);
    lk.lock();
  }
}

}  // namespace sepia
