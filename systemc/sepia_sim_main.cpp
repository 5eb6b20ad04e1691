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
#include "png_io.h"
#include "sim_frames.h"
#include "sim_options.h"
#include "speed_anchor.h"

// libsystemc.so references sc_main; this program's main() does not call it.
extern "C" int sc_main(int, char**) { return 1; }

int main(int argc, char** argv) {
  sepia::SimOptions opt;
  if (const int rc = sepia::parse_sim_options(argc, argv, opt); rc >= 0) return rc;
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  namespace fs = std::filesystem;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    fs::create_directories(opt.out_dir);
    std::cout << "sepia-sim: "
              << (opt.volume_path.empty() ? "scene '" + opt.scene + "'" : opt.volume_path) << ", "
              << opt.nodes << " nodes (" << opt.partition << "), " << opt.width << "x" << opt.height
              << ", " << opt.frames << " frame(s), " << opt.topology << " network, fidelity "
              << opt.fidelity;
    if (!opt.rtl_boards.empty()) std::cout << " (rtl boards: " << opt.rtl_boards.size() << ")";
    std::cout << "\n  output in " << fs::absolute(opt.out_dir).string() << "\n";

    sepia::SceneFrames sf = sepia::build_frames(opt);
    if (opt.full_sbp) sepia::widen_to_full_sbp(sf.scenes);
    const auto& frames = sf.scenes;
    std::vector<sepia::PipelinePlan> plans;
    std::vector<sepia::ImageRgba8> golden;
    const auto g0 = std::chrono::steady_clock::now();
    for (const auto& scene : frames) {
      plans.push_back(sepia::plan_pipeline(scene, opt.topology == "chain"));
      golden.push_back(sepia::golden_compose_sbp(scene, plans.back()));
    }
    const double golden_wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();

    sepia::ClusterResult r;
    std::vector<std::string> trace_paths;
    if (opt.fidelity == "golden") {
      r.sbps = golden;
    } else {
      sepia::ClusterConfig cfg;
      cfg.network.switched = opt.topology == "switched";
      cfg.board.quantum_cycles = opt.quantum_cycles;
      cfg.host.frame_period = sc_core::sc_time(1.0 / opt.frame_hz, sc_core::SC_SEC);
      cfg.board_is_rtl.assign(static_cast<size_t>(opt.nodes), opt.fidelity == "rtl");
      for (int b : opt.rtl_boards) cfg.board_is_rtl[static_cast<size_t>(b)] = true;
      // auto: model no more than the run needs; one board stays rtl as a spot check.
      if (opt.fidelity == "auto" && opt.rtl_boards.empty() && opt.trace_boards.empty()) {
        cfg.board_is_rtl[0] = true;
      }
      cfg.traces.resize(static_cast<size_t>(opt.nodes));
      for (int b : opt.trace_boards) {
        const fs::path p(opt.trace_path);
        const std::string path =
            opt.trace_boards.size() == 1
                ? p.string()
                : (p.parent_path() /
                   (p.stem().string() + ".b" + std::to_string(b) + p.extension().string()))
                      .string();
        cfg.traces[static_cast<size_t>(b)] =
            sepia::BoardTrace{path, opt.trace_first, opt.trace_last};
        trace_paths.push_back(path);
      }
      r = sepia::run_cluster(frames, plans, cfg, !opt.quiet);
    }

    // The display: check the SBP bit for bit, warp it into the final image, hold that
    // against the float64 reference.
    bool bitexact = true;
    nlohmann::json images = nlohmann::json::array();
    nlohmann::json references = nlohmann::json::array();
    nlohmann::json psnrs = nlohmann::json::array();
    double psnr_min = 1e300;
    for (int f = 0; f < opt.frames; ++f) {
      const auto& sbp = r.sbps[static_cast<size_t>(f)];
      const bool same = sbp.px == golden[static_cast<size_t>(f)].px;
      bitexact = bitexact && same;
      if (!same) std::cerr << "sepia-sim: frame " << f << " differs from the golden model\n";
      char name[40];
      std::snprintf(name, sizeof name, "frame_%04d.png", f);
      const std::string path = (fs::path(opt.out_dir) / name).string();
      if (sf.geometry.empty()) {
        sepia::write_png_over_black(sbp, path);
      } else {
        const sepia::ImageRgba8 final_image =
            sepia::warp_to_final(sbp, sf.geometry[static_cast<size_t>(f)], opt.width, opt.height);
        sepia::write_png_over_black(final_image, path);
        if (opt.reference) {
          const sepia::ImageRgba8 truth =
              sepia::reference_image(*sf.prepared, sf.views[static_cast<size_t>(f)], sf.rs);
          std::snprintf(name, sizeof name, "reference_%04d.png", f);
          const std::string ref_path = (fs::path(opt.out_dir) / name).string();
          sepia::write_png_over_black(truth, ref_path);
          references.push_back(ref_path);
          const double db = sepia::psnr(final_image, truth);
          psnrs.push_back(db);
          psnr_min = std::min(psnr_min, db);
        }
      }
      images.push_back(path);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Simulation speed at rtl level against the plain C++ loop around the same core.
    nlohmann::json speed = nullptr;
    if (r.rtl_board_cycles > 0 && r.sim_wall_seconds > 0) {
      const double cosim = r.rtl_board_cycles / r.sim_wall_seconds;
      const double loop = sepia::plain_loop_cycles_per_second(
          std::min<uint64_t>(std::max<uint64_t>(r.rtl_board_cycles, 1u << 18), 1u << 22),
          static_cast<unsigned>(opt.tile_size * opt.tile_size));
      const double ratio = loop > 0 ? cosim / loop : 0.0;
      speed = {{"cosim_rtl_cycles_per_second", cosim},
               {"plain_loop_cycles_per_second", loop},
               {"ratio", ratio},
               {"note", "cosim counts only rtl boards' cycles over the SystemC run's wall time"}};
      std::printf(
          "  simulation speed: co-sim %.2f M rtl cycles/s, plain C++ loop %.2f M/s, ratio %.2f\n",
          cosim / 1e6, loop / 1e6, ratio);
    }

    nlohmann::json report;
    report["scene"] = sf.name;
    report["partition"] = opt.partition;
    report["render_mode"] = opt.render_mode;
    report["reference_paths"] = references;
    report["psnr_vs_reference_db"] =
        psnrs.empty() ? nlohmann::json(nullptr) : nlohmann::json(psnr_min);
    report["psnr_vs_reference_db_per_frame"] = psnrs;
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
    report["golden_wall_seconds"] = golden_wall;
    report["full_sbp"] = opt.full_sbp;
    nlohmann::json active = nlohmann::json::array();
    for (const auto& scene : frames) active.push_back(sepia::active_tiles(scene).size());
    report["active_tiles_per_frame"] = active;
    nlohmann::json axes = nlohmann::json::array();
    for (const auto& g : sf.geometry) axes.push_back(std::string(1, "xyz"[g.axis]));
    report["principal_axis_per_frame"] = axes;
    nlohmann::json yaws = nlohmann::json::array();
    for (const auto& v : sf.views) yaws.push_back(v.yaw_deg);
    report["yaw_deg_per_frame"] = yaws;
    report["trace_paths"] = trace_paths;
    if (opt.fidelity != "golden") {
      report["simulated_fps"] = r.simulated_fps;
      report["busiest_resource"] = r.busiest_resource;
      report["tick_bound"] = r.tick_bound;
      report["frame_latency_ms"] = r.latency_ms;
      report["link_utilization_max"] = r.link_utilization_max;
      report["network_levels"] = r.network_levels;
      report["packets"] = r.packets;
      report["contention_waits"] = r.contention_waits;
      report["handshake_violations"] = r.handshake_violations;
      report["quantum_cycles"] = opt.quantum_cycles;
    } else {
      report["simulated_fps"] = nullptr;  // golden has no timing
      report["frame_latency_ms"] = nullptr;
      report["link_utilization_max"] = nullptr;
    }
    const std::string report_path = (fs::path(opt.out_dir) / "report.json").string();
    std::ofstream(report_path) << report.dump(2) << "\n";

    if (opt.fidelity != "golden") {
      std::printf(
          "  simulated %.1f frames/s (%s; busiest: %s), latency %.2f ms, busiest link %.0f%%\n",
          r.simulated_fps, r.tick_bound ? "bound by the frame tick" : "resource bound",
          r.busiest_resource.c_str(), r.latency_ms.back(), 100 * r.link_utilization_max);
    }
    std::printf("  board cycles %llu, wall %.3f s (SystemC run %.3f s)\n",
                static_cast<unsigned long long>(r.board_cycles), wall, r.sim_wall_seconds);
    if (!psnrs.empty())
      std::printf("  PSNR vs float64 reference: %.2f dB (worst frame)\n", psnr_min);
    std::printf("  bit-exact vs golden: %s\n  wrote %zu PNG(s) and %s\n", bitexact ? "yes" : "NO",
                images.size() + references.size(), report_path.c_str());
    return bitexact ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "sepia-sim: error: " << e.what() << "\n";
    return 1;
  }
}
