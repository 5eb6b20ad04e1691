// sepia-sim's command line (CLI11). The flag names are a contract: see DESIGN.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sepia {

struct SimOptions {
  std::string out_dir = "sepia-out";
  std::string scene = "layers";
  int nodes = 4;
  int frames = 1;
  int width = 256, height = 256;
  int tile_size = 32;
  std::string fidelity = "rtl";       // default level of every board
  std::vector<int> rtl_boards;        // boards at rtl whatever the default
  std::string topology = "switched";  // chain | switched
  uint64_t quantum_cycles = 256;
  double frame_hz = 30.0;
  bool quiet = false;
};

// Parses argv into opts. Returns -1 to go on, else the exit code to return now (0 after
// --help; 2 after one "sepia-sim: error: ..." line on stderr).
int parse_sim_options(int argc, char** argv, SimOptions& opts);

}  // namespace sepia
