// profile_board: the bare loop of BoardDriver::bare_cycles_per_second (out of reset, inputs
// idle, the clock toggled: one eval a cycle, at clk 1, the clock's memory set to 0 between,
// drivers/clock_edge_memory.h), on a board top that bench/profile_board.sh verilated on its
// own as Vprof, so that callgrind counts the model's instructions a cycle with nothing
// else in the program.
//   profile_board CYCLES [settle]   (CYCLES 0: only construct and reset, the baseline to
//                                    subtract; settle: an eval at clk 0 too, as before)
#include <verilated.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "Vprof.h"
#include "Vprof___024root.h"
#include "clock_edge_memory.h"

int main(int argc, char** argv) {
  const unsigned long long cycles = argc > 1 ? std::strtoull(argv[1], nullptr, 0) : 1000000;
  const bool settle = argc > 2 && std::string(argv[2]) == "settle";
  VerilatedContext ctx;
  ctx.fatalOnError(false);
  auto m = std::make_unique<Vprof>(&ctx);
  m->rst_ni = 0;
  m->csr_we_i = m->net_rx_tvalid_i = m->loc_valid_i = m->net_tx_credit_i = 0;
  m->net_tx_tready_i = 1;
  for (int i = 0; i < 4; ++i) {
    m->clk_i = i & 1;
    m->eval();
  }
  m->rst_ni = 1;
  const auto t0 = std::chrono::steady_clock::now();
  for (unsigned long long k = 0; k < cycles; ++k) {
    m->clk_i = 0;
    if (settle) {
      m->eval();
    } else {
      sepia::forget_clock_high(m->rootp);
    }
    m->clk_i = 1;
    m->eval();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (cycles && s > 0) std::printf("%.2f M cycles/s\n", cycles / s / 1e6);
  return ctx.gotFinish() ? 1 : 0;
}
