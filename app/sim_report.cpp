#include "sim_report.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "speed_anchor.h"

namespace sepia {

nlohmann::json measure_simulation_speed(const SimOptions& opt, const ClusterResult& r) {
  if (r.rtl_board_cycles == 0 || r.sim_wall_seconds <= 0) return nullptr;
  const double cosim = r.rtl_board_cycles / r.sim_wall_seconds;
  const double loop = plain_loop_cycles_per_second(
      std::min<uint64_t>(std::max<uint64_t>(r.rtl_board_cycles, 1u << 18), 1u << 22),
      static_cast<unsigned>(opt.tile_size * opt.tile_size));
  const double ratio = loop > 0 ? cosim / loop : 0.0;
  std::printf(
      "  simulation speed: co-sim %.2f M rtl cycles/s, plain C++ loop %.2f M/s, ratio %.2f\n",
      cosim / 1e6, loop / 1e6, ratio);
  return {{"cosim_rtl_cycles_per_second", cosim},
          {"plain_loop_cycles_per_second", loop},
          {"ratio", ratio},
          {"note", "cosim counts only rtl boards' cycles over the SystemC run's wall time"}};
}

namespace {

double worst(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

nlohmann::json make_report(const SimOptions& opt, const RunScene& scene, const ClusterResult& r,
                           const DisplayResult& d, const std::vector<std::string>& trace_paths,
                           const nlohmann::json& speed, const RunTimes& times) {
  using nlohmann::json;
  json report;
  // the run
  report["scene"] = scene.name();
  report["partition"] = to_string(opt.partition);
  report["render_mode"] = to_string(opt.render_mode);
  report["frames"] = opt.frames;
  report["nodes"] = opt.nodes;
  report["fidelity"] = to_string(opt.fidelity);
  report["rtl_boards"] = opt.rtl_boards;
  report["topology"] = to_string(opt.topology);
  report["image_width"] = opt.width;
  report["image_height"] = opt.height;
  report["tile_size"] = opt.tile_size;
  report["pixels"] = static_cast<uint64_t>(opt.width) * opt.height;
  report["full_sbp"] = opt.full_sbp;
  report["trace_paths"] = trace_paths;
  report["config"] = opt.config_toml;
  // the display's checks
  report["image_paths"] = d.images;
  report["reference_paths"] = d.references;
  report["psnr_vs_reference_db"] = d.psnr_db.empty() ? json(nullptr) : json(worst(d.psnr_db));
  report["psnr_vs_reference_db_per_frame"] = d.psnr_db;
  report["bitexact_vs_golden"] = d.bitexact;
  // per frame
  json active = json::array();
  for (int n : d.active_tiles) active.push_back(n);
  report["active_tiles_per_frame"] = active;
  json axes = json::array();
  for (char a : d.principal_axis) axes.push_back(std::string(1, a));
  report["principal_axis_per_frame"] = axes;
  json yaws = json::array();
  for (double y : d.yaw_deg) yaws.push_back(y);
  report["yaw_deg_per_frame"] = yaws;
  // the simulation's cost
  report["board_cycles"] = r.board_cycles;
  report["rtl_board_cycles"] = r.rtl_board_cycles;
  report["wall_seconds"] = times.wall_seconds;
  report["sim_board_cycles_per_second"] =
      r.sim_wall_seconds > 0 ? r.board_cycles / r.sim_wall_seconds : 0.0;
  report["sim_wall_seconds"] = r.sim_wall_seconds;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  report["peak_rss_mb"] = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: kilobytes
  report["render_wait_seconds"] = r.render_wait_seconds;
  report["simulation_speed"] = speed;
  report["golden_wall_seconds"] = times.golden_wall_seconds;
  // the simulated machine's timing (golden has none)
  if (opt.fidelity != Fidelity::Golden) {
    report["simulated_fps"] = r.simulated_fps;
    report["simulated_fps_measured"] = r.simulated_fps_measured;
    report["board_busy_cycles"] = r.board_busy_cycles;
    report["board_busy_cycles_max"] = r.board_busy_cycles_max;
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
    report["simulated_fps"] = nullptr;
    report["simulated_fps_measured"] = false;
    report["frame_latency_ms"] = nullptr;
    report["link_utilization_max"] = nullptr;
  }
  return report;
}

std::string write_report(const SimOptions& opt, const nlohmann::json& report,
                         const ClusterResult& r, const DisplayResult& d, const RunTimes& times) {
  const std::string path = (std::filesystem::path(opt.out_dir) / "report.json").string();
  {
    std::ofstream out(path);
    out << report.dump(2) << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
  }
  if (opt.fidelity != Fidelity::Golden) {
    std::printf(
        "  simulated %.1f frames/s (%s; %s; busiest: %s), latency %.2f ms, busiest link "
        "%.0f%%\n",
        r.simulated_fps,
        r.simulated_fps_measured ? "measured at the display"
                                 : "derived from one frame: 1 / max(busiest, frame tick)",
        r.tick_bound ? "bound by the frame tick" : "resource bound", r.busiest_resource.c_str(),
        r.latency_ms.back(), 100 * r.link_utilization_max);
  }
  std::printf("  board cycles %llu, wall %.3f s (SystemC run %.3f s)\n",
              static_cast<unsigned long long>(r.board_cycles), times.wall_seconds,
              r.sim_wall_seconds);
  if (!d.psnr_db.empty())
    std::printf("  PSNR vs float64 reference: %.2f dB (worst frame)\n", worst(d.psnr_db));
  std::printf("  bit-exact vs golden: %s\n  wrote %zu PNG(s) and %s\n", d.bitexact ? "yes" : "NO",
              d.images.size() + d.references.size(), path.c_str());
  return path;
}

}  // namespace sepia
