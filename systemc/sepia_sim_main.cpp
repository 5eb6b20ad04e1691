// sepia-sim: parses the command line, builds the frames, runs the cluster, reports.
//
// The program has its own main() rather than libsystemc's, so that the command line is
// checked (and --help printed) before SystemC initialises and prints its banner.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cluster_run.h"
#include "frame_scene.h"
#include "layer_scene.h"
#include "png_io.h"
#include "sim_options.h"
#include "speed_anchor.h"

// libsystemc.so references sc_main; this program's main() does not call it.
extern "C" int sc_main(int, char**) { return 1; }

namespace {

std::vector<sepia::FrameScene> build_frames(const sepia::SimOptions& opt) {
  std::vector<sepia::FrameScene> frames;
  for (int f = 0; f < opt.frames; ++f) {
    frames.push_back(sepia::layer_frame_scene(opt.nodes, opt.width, opt.height, opt.tile_size, f));
  }
  return frames;
}

}  // namespace

int main(int argc, char** argv) {
  sepia::SimOptions opt;
  if (const int rc = sepia::parse_sim_options(argc, argv, opt); rc >= 0) return rc;
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  namespace fs = std::filesystem;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    fs::create_directories(opt.out_dir);
    std::cout << "sepia-sim: scene '" << opt.scene << "', " << opt.nodes << " nodes, "
              << opt.width << "x" << opt.height << " SBP, " << opt.frames << " frame(s), "
              << opt.topology << " network, fidelity " << opt.fidelity;
    if (!opt.rtl_boards.empty()) std::cout << " (rtl boards: " << opt.rtl_boards.size() << ")";
    std::cout << "\n  output in " << fs::absolute(opt.out_dir).string() << "\n";

    const auto frames = build_frames(opt);
    std::vector<sepia::PipelinePlan> plans;
    std::vector<sepia::ImageRgba8> golden;
    for (const auto& scene : frames) {
      plans.push_back(sepia::plan_pipeline(scene, opt.topology == "chain"));
      golden.push_back(sepia::golden_compose_sbp(scene, plans.back()));
    }

    sepia::ClusterResult r;
    nlohmann::json timing = nullptr;
    if (opt.fidelity == "golden") {
      r.sbps = golden;
    } else {
      sepia::ClusterConfig cfg;
      cfg.network.switched = opt.topology == "switched";
      cfg.board.quantum_cycles = opt.quantum_cycles;
      cfg.host.frame_period = sc_core::sc_time(1.0 / opt.frame_hz, sc_core::SC_SEC);
      cfg.board_is_rtl.assign(static_cast<size_t>(opt.nodes), opt.fidelity == "rtl");
      for (int b : opt.rtl_boards) cfg.board_is_rtl[static_cast<size_t>(b)] = true;
      r = sepia::run_cluster(frames, plans, cfg, !opt.quiet);
    }

    bool bitexact = true;
    nlohmann::json images = nlohmann::json::array();
    for (int f = 0; f < opt.frames; ++f) {
      const auto& img = r.sbps[static_cast<size_t>(f)];
      const bool same = img.px == golden[static_cast<size_t>(f)].px;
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

    // Simulation speed at rtl level against the plain C++ loop around the same core.
    nlohmann::json speed = nullptr;
    if (r.rtl_board_cycles > 0 && r.sim_wall_seconds > 0) {
      const double cosim = r.rtl_board_cycles / r.sim_wall_seconds;
      const double loop = sepia::plain_loop_cycles_per_second(
          std::min<uint64_t>(std::max<uint64_t>(r.rtl_board_cycles, 1u << 18), 1u << 22),
          static_cast<uint64_t>(opt.tile_size) * opt.tile_size);
      speed = {{"cosim_rtl_cycles_per_second", cosim},
               {"plain_loop_cycles_per_second", loop},
               {"ratio", loop > 0 ? cosim / loop : 0.0},
               {"note", "cosim counts only rtl boards' cycles over the SystemC run's wall time"}};
      std::printf("  simulation speed: co-sim %.2f M rtl cycles/s, plain C++ loop %.2f M/s, ratio %.2f\n",
                  cosim / 1e6, loop / 1e6, loop > 0 ? cosim / loop : 0.0);
    }

    nlohmann::json report;
    report["scene"] = opt.scene;
    report["frames"] = opt.frames;
    report["nodes"] = opt.nodes;
    report["fidelity"] = opt.fidelity;
    report["rtl_boards"] = opt.rtl_boards;
    report["topology"] = opt.topology;
    report["image_width"] = opt.width;
    report["image_height"] = opt.height;
    report["tile_size"] = opt.tile_size;
    report["pixels"] = static_cast<uint64_t>(opt.width) * opt.height;
    report["image_paths"] = images;
    report["bitexact_vs_golden"] = bitexact;
    report["board_cycles"] = r.board_cycles;
    report["rtl_board_cycles"] = r.rtl_board_cycles;
    report["wall_seconds"] = wall;
    report["sim_board_cycles_per_second"] =
        r.sim_wall_seconds > 0 ? r.board_cycles / r.sim_wall_seconds : 0.0;
    report["sim_wall_seconds"] = r.sim_wall_seconds;
    report["simulation_speed"] = speed;
    if (opt.fidelity != "golden") {
      report["simulated_fps"] = r.simulated_fps;
      report["bottleneck"] = r.bottleneck;
      report["frame_latency_ms"] = r.latency_ms;
      report["link_utilization_max"] = r.link_utilization_max;
      report["network_levels"] = r.network_levels;
      report["packets"] = r.packets;
      report["contention_waits"] = r.contention_waits;
      report["quantum_cycles"] = opt.quantum_cycles;
    } else {
      report["simulated_fps"] = nullptr;  // golden has no timing
      report["frame_latency_ms"] = nullptr;
      report["link_utilization_max"] = nullptr;
    }
    const std::string report_path = (fs::path(opt.out_dir) / "report.json").string();
    std::ofstream(report_path) << report.dump(2) << "\n";

    if (opt.fidelity != "golden") {
      std::printf("  simulated %.1f frames/s (bottleneck: %s), latency %.2f ms, busiest link %.0f%%\n",
                  r.simulated_fps, r.bottleneck.c_str(), r.latency_ms.back(),
                  100 * r.link_utilization_max);
    }
    std::printf("  board cycles %llu, wall %.3f s (SystemC run %.3f s)\n",
                static_cast<unsigned long long>(r.board_cycles), wall, r.sim_wall_seconds);
    std::printf("  bit-exact vs golden: %s\n  wrote %zu PNG(s) and %s\n", bitexact ? "yes" : "NO",
                images.size(), report_path.c_str());
    return bitexact ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sepia-sim: error: " << e.what() << "\n";
    return 1;
  }
}
