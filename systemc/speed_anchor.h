// The ceiling for simulation speed: the same Verilated blend core clocked by a plain C++
// loop, with no SystemC, no network and no tiles. sepia-sim runs it in the same process
// as the co-simulation, so the two cycles/s figures are measured on the same machine
// under the same load, and their ratio is what the co-simulation's overhead costs.
#pragma once

#include <cstdint>

namespace sepia {

// Streams `pixels` random pixel pairs through the core, `chunk` at a time (the tile size,
// so that both runs touch the same amount of memory per batch), `repeats` times; returns
// the median cycles per wall-clock second.
double plain_loop_cycles_per_second(uint64_t pixels, uint64_t chunk, int repeats = 3);

}  // namespace sepia
