// libFuzzer: sepia-sim's command line (app/sim_options.h). The input is argv, its
// arguments separated by NUL bytes. parse_sim_options must never crash or let an
// exception out: it returns -1 (go on), 0 (--help) or 2 (one error line). When it says go
// on, the options must be ones the run can use: every number finite and within the
// range --help states, every board id below --nodes, tiles that fit an rtl board's slot.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "board_driver.h"
#include "sim_options.h"

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_sim_options: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"sepia-sim"};
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(static_cast<char>(data[i]));
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) return 0;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  sepia::SimOptions o;
  const int rc = sepia::parse_sim_options(static_cast<int>(args.size()), argv.data(), o);
  if (rc != -1 && rc != 0 && rc != 2) finding("return code other than -1, 0, 2");
  if (rc != -1) return 0;
  auto finite_in = [](double v, double lo, double hi) {
    return std::isfinite(v) && v >= lo && v <= hi;
  };
  if (!finite_in(o.yaw_deg, -360, 360) || !finite_in(o.pitch_deg, -360, 360) ||
      !finite_in(o.orbit_deg, -360, 360) || !finite_in(o.frame_hz, 0.1, 1000))
    finding("a floating-point option is not finite or out of range");
  if (o.nodes < 1 || o.nodes > 4096 || o.frames < 1 || o.frames > 100000 || o.width < 1 ||
      o.height < 1 || o.width > 8192 || o.height > 8192 || o.tile_size < 1 || o.tile_size > 1024 ||
      o.volume_size < 4 || o.volume_size > 1024 || o.quantum_cycles < 1 ||
      o.quantum_cycles > (uint64_t{1} << 30))
    finding("an integer option is out of range");
  for (int b : o.rtl_boards) {
    if (b < 0 || b >= o.nodes) finding("--rtl-boards id out of range");
  }
  for (int b : o.trace_boards) {
    if (b < 0 || b >= o.nodes) finding("--trace-boards id out of range");
  }
  if (o.trace_first < 0 || o.trace_last < o.trace_first) finding("bad trace frame window");
  const bool any_rtl =
      o.fidelity == sepia::Fidelity::Rtl || o.fidelity == sepia::Fidelity::Auto ||
      !o.rtl_boards.empty() || !o.trace_path.empty();
  if (any_rtl && static_cast<unsigned>(o.tile_size * o.tile_size) > sepia::BoardDriver::kSlotWords)
    finding("a tile larger than an rtl board's receive slot");
  return 0;
}
