#include "sim_report.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "speed_anchor.h"

namespace sepia {

nlohmann::json measure_simulation_speed(const SimOptions& opt, const ClusterResult& r) {
  if (r.rtl_board_cycles == 0 || r.sim_wall_seconds <= 0) return nullptr;
  // A bounded sample, whatever the run's length: 2^18 cycles, 3 times each, of the build
  // the run's (untraced) rtl boards use.
  constexpr uint64_t kCycles = uint64_t{1} << 18;
  const BoardBuild build = BoardRtl::untraced_build(board_ops(opt.blend_op), opt.channel_bits);
  const double cosim = r.rtl_board_cycles / r.sim_wall_seconds;
  const double loop = plain_loop_cycles_per_second(
      kCycles, static_cast<unsigned>(opt.tile_size * opt.tile_size), 3, build);
  const double bare = bare_cycles_per_second(kCycles, 3, build);
  const double ratio = loop > 0 ? cosim / loop : 0.0;
  const double loop_vs_bare = bare > 0 ? loop / bare : 0.0;
  std::printf(
      "  simulation speed (M rtl cycles/s): bare model %.2f, plain C++ loop %.2f, co-sim %.2f;"
      " co-sim/loop %.2f, loop/bare %.2f\n",
      bare / 1e6, loop / 1e6, cosim / 1e6, ratio, loop_vs_bare);
  return {
      {"board_build", to_string(build)},
      {"bare_cycles_per_second", bare},
      {"plain_loop_cycles_per_second", loop},
      {"cosim_rtl_cycles_per_second", cosim},
      {"ratio", ratio},
      {"plain_loop_vs_bare", loop_vs_bare},
      {"anchor_cycles", kCycles},
      {"note",
       std::string("cosim counts only rtl boards' cycles over the SystemC run's wall time; bare "
                   "and plain loop are the median of 3 samples of anchor_cycles each, timed "
                   "after the run") +
           (opt.channel_bits == 8 ? ""
                                  : "; the anchor clocks the 8-bit board of that build, not "
                                    "the run's " +
                                        std::to_string(opt.channel_bits) + "-bit one")}};
}

namespace {

double worst(const FrameLog<double>& v) {
  double w = v[0];
  for (size_t i = 1; i < v.size(); ++i) w = std::min(w, v[i]);
  return w;
}

}  // namespace

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  return s(u.ru_utime) + s(u.ru_stime);
}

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
  report["full_sbp"] = sends_full_sbp(opt);  // --full-sbp, or forced by --blend
  report["blend"] = opt.blend;
  report["blend_op"] = golden::blend_op_name(opt.blend_op);
  // --blend depth: the boards z-composite isosurfaces, two words a pixel (colour, depth).
  report["depth_frames"] = opt.blend_op == golden::BlendOp::kDepth && scene.is_volume();
  if (opt.blend_op == golden::BlendOp::kDepth) report["iso_threshold"] = opt.iso_threshold;
  report["channel_bits"] = opt.channel_bits;
  if (!opt.channel_bits_reason.empty()) report["channel_bits_reason"] = opt.channel_bits_reason;
  report["trace_paths"] = trace_paths;
  report["timeline_path"] =
      opt.timeline_path.empty() ? nlohmann::json() : nlohmann::json(opt.timeline_path);
  report["config"] = opt.config_toml;
  // the display's checks
  report["image_paths"] = d.images;
  report["reference_paths"] = d.references;
  report["psnr_vs_reference_db"] = d.psnr_db.empty() ? json(nullptr) : json(worst(d.psnr_db));
  report["bitexact_vs_golden"] = d.bitexact;
  if (!d.sbp_psnr_db.empty()) {  // --scene fog-column: chart 2's measure, worst frame
    report["sbp_psnr_vs_float_db"] = worst(d.sbp_psnr_db);
    report["sbp_max_abs_err"] = d.sbp_max_abs_err;
  }
  report["first_mismatch"] = to_json(d.first_mismatch);
  // per frame (active_tiles_per_frame, principal_axis_per_frame, yaw_deg_per_frame,
  // psnr_vs_reference_db_per_frame, frame_latency_ms): streamed by write_report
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
  report["display_wall_seconds"] = r.display_wall_seconds;
  report["simulation_speed"] = speed;
  report["golden_wall_seconds"] = times.golden_wall_seconds;
  report["cpu_seconds"] = process_cpu_seconds();  // what --threads costs
  if (r.rtl_board_cycles > 0) {
    // where --threads' time goes (systemc/batch_pool.h): the machine's, but batches, rounds
    // and handoffs, which are the simulation's at a thread count
    const BatchPool::Stats& b = r.batch_stats;
    report["batch_pool"] = {{"batches", b.batches},
                            {"rounds", b.rounds},
                            {"cycles", b.work},
                            {"handoffs", b.handoffs},
                            {"shared_batches", b.shared_batches},
                            {"shared_cycles", b.shared_work},
                            {"worker_batches", b.by_worker},
                            {"worker_cycles", b.worker_work},
                            {"batch_seconds", b.batch_seconds},
                            {"idle_wakes", b.idle_wakes},
                            {"kernel_waits", b.kernel_waits},
                            {"kernel_wait_seconds", b.kernel_wait_seconds}};
  }
  // the simulated machine's timing (golden has none)
  if (opt.fidelity != Fidelity::Golden) {
    report["simulated_fps"] = r.simulated_fps;
    report["simulated_fps_measured"] = r.simulated_fps_measured;
    report["board_busy_cycles"] = r.board_busy_cycles;
    report["board_busy_cycles_max"] = r.board_busy_cycles_max;
    report["board_gated_cycles"] = r.board_gated_cycles;
    report["busiest_resource"] = r.busiest_resource;
    report["tick_bound"] = r.tick_bound;
    report["link_utilization_max"] = r.link_utilization_max;
    report["network_levels"] = r.network_levels;
    report["packets"] = r.packets;
    report["contention_waits"] = r.contention_waits;
    report["handshake_violations"] = r.handshake_violations;
    report["quantum_cycles"] = opt.quantum_cycles;
    // delivery and faults (README, "Faults"); the per-frame arrays: write_report
    report["seed"] = opt.seed;
    report["link_ber"] = opt.link_ber;
    report["drop"] = opt.drop;
    report["max_retries"] = opt.max_retries;
    report["retries"] = r.delivery.retries;
    report["crc_errors"] = r.delivery.crc_errors;
    report["timeouts"] = r.delivery.timeouts;
    report["failovers"] = r.delivery.failovers;
    report["lost_tiles"] = r.delivery.lost_tiles;
    report["acks"] = r.delivery.acks;
    report["nacks"] = r.delivery.nacks;
    report["duplicates"] = r.delivery.duplicates;
    report["acks_lost"] = r.delivery.acks_lost;
    report["nacks_lost"] = r.delivery.nacks_lost;
    // rtl: net_rx's answers that differ from golden's (0 at model: nothing to compare)
    report["answer_mismatches"] = r.answer_mismatches;
    report["rtl_rx_errors"] = r.rtl_rx_errors;
    report["watchdog_periods"] = opt.watchdog_periods;
    report["frames_ok"] = r.frames_ok;
    report["frames_recovered"] = r.frames_recovered;
    report["frames_degraded"] = r.frames_degraded;
    report["frames_lost"] = r.frames_lost;
  } else {
    report["simulated_fps"] = nullptr;
    report["simulated_fps_measured"] = false;
    report["frame_latency_ms"] = nullptr;  // (at golden: no timing, so not streamed)
    report["link_utilization_max"] = nullptr;
  }
  return report;
}

namespace {

// A per-frame array written element by element: a long run keeps only its compact
// vectors, never a JSON tree (or text) of them.
using ArrayWriter = std::function<void(std::ostream&)>;

template <class V, class F>
ArrayWriter array_of(const V& v, F element) {
  return [&v, element](std::ostream& out) {
    if (v.empty()) {
      out << "[]";
      return;
    }
    out << "[";
    for (size_t i = 0; i < v.size(); ++i) {
      out << (i ? ",\n    " : "\n    ") << nlohmann::json(element(v[i], i)).dump();
    }
    out << "\n  ]";
  };
}

// The report's keys in order (as nlohmann::json::dump(2) would), the per-frame arrays
// among them.
void write_object(std::ostream& out, const nlohmann::json& small,
                  const std::map<std::string, ArrayWriter>& arrays) {
  std::vector<std::string> keys;
  for (auto it = small.begin(); it != small.end(); ++it) keys.push_back(it.key());
  for (const auto& [k, w] : arrays) {
    if (!small.contains(k)) keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  out << "{";
  for (size_t i = 0; i < keys.size(); ++i) {
    out << (i ? ",\n  " : "\n  ") << nlohmann::json(keys[i]).dump() << ": ";
    const auto a = arrays.find(keys[i]);
    if (a != arrays.end() && !small.contains(keys[i])) {
      a->second(out);
    } else {
      std::string v = small[keys[i]].dump(2);
      for (size_t p = v.find('\n'); p != std::string::npos; p = v.find('\n', p + 3)) {
        v.insert(p + 1, "  ");
      }
      out << v;
    }
  }
  out << "\n}\n";
}

}  // namespace

std::string write_report(const SimOptions& opt, const RunScene& scene, const nlohmann::json& report,
                         const ClusterResult& r, const DisplayResult& d, const RunTimes& times) {
  const std::string path = (std::filesystem::path(opt.out_dir) / "report.json").string();
  struct Frames {  // a view's yaw is the orbit's (first + step x frame): only a count
    size_t n;
    size_t size() const { return n; }
    bool empty() const { return n == 0; }
    char operator[](size_t) const { return 0; }
  } yaw_frames{scene.is_volume() ? d.principal_axis.size() : 0};
  std::map<std::string, ArrayWriter> arrays{
      {"active_tiles_per_frame", array_of(d.active_tiles, [](int n, size_t) { return n; })},
      {"principal_axis_per_frame",
       array_of(d.principal_axis, [](char a, size_t) { return std::string(1, a); })},
      {"yaw_deg_per_frame", array_of(yaw_frames,
                                     [&](char, size_t f) {
                                       return orbit_view(
                                                  OrbitSpec{ViewParams{opt.yaw_deg, opt.pitch_deg},
                                                            opt.orbit_deg, opt.frames},
                                                  static_cast<int>(f))
                                           .yaw_deg;
                                     })},
      {"psnr_vs_reference_db_per_frame", array_of(d.psnr_db, [](double x, size_t) { return x; })},
  };
  if (opt.fidelity != Fidelity::Golden) {
    arrays.emplace("frame_latency_ms", array_of(r.latency_ms, [](double x, size_t) { return x; }));
    // Every frame's entry from the compact record: a status byte a frame, the rest sparse.
    using St = ClusterResult::FrameStatus;
    const auto& fs = r.frame_status;
    const auto count = [&r](uint64_t DeliveryCounts::*k) {
      return [&r, k](St, size_t f) { return r.delivery_of(static_cast<int>(f)).*k; };
    };
    arrays.emplace("retries_per_frame", array_of(fs, count(&DeliveryCounts::retries)));
    arrays.emplace("crc_errors_per_frame", array_of(fs, count(&DeliveryCounts::crc_errors)));
    arrays.emplace("timeouts_per_frame", array_of(fs, count(&DeliveryCounts::timeouts)));
    arrays.emplace("failovers_per_frame", array_of(fs, count(&DeliveryCounts::failovers)));
    arrays.emplace("nacks_per_frame", array_of(fs, count(&DeliveryCounts::nacks)));
    arrays.emplace("duplicates_per_frame", array_of(fs, count(&DeliveryCounts::duplicates)));
    arrays.emplace("acks_lost_per_frame", array_of(fs, count(&DeliveryCounts::acks_lost)));
    arrays.emplace("nacks_lost_per_frame", array_of(fs, count(&DeliveryCounts::nacks_lost)));
    arrays.emplace("frame_status_per_frame",
                   array_of(fs, [](St s, size_t) { return ClusterResult::status_name(s); }));
    arrays.emplace("missing_bricks_per_frame", array_of(fs, [&r](St, size_t f) {
                     return r.missing_bricks(static_cast<int>(f));
                   }));
    arrays.emplace("lost_reason_per_frame",
                   array_of(fs, [&r](St, size_t f) { return r.reason(static_cast<int>(f)); }));
  }
  {
    std::ofstream out(path);
    write_object(out, report, arrays);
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
  if (opt.fidelity != Fidelity::Golden) {
    std::printf(
        "  frames: %d ok, %d recovered, %d degraded, %d lost; retries %llu, crc errors "
        "%llu, timeouts %llu, failovers %llu\n",
        r.frames_ok, r.frames_recovered, r.frames_degraded, r.frames_lost,
        static_cast<unsigned long long>(r.delivery.retries),
        static_cast<unsigned long long>(r.delivery.crc_errors),
        static_cast<unsigned long long>(r.delivery.timeouts),
        static_cast<unsigned long long>(r.delivery.failovers));
  }
  std::printf("  board cycles %llu, wall %.3f s (SystemC run %.3f s)\n",
              static_cast<unsigned long long>(r.board_cycles), times.wall_seconds,
              r.sim_wall_seconds);
  if (!opt.timeline_path.empty()) {
    std::printf("  timeline (simulated time) in %s: open it in ui.perfetto.dev\n",
                opt.timeline_path.c_str());
  }
  if (!d.psnr_db.empty())
    std::printf("  PSNR vs float64 reference: %.2f dB (worst frame)\n", worst(d.psnr_db));
  std::printf("  bit-exact vs golden: %s\n  wrote %zu PNG(s) and %s\n", d.bitexact ? "yes" : "NO",
              d.images.size() + d.references.size(), path.c_str());
  return path;
}

}  // namespace sepia
