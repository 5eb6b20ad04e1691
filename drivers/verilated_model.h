// One Verilated model with a context of its own, as every driver here holds one: a $stop
// (an RTL assertion) only sets gotFinish, which the driver turns into an exception, and
// each eval and the model's destruction run with the thread's context pointed at this
// model's (Verilator 5 records $stop, and frees scopes, through the thread's context, so
// models may be evaluated and destroyed in any order).
#pragma once

#include <memory>

#include "rtl_coverage.h"

namespace sepia {

template <class V>
class VerilatedModel {
 public:
  explicit VerilatedModel(bool traced = false) {
    if (traced) ctx_.traceEverOn(true);
    ctx_.fatalOnError(false);
    v_ = std::make_unique<V>(&ctx_);
  }
  ~VerilatedModel() {
    write_rtl_coverage(ctx_);  // only under SEPIA_RTL_COVERAGE (rtl_coverage.h)
    Verilated::threadContextp(&ctx_);
    v_.reset();
  }
  VerilatedModel(const VerilatedModel&) = delete;
  VerilatedModel& operator=(const VerilatedModel&) = delete;

  void eval() {
    Verilated::threadContextp(&ctx_);
    v_->eval();
  }
  // A batch of evals with nothing else evaluated between (BoardDriver's cycle loop): the
  // thread's context set once, by enter(), before them; eval_entered() leaves it alone.
  void enter() { Verilated::threadContextp(&ctx_); }
  void eval_entered() { v_->eval(); }
  bool stopped() const { return ctx_.gotFinish(); }
  V* operator->() { return v_.get(); }
  V& model() { return *v_; }
  VerilatedContext& context() { return ctx_; }

 private:
  VerilatedContext ctx_;
  std::unique_ptr<V> v_;
};

}  // namespace sepia
