// sepia-sim: parses the command line, builds the scene and the SystemC top, runs, reports.
//
// The program has its own main() rather than libsystemc's, so that the command line is
// checked (and --help printed) before SystemC initialises and prints its banner.
#include <systemc>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "chain_top.h"
#include "golden_compose.h"
#include "layer_scene.h"
#include "png_io.h"
#include "sim_options.h"

namespace {

struct RunResult {
  std::vector<sepia::ImageRgba8> frames;
  uint64_t board_cycles = 0;
  std::vector<double> latency_ms;
};

RunResult run_rtl(const sepia::SimOptions& opt, const std::vector<sepia::ImageRgba8>& layers) {
  using namespace sc_core;
  sepia::ChainConfig cfg;
  cfg.frames = opt.frames;
  cfg.grid = sepia::TileGrid{opt.width, opt.height, opt.tile_size};
  cfg.board.quantum_cycles = opt.quantum_cycles;
  std::vector<std::vector<sepia::ImageRgba8>> node_frames;
  for (const auto& layer : layers) {
    node_frames.emplace_back(static_cast<size_t>(opt.frames), layer);
  }
  sepia::ChainTop top("top", node_frames, cfg);
  // Generous: every frame tick plus each board streaming every pixel four times over.
  const double pixels = static_cast<double>(opt.width) * opt.height;
  const sc_time limit = cfg.frame_period * static_cast<double>(opt.frames) +
                        cfg.board.clock_period * (4.0 * pixels * (opt.nodes + 1) + 1e6);
  sc_start(limit);
  const auto& disp = top.display();
  if (!disp.complete()) {
    throw std::runtime_error("simulation timed out at " + sc_time_stamp().to_string() +
                             ": the display received " +
                             std::to_string(disp.completion_times().size()) + " of " +
                             std::to_string(opt.frames) + " frames");
  }
  RunResult r;
  r.frames = disp.frames();
  for (const auto& b : top.boards()) r.board_cycles += b->cycles();
  for (int f = 0; f < opt.frames; ++f) {
    const sc_time tick = cfg.frame_period * static_cast<double>(f);
    r.latency_ms.push_back((disp.completion_times()[static_cast<size_t>(f)] - tick).to_seconds() *
                           1e3);
  }
  return r;
}

}  // namespace

// libsystemc.so references sc_main; this program's main() does not call it.
extern "C" int sc_main(int, char**) { return 1; }

int main(int argc, char** argv) {
  sepia::SimOptions opt;
  if (const int rc = sepia::parse_sim_options(argc, argv, opt); rc >= 0) return rc;
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  try {
    const auto t0 = std::chrono::steady_clock::now();
    namespace fs = std::filesystem;
    fs::create_directories(opt.out_dir);
    std::cout << "sepia-sim: scene 'layers', " << opt.nodes << " nodes, " << opt.width << "x"
              << opt.height << " SBP, " << opt.frames << " frame(s), fidelity " << opt.fidelity
              << ", output in " << fs::absolute(opt.out_dir).string() << "\n";

    const auto layers = sepia::make_layer_scene(opt.nodes, opt.width, opt.height);
    const sepia::ImageRgba8 golden = sepia::compose_front_to_back(layers);

    RunResult r;
    if (opt.fidelity == "rtl") {
      r = run_rtl(opt, layers);
    } else {
      r.frames.assign(static_cast<size_t>(opt.frames), golden);
    }

    bool bitexact = true;
    nlohmann::json images = nlohmann::json::array();
    for (int f = 0; f < opt.frames; ++f) {
      const auto& img = r.frames[static_cast<size_t>(f)];
      const bool same = img.px == golden.px;
      bitexact = bitexact && same;
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", f);
      const std::string path = (fs::path(opt.out_dir) / name).string();
      sepia::write_png_over_black(img, path);
      images.push_back(path);
      if (!same) std::cerr << "sepia-sim: frame " << f << " differs from the golden model\n";
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    nlohmann::json report;
    report["scene"] = "layers";
    report["frames"] = opt.frames;
    report["nodes"] = opt.nodes;
    report["fidelity"] = opt.fidelity;
    report["image_width"] = opt.width;
    report["image_height"] = opt.height;
    report["pixels"] = static_cast<uint64_t>(opt.width) * opt.height;
    report["image_paths"] = images;
    report["bitexact_vs_golden"] = bitexact;
    report["board_cycles"] = r.board_cycles;
    report["frame_latency_ms"] = r.latency_ms;
    report["wall_seconds"] = wall;
    report["sim_board_cycles_per_second"] = wall > 0 ? r.board_cycles / wall : 0.0;
    const std::string report_path = (fs::path(opt.out_dir) / "report.json").string();
    std::ofstream(report_path) << report.dump(2) << "\n";

    std::cout << "  board cycles " << r.board_cycles << ", wall " << wall << " s, "
              << (wall > 0 ? r.board_cycles / wall / 1e6 : 0.0) << " M board cycles/s\n"
              << "  bit-exact vs golden: " << (bitexact ? "yes" : "NO") << "\n"
              << "  wrote " << images.size() << " PNG(s) and " << report_path << "\n";
    return bitexact ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sepia-sim: error: " << e.what() << "\n";
    return 1;
  }
}
