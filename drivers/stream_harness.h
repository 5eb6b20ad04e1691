// One valid/ready harness for the C++ drivers of Verilated models (no SystemC, no
// Verilator headers): a source and a sink, each with a pluggable pause generator, and a
// handshake checker. The model is cocotbext-axi's AxiStreamSource / AxiStreamSink with
// set_pause_generator(): the generator is asked once a cycle and a true answer pauses
// the source (valid stays low) or the sink (ready goes low) for that cycle.
//
// Who uses it: drivers/board_driver.cpp (the rx link source, the DMA source, the tx sink),
// drivers/blend_rtl_driver.h (the blend core's input source and output sink),
// tests/test_rtl_net.cpp, tests/test_rtl_tile_align.cpp.
//
// A cycle, for a driver that owns the data (the harness holds only handshake state):
//   before the clock's low-phase eval
//     valid = src.drive(have_item);        offer (or keep offering) the current item
//     ready = sink.drive();                accept this cycle or not
//   after the low-phase eval (the model's outputs and ready settled)
//     src.fire(model_ready)                the item was taken this cycle
//     sink.take(model_valid, payload)      a word accepted this cycle; checks the
//                                          model's output rules (Checker below)
//   after the rising edge
//     src.advance() if it fired: the next item may be offered from the next cycle
// (BoardDriver has no low-phase eval: it fires its DMA source after the edge, from the
// handshake the board registered there, loc_taken_o; board_driver.cpp, cycle().)
// Everything is inline: the board driver's cycle loop calls it every clock.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include "stall_rng.h"

namespace sepia::stream {

// Pause generator: percent of the cycles from a StallRng (the drivers' seeded stalls;
// 0 never pauses and draws nothing), or any callable (a test's pattern or its own random
// engine), or never.
class Pause {
 public:
  Pause() = default;
  Pause(StallRng* rng, unsigned percent)
      : rng_(rng), percent_(percent), may_pause_(rng != nullptr && percent > 0) {}
  explicit Pause(std::function<bool()> f) : f_(std::move(f)), may_pause_(static_cast<bool>(f_)) {}
  bool operator()() {
    // One test a cycle for a generator that never pauses (every stall-free run's three).
    if (!may_pause_) return false;
    if (f_) return f_();
    return rng_->chance(percent_);
  }

 private:
  StallRng* rng_ = nullptr;
  unsigned percent_ = 0;
  std::function<bool()> f_;
  bool may_pause_ = false;
};

// The rules a valid/ready source keeps: once valid, valid stays up and the payload
// unchanged until ready. check() is called once a cycle with the stream as sampled at
// the rising edge; it counts (and returns) a cycle that breaks a rule. T needs ==.
template <class T>
class Checker {
 public:
  bool check(bool valid, bool ready, const T& data) {
    const bool bad = held_ && (!valid || !(data == held_data_));
    held_ = valid && !ready;
    if (held_) held_data_ = data;  // read only while held
    violations_ += bad;
    return bad;
  }
  void reset() { held_ = false; }
  bool held() const { return held_; }
  uint64_t violations() const { return violations_; }

 private:
  bool held_ = false;
  T held_data_{};
  uint64_t violations_ = 0;
};

// A source: offers its current item when it has one and its pause generator lets it,
// then holds it (valid up, the driver keeps the payload) until it fires. A pause comes
// only between items. set_withdraw() (tests only) makes it break the rules: while
// offering, at each true answer it drops valid before ready.
class Source {
 public:
  void set_pause_generator(Pause p) { pause_ = std::move(p); }
  void set_withdraw(Pause p) { withdraw_ = std::move(p); }
  // This cycle's valid. have_item: the driver has an item to offer.
  // kNeverPauses: the caller knows neither generator can fire (both stall-free): the
  // same result without calling them.
  template <bool kNeverPauses = false>
  bool drive(bool have_item) {
    if constexpr (kNeverPauses) {
      offering_ = offering_ || have_item;
      return offering_;
    }
    if (!offering_ && have_item && !pause_())
      offering_ = true;
    else if (offering_ && withdraw_())
      offering_ = false;
    return offering_;
  }
  bool offering() const { return offering_; }
  // The item is taken this cycle (sampled after the low-phase eval).
  bool fire(bool ready) {
    fired_ = offering_ && ready;
    return fired_;
  }
  // After the rising edge: true when the item went, and the source is free for the next.
  bool advance() {
    if (!fired_) return false;
    fired_ = false;
    offering_ = false;
    return true;
  }
  void reset() { offering_ = fired_ = false; }

 private:
  Pause pause_, withdraw_;
  bool offering_ = false, fired_ = false;
};

// A sink: ready unless its pause generator says pause, asked once a cycle; take() checks
// the model's source with a Checker and says whether a word was accepted. stall_cycles()
// counts valid && !ready.
template <class T>
class Sink {
 public:
  void set_pause_generator(Pause p) { pause_ = std::move(p); }
  template <bool kNeverPauses = false>
  bool drive() {
    ready_ = kNeverPauses || !pause_();
    return ready_;
  }
  bool ready() const { return ready_; }
  // kNeverPauses: as drive's; ready every cycle, so nothing is held but a word held before
  // (a batch with stalls), which is still checked.
  template <bool kNeverPauses = false>
  bool take(bool valid, const T& data) {
    if constexpr (kNeverPauses) {
      if (check_.held()) check_.check(valid, true, data);
      return valid;
    }
    check_.check(valid, ready_, data);
    stall_cycles_ += valid && !ready_;
    return valid && ready_;
  }
  void reset() {
    check_.reset();
    ready_ = true;
  }
  uint64_t violations() const { return check_.violations(); }
  uint64_t stall_cycles() const { return stall_cycles_; }

 private:
  Pause pause_;
  Checker<T> check_;
  bool ready_ = true;
  uint64_t stall_cycles_ = 0;
};

}  // namespace sepia::stream
