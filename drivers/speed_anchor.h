// The ceilings for simulation speed, timed in the same process as the co-simulation (so
// on the same machine under the same load; their ratios are what each layer costs):
//   bare:       the Verilated board top alone, inputs idle, only its clock toggled;
//   plain loop: the same model streaming tiles through BoardDriver, a plain C++ loop with
//               no SystemC, no network model and no mailboxes.
// co-sim / plain loop is then SystemC's and the cluster model's cost, plain loop / bare the
// driver's.
#pragma once

#include <cstdint>

#include "board_driver.h"

namespace sepia {

// Streams frames of 16 network tiles blended with as many local tiles of tile_words
// pixels through the board, flat out, until at least `cycles` cycles have been clocked,
// `repeats` times; returns the median cycles per wall-clock second. *clocked (if given):
// the cycles a sample clocked (whole frames: a little over `cycles`), to turn callgrind's
// instruction counts into counts a cycle.
double plain_loop_cycles_per_second(uint64_t cycles, unsigned tile_words, int repeats = 3,
                                    BoardBuild build = BoardBuild::kFull,
                                    uint64_t* clocked = nullptr);
// BoardDriver::bare_cycles_per_second, `repeats` times: the median.
double bare_cycles_per_second(uint64_t cycles, int repeats = 3,
                              BoardBuild build = BoardBuild::kFull);

}  // namespace sepia
