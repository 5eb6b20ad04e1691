// The Sepia-2 board at rtl fidelity: the Verilated blend core, clocked in batches.
//
// The core is clocked by a plain C++ loop for `quantum_cycles` at a time, and SystemC
// time advances by that many clock periods between batches (temporal decoupling): one
// synchronisation per quantum, not one event per cycle. The price is timing accuracy:
// when a tile finishes k cycles into a batch, the board is next synchronised only at the
// batch's end, so work that arrives in the remaining quantum - k cycles waits for it (an
// idle core is clock-gated: those cycles are waited, not clocked). Quantum 1 is exact.
#pragma once

#include <memory>
#include <string>

#include "blend_rtl.h"
#include "board.h"

namespace sepia {

// Waveforms of one board: written to `path` for the frames first..last only.
struct BoardTrace {
  std::string path;  // empty: not traced (the untraced model, at full speed)
  int first_frame = 0, last_frame = 1 << 30;
};

class BoardRtl final : public Board {
 public:
  BoardRtl(sc_core::sc_module_name name, int id, Network& net, const BoardTiming& timing,
           const BoardTrace& trace = {});
  const char* fidelity() const override { return "rtl"; }
  uint64_t handshake_violations() const { return core_->handshake_violations(); }

 protected:
  void blend(const uint32_t* front, const uint32_t* back, uint32_t* out, size_t n) override;
  void on_frame(int frame) override;

 private:
  BoardTrace trace_;
  std::unique_ptr<BlendRtl> core_;
  std::vector<uint64_t> front_, back_, out_;
  sc_core::sc_time batch_end_ = sc_core::SC_ZERO_TIME;  // end of the batch last clocked
  static constexpr uint64_t kTileCycleLimit = 1u << 24;  // longer is a hang
};

}  // namespace sepia
