#include "board_rtl.h"

#include <stdexcept>

namespace sepia {

BoardRtl::BoardRtl(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing,
                   const BoardTrace& trace)
    : Board(name, id, net, timing),
      trace_(trace),
      core_(trace.path.empty() ? make_blend_core_rtl(8) : make_blend_core_rtl_traced()) {
  if (core_->latency_cycles() != timing.pipeline_latency_cycles) {
    throw std::logic_error("board timing's pipeline latency does not match the RTL core's");
  }
  if (!trace_.path.empty()) core_->open_trace(trace_.path);
}

void BoardRtl::on_frame(int frame) {
  if (!trace_.path.empty()) {
    core_->set_tracing(frame >= trace_.first_frame && frame <= trace_.last_frame);
  }
}

void BoardRtl::blend(const uint32_t* front, const uint32_t* back, uint32_t* out, size_t n) {
  front_.assign(front, front + n);
  back_.assign(back, back + n);
  out_.assign(n, 0);
  if (sc_core::sc_time_stamp() < batch_end_) wait(batch_end_ - sc_core::sc_time_stamp());
  // Waveform time is the simulated time, in picoseconds.
  core_->set_trace_time(static_cast<uint64_t>(sc_core::sc_time_stamp().to_seconds() * 1e12 + 0.5),
                        static_cast<uint64_t>(timing_.clock_period.to_seconds() * 1e12 + 0.5));
  core_->begin(front_.data(), back_.data(), out_.data(), n);
  uint64_t spent = 0;
  while (!core_->done()) {
    const uint64_t k = core_->run(timing_.quantum_cycles);
    spent += k;
    cycles_ += k;
    wait(timing_.clock_period * static_cast<double>(k));
    batch_end_ = sc_core::sc_time_stamp() +
                 timing_.clock_period * static_cast<double>(timing_.quantum_cycles - k);
    if (spent > kTileCycleLimit) {
      SC_REPORT_ERROR(name(), "blend core hung: a tile did not finish within the cycle limit");
      return;
    }
  }
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<uint32_t>(out_[i]);
}

}  // namespace sepia
