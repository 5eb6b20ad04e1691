// The ceiling for simulation speed: the same Verilated board top clocked by a plain C++
// loop (BoardDriver), with no SystemC, no network model and no mailboxes. sepia-sim runs
// it in the same process as the co-simulation, so the two cycles/s figures are measured
// on the same machine under the same load, and their ratio is what the co-simulation's
// overhead costs.
#pragma once

#include <cstdint>

namespace sepia {

// Streams frames of `tiles` network tiles blended with as many local tiles of
// tile_words pixels through the board, flat out, until at least `cycles` cycles have
// been clocked, `repeats` times; returns the median cycles per wall-clock second.
double plain_loop_cycles_per_second(uint64_t cycles, unsigned tile_words, int repeats = 3);

}  // namespace sepia
