#include "sim_options.h"

#include <CLI/CLI.hpp>

#include <iostream>

namespace sepia {
namespace {

// "WxH" with both in [1, 8192].
std::string parse_image_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    size_t used_w = 0, used_h = 0;
    w = std::stoi(s.substr(0, x), &used_w);
    h = std::stoi(s.substr(x + 1), &used_h);
    if (used_w != x || used_h != s.size() - x - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    return "--image: '" + s + "' is not WIDTHxHEIGHT (e.g. 256x256)";
  }
  if (w < 1 || h < 1 || w > 8192 || h > 8192) {
    return "--image: " + s + " is out of range (each side 1..8192)";
  }
  return {};
}

}  // namespace

int parse_sim_options(int argc, char** argv, SimOptions& opts) {
  CLI::App app{
      "sepia-sim: hardware-in-the-loop co-simulation of the Sepia-2 volume-rendering cluster.\n"
      "Each node's SBP streams through a Verilated Sepia-2 blend core (SystemC host model),\n"
      "the boards blend front to back along a daisy chain, and the final image is checked\n"
      "bit for bit against the golden model. Writes frame PNGs and report.json under --out.",
      "sepia-sim"};
  app.option_defaults()->always_capture_default();
  std::string image = std::to_string(opts.width) + "x" + std::to_string(opts.height);
  app.add_option("--out", opts.out_dir, "Output folder for frame PNGs and report.json");
  app.add_option("--nodes", opts.nodes, "Number of rendering nodes (boards in the chain)")
      ->check(CLI::Range(1, 64));
  app.add_option("--frames", opts.frames, "Number of frames to simulate")
      ->check(CLI::Range(1, 100000));
  app.add_option("--image", image, "SBP size in pixels, WIDTHxHEIGHT");
  app.add_option("--tile", opts.tile_size, "Tile edge in pixels (SBP tiles stream one by one)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--fidelity", opts.fidelity,
                 "golden: C++ golden model only; rtl: every board is the Verilated RTL")
      ->check(CLI::IsMember({"golden", "rtl"}));
  app.add_option("--quantum", opts.quantum_cycles,
                 "Cycles the RTL runs between SystemC synchronisations (temporal decoupling)")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 30));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    for (auto& ch : what) {
      if (ch == '\n') ch = ' ';
    }
    std::cerr << "sepia-sim: error: " << what << " (see --help)\n";
    return 2;
  }
  const std::string err = parse_image_size(image, opts.width, opts.height);
  if (!err.empty()) {
    std::cerr << "sepia-sim: error: " << err << "\n";
    return 2;
  }
  return -1;
}

}  // namespace sepia
