// --trace-on-mismatch: the first wrong frame run again with the board where it first went
// wrong traced. SystemC elaborates once a process, so the re-run is a child sepia-sim
// (this same program) with the run's resolved options (its report's `config`) and the
// trace flags added. It runs the same frames up to the wrong one (and any later frame
// whose tick falls before the wrong one completed, whose traffic could delay it), on the
// same rtl boards, so its pixels and cycles are the run's own: it finds the same first
// mismatch, which is checked, and its save files put a marker at that tile's cycle.
#pragma once

#include <string>
#include <vector>

#include "cluster_run.h"
#include "sim_mismatch.h"
#include "sim_options.h"

namespace sepia {

struct MismatchTrace {
  std::string dir;                      // OUT/mismatch: the child's --out
  std::string trace;                    // OUT/mismatch/frameF.boardB.fst
  std::vector<std::string> save_files;  // one per view, beside it
  std::string log;                      // the child's output
  int frames = 0;                       // frames the child ran
  bool same = false;                    // the child found the very same first mismatch
};

// Runs the child and prints what it wrote and the gtkwave commands. Throws
// std::runtime_error if the child cannot run or wrote no trace.
MismatchTrace trace_mismatch(const SimOptions& opt, const Mismatch& m, const ClusterResult& r);

}  // namespace sepia
