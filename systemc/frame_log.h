// A per-frame record (a latency, a status byte, a count) that does not grow the process: its
// newest kChunk entries stay in memory, and each full chunk before them goes to an unnamed
// temporary file. A run of 10^5 frames then holds as much memory as one of 10^3 (the streaming
// contract, tests/check_streaming_memory.py), while report.json still lists every frame.
//
// Reads are by index, as a vector's (a chunk read back from the file is cached, so a report's
// pass in frame order reads each chunk once); not thread-safe, even for reads, because of that
// cache. If no temporary file can be made, the chunks stay in memory: nothing is lost, the run
// just keeps growing by a few bytes a frame.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sepia {

template <class T>
class FrameLog {
  static_assert(std::is_trivially_copyable_v<T>, "FrameLog spills raw bytes");

 public:
  static constexpr size_t kChunk = 4096;

  FrameLog() = default;
  FrameLog(std::initializer_list<T> init) {
    for (const T& v : init) push_back(v);
  }
  // A moved-from log is empty, as a moved-from vector is in practice.
  FrameLog(FrameLog&& o) noexcept { *this = std::move(o); }
  FrameLog& operator=(FrameLog&& o) noexcept {
    if (this == &o) return *this;
    tail_ = std::move(o.tail_);
    chunks_ = std::exchange(o.chunks_, 0);
    file_ = std::move(o.file_);
    no_file_ = std::exchange(o.no_file_, false);
    kept_ = std::move(o.kept_);
    cache_ = std::move(o.cache_);
    cached_ = std::exchange(o.cached_, kNone);
    o.tail_.clear();
    o.kept_.clear();
    return *this;
  }
  // A deep copy: the copy appends to its own file, never into the one it was copied from.
  FrameLog(const FrameLog& o) {
    for (size_t i = 0; i < o.size(); ++i) push_back(o[i]);
  }
  FrameLog& operator=(const FrameLog& o) {
    if (this != &o) *this = FrameLog(o);
    return *this;
  }

  void push_back(T v) {
    tail_.push_back(v);
    if (tail_.size() == kChunk) spill();
  }
  size_t size() const { return chunks_ * kChunk + tail_.size(); }
  bool empty() const { return size() == 0; }
  T operator[](size_t i) const {
    const size_t c = i / kChunk;
    if (c == chunks_) return tail_[i % kChunk];
    if (!file_) return kept_[i];
    if (c != cached_) {
      cache_.resize(kChunk);
      const size_t bytes = kChunk * sizeof(T);
      const ssize_t got = ::pread(fileno(file_.get()), cache_.data(), bytes,
                                  static_cast<off_t>(c * bytes));
      if (got != static_cast<ssize_t>(bytes)) {
        throw std::runtime_error("frame log: cannot read back chunk " + std::to_string(c) +
                                 " from its temporary file: " + std::strerror(errno));
      }
      cached_ = c;
    }
    return cache_[i % kChunk];
  }
  T at(size_t i) const {
    if (i >= size()) {
      throw std::out_of_range("frame log: frame " + std::to_string(i) + " of " +
                              std::to_string(size()));
    }
    return (*this)[i];
  }
  T back() const { return (*this)[size() - 1]; }
  // Entries held in memory (the tests' measure that the chunks went to the file).
  size_t in_memory() const { return tail_.size() + kept_.size(); }
  std::vector<T> to_vector() const {
    std::vector<T> v(size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = (*this)[i];
    return v;
  }
  friend bool operator==(const FrameLog& a, const FrameLog& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (!(a[i] == b[i])) return false;
    }
    return true;
  }
  friend bool operator!=(const FrameLog& a, const FrameLog& b) { return !(a == b); }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::vector<T> tail_;  // entries chunks_ * kChunk on
  size_t chunks_ = 0;    // full chunks before tail_, in file_ (or kept_ without one)
  std::unique_ptr<std::FILE, Closer> file_;
  bool no_file_ = false;  // tmpfile() failed once: keep the chunks in kept_ from then on
  std::vector<T> kept_;
  mutable std::vector<T> cache_;
  static constexpr size_t kNone = static_cast<size_t>(-1);
  mutable size_t cached_ = kNone;

  void spill() {
    if (!file_ && !no_file_ && chunks_ == 0) {
      file_.reset(std::tmpfile());
      no_file_ = !file_;
    }
    const size_t bytes = kChunk * sizeof(T);
    if (file_ && ::pwrite(fileno(file_.get()), tail_.data(), bytes,
                          static_cast<off_t>(chunks_ * bytes)) == static_cast<ssize_t>(bytes)) {
      ++chunks_;
      tail_.clear();
      return;
    }
    // No file, or a write that failed (a full disk): from here on in memory, with what the
    // file holds read back into it, so every frame is still there.
    if (file_) {
      kept_ = to_vector_spilled();
      file_.reset();
      no_file_ = true;
    }
    kept_.insert(kept_.end(), tail_.begin(), tail_.end());
    ++chunks_;
    tail_.clear();
  }
  std::vector<T> to_vector_spilled() const {
    std::vector<T> v(chunks_ * kChunk);
    for (size_t i = 0; i < v.size(); ++i) v[i] = (*this)[i];
    return v;
  }
};

}  // namespace sepia
