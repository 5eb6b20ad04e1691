// A flat record of plain values, as the ranks of a spread run exchange them (window_sync.cpp:
// a window's sends; app/sim_rank_frames.cpp: a frame's base planes). Every rank runs the
// same build on the same kind of machine (README, "Across processes and hosts"), so values
// go as their bytes, with no conversion.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace sepia {

class ByteWriter {
 public:
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <typename T>
  void put_vec(const std::vector<T>& v) {
    put<uint64_t>(v.size());
    const auto* p = reinterpret_cast<const uint8_t*>(v.data());
    bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
  }
  std::vector<uint8_t> bytes;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<uint8_t>& b) : b_(b) {}
  bool done() const { return at_ == b_.size(); }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> get_vec() {
    const auto n = get<uint64_t>();
    need(n * sizeof(T));
    std::vector<T> v(n);
    // an empty vector's data() may be null, which memcpy must not be given (UBSan)
    if (n) std::memcpy(v.data(), b_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }

 private:
  void need(size_t n) const {
    if (b_.size() - at_ < n) throw std::runtime_error("rank exchange: a truncated record");
  }
  const std::vector<uint8_t>& b_;
  size_t at_ = 0;
};

}  // namespace sepia
