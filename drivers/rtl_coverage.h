// Writes a Verilated model's line and toggle coverage counts, in a build configured with
// -DSEPIA_RTL_COVERAGE=ON (scripts/rtl_coverage.sh); otherwise does nothing. Counts live
// in the model's VerilatedContext and point into the model, so call it (or hold an
// RtlCoverageWriter declared after the model) while the model still exists. Each call
// writes its own file, $SEPIA_COV_DIR/cov-<pid>-<n>.dat (default: the working directory),
// which verilator_coverage merges.
#pragma once

#include <verilated.h>

#ifdef SEPIA_RTL_COVERAGE
#include <unistd.h>
#include <verilated_cov.h>

#include <atomic>
#include <cstdlib>
#include <string>
#endif

namespace sepia {

inline void write_rtl_coverage(VerilatedContext& ctx) {
#ifdef SEPIA_RTL_COVERAGE
  static std::atomic<unsigned> n{0};
  const char* dir = std::getenv("SEPIA_COV_DIR");
  const std::string path = std::string(dir ? dir : ".") + "/cov-" + std::to_string(getpid()) + "-" +
                           std::to_string(n++) + ".dat";
  ctx.coveragep()->write(path.c_str());
#else
  (void)ctx;
#endif
}

// Writes ctx's counts when it goes out of scope: declare it after the model it covers.
class RtlCoverageWriter {
 public:
  explicit RtlCoverageWriter(VerilatedContext& ctx) : ctx_(ctx) {}
  ~RtlCoverageWriter() { write_rtl_coverage(ctx_); }
  RtlCoverageWriter(const RtlCoverageWriter&) = delete;
  RtlCoverageWriter& operator=(const RtlCoverageWriter&) = delete;

 private:
  VerilatedContext& ctx_;
};

}  // namespace sepia
