// sepia-sim: parses the command line, builds the frames (sim_frames), runs the cluster
// (cluster_run), checks and writes what the display shows (sim_display), reports
// (sim_report).
//
// The program has its own main() rather than libsystemc's, so that the command line is
// checked (and --help printed) before SystemC initialises and prints its banner.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cluster_run.h"
#include "frame_scene.h"
#include "rank_exchange.h"
#include "sim_display.h"
#include "sim_frames.h"
#include "sim_options.h"
#include "sim_report.h"
#include "sim_rerun.h"
#include "sim_waves.h"

// libsystemc.so references sc_main; this program's main() does not call it.
extern "C" int sc_main(int, char**) { return 1; }

namespace {

std::vector<double> per_frame(const std::vector<uint64_t>& v, int frames) {
  std::vector<double> out;
  for (uint64_t x : v) out.push_back(static_cast<double>(x) / frames);
  return out;
}

// What the command line asks of the cluster; the traced boards' FST paths go to
// trace_paths (one file per board: NAME.bN.fst when several are traced).
sepia::ClusterConfig cluster_config(const sepia::SimOptions& opt,
                                    std::vector<std::string>& trace_paths) {
  namespace fs = std::filesystem;
  sepia::ClusterConfig cfg;
  cfg.network.switched = opt.topology == sepia::Topology::Switched;
  cfg.network.faults.seed = opt.seed;
  cfg.network.faults.link_ber = opt.link_ber;
  cfg.network.faults.drop = opt.drop;
  cfg.board.max_retries = opt.max_retries;
  cfg.failures = opt.failures;
  cfg.watchdog_periods = opt.watchdog_periods;
  cfg.board.quantum_cycles = opt.quantum_cycles;
  cfg.board.set_channel_bits(opt.channel_bits);
  cfg.threads = opt.threads;
  cfg.board_ops = sepia::board_ops(opt.blend_op);
  cfg.host.frame_period = sc_core::sc_time(1.0 / opt.frame_hz, sc_core::SC_SEC);
  cfg.board_is_rtl.assign(static_cast<size_t>(opt.nodes), opt.fidelity == sepia::Fidelity::Rtl);
  for (int b : opt.rtl_boards) cfg.board_is_rtl[static_cast<size_t>(b)] = true;
  // auto: model no more than the run needs; one board stays rtl as a spot check.
  if (opt.fidelity == sepia::Fidelity::Auto && opt.rtl_boards.empty() && opt.trace_boards.empty()) {
    cfg.board_is_rtl[0] = true;
  }
  cfg.timeline_path = opt.timeline_path;
  cfg.traces.resize(static_cast<size_t>(opt.nodes));
  for (int b : opt.trace_boards) {
    const fs::path p(opt.trace_path);
    const std::string path = opt.trace_boards.size() == 1
                                 ? p.string()
                                 : (p.parent_path() / (p.stem().string() + ".b" +
                                                       std::to_string(b) + p.extension().string()))
                                       .string();
    cfg.traces[static_cast<size_t>(b)] = sepia::BoardTrace{path, opt.trace_first, opt.trace_last};
    trace_paths.push_back(path);
  }
  return cfg;
}

}  // namespace

int main(int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  // Frames are made on the renderer's worker thread and freed on SystemC's: with glibc's
  // per-thread arenas the freed memory is not reused and a long run's heap creeps up by
  // some 20 bytes a frame (measured at 10^4 frames; 6 with one arena). One arena keeps a
  // 10^5-frame run's peak within 10% of a 10^3-frame run's; the renderer's threads keep
  // their scratch from frame to frame, so they seldom allocate.
  mallopt(M_ARENA_MAX, 1);
  sepia::SimOptions opt;
  if (const int rc = sepia::parse_sim_options(argc, argv, opt); rc >= 0) return rc;
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  namespace fs = std::filesystem;
  // Under mpirun with K > 1 ranks (rank_exchange.h): each rank simulates its boards and
  // hosts; rank 0 alone writes the frames, report.json and the summary; the others print
  // nothing but errors.
  sepia::RankExchange* ranks = nullptr;
  struct Finish {
    ~Finish() { sepia::finish_ranks(); }
  } finish;
  try {
    ranks = sepia::start_ranks(&argc, &argv);
  } catch (const std::exception& e) {
    std::cerr << "sepia-sim: error: " << e.what() << "\n";
    return 1;
  }
  const bool root = !ranks || ranks->rank() == 0;
  auto fail = [&](int code) {
    if (ranks) ranks->abort(code);  // the other ranks would wait for this one for ever
    return code;
  };
  if (!root) std::cout.setstate(std::ios::failbit);
  if (ranks) {
    // What no rank can run: every rank knows, so rank 0 alone says it, and none aborts.
    std::string no;
    if (opt.fidelity == sepia::Fidelity::Golden) {
      no = "--fidelity golden has no network to spread over ranks: run it in one process";
    } else if (!opt.timeline_path.empty() || !opt.trace_boards.empty() || opt.trace_on_mismatch) {
      no = "--timeline, --trace and --trace-on-mismatch are not supported across ranks: run "
           "them in one process";
    } else if (opt.link_ber > 0 || opt.drop > 0 ||
               std::any_of(opt.failures.begin(), opt.failures.end(), [](const sepia::Failure& f) {
                 return f.kind == sepia::Failure::kBoardStall;
               })) {
      // Both decide during the run on one rank what the others must act on at the same
      // simulated time: the receiving RTL's NACK, which a damaged packet's sender waits for,
      // and the cluster manager's declaring a board dead (which remaps later frames).
      no = "--link-ber, --drop and --stall are not supported across ranks yet (a receiving "
           "board's answer and the cluster manager's dead boards do not cross ranks): run "
           "them in one process; --fail works across ranks";
    } else if (opt.nodes < ranks->size()) {
      no = "--nodes " + std::to_string(opt.nodes) + ": fewer boards than the " +
           std::to_string(ranks->size()) + " ranks";
    }
    if (!no.empty()) {
      if (root) std::cerr << "sepia-sim: error: " << no << "\n";
      return 1;
    }
  }
  try {
    if (root) fs::create_directories(opt.out_dir);
    std::cout << "sepia-sim: "
              << (opt.volume_path.empty() ? "scene '" + opt.scene + "'" : opt.volume_path) << ", "
              << opt.nodes << " nodes (" << sepia::to_string(opt.partition) << "), " << opt.width
              << "x" << opt.height << ", " << opt.frames << " frame(s), "
              << sepia::to_string(opt.topology) << " network, fidelity "
              << sepia::to_string(opt.fidelity) << ", blend " << opt.blend << ", "
              << opt.channel_bits << "-bit channels";
    if (!opt.rtl_boards.empty()) std::cout << " (rtl boards: " << opt.rtl_boards.size() << ")";
    std::cout << "\n  output in " << fs::absolute(opt.out_dir).string() << "\n";

    sepia::RunScene scene(opt);
    // Across ranks each rank renders its own nodes' bricks, exchanging them on the
    // renderer's thread, on a channel of its own.
    std::unique_ptr<sepia::RankExchange> render_ranks;
    if (ranks) {
      render_ranks = ranks->duplicate();
      scene.render_across(render_ranks.get());
    }
    sepia::FrameDisplay display(opt, scene);
    // The renderer in the loop: every host and the display take each frame once.
    const bool golden = opt.fidelity == sepia::Fidelity::Golden;
    int takers = golden ? 1 : opt.nodes + 1;  // this process's hosts and display
    if (ranks) {
      takers = 1;  // the conservative windows read each frame's tiles (window_sync.h)
      for (int e = 0; e <= opt.nodes; ++e) {
        takers += sepia::owner_of(e, opt.nodes, ranks->size()) == ranks->rank() ? 1 : 0;
      }
    }
    sepia::RenderedFrames frames(opt.frames, opt.nodes, takers,
                                 [&](int f) { return scene.make_frame(f); });
    sepia::ClusterResult r;
    std::vector<uint64_t> base_planes_rendered;  // across ranks: by rank
    std::vector<double> cpu_seconds;             // across ranks: by rank, to the run's end
    std::vector<std::string> trace_paths;
    if (golden) {
      // The boards' path with no time, held by the display against the pixel-wise
      // composition.
      const auto b0 = std::chrono::steady_clock::now();
      for (int f = 0; f < opt.frames; ++f) {
        const sepia::ClusterFramePtr cf = frames.frame(f);
        if (cf->scene.depth) {
          std::vector<uint32_t> z;
          sepia::ImageWide sbp = sepia::golden_board_pipeline_wide(cf->scene, cf->plan, &z);
          display.frame_done_depth(*cf, std::move(sbp), std::move(z), sc_core::SC_ZERO_TIME);
        } else if (cf->scene.channel_bits == 8) {
          display.frame_done(*cf, sepia::golden_board_pipeline(cf->scene, cf->plan),
                             sc_core::SC_ZERO_TIME);
        } else {
          display.frame_done_wide(*cf, sepia::golden_board_pipeline_wide(cf->scene, cf->plan),
                                  sc_core::SC_ZERO_TIME);
        }
      }
      r.sim_wall_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
    } else {
      sepia::ClusterConfig cfg = cluster_config(opt, trace_paths);
      if (root) cfg.tap = &display.tap();  // (locates a mismatch among rank 0's boards only)
      cfg.ranks = ranks;
      r = sepia::run_cluster(frames, display, cfg, !opt.quiet);
      if (ranks) {
        // Each brick rendered once over the ranks, on its owner's (sim_rank_frames.h).
        base_planes_rendered = ranks->by_rank<uint64_t>(scene.base_planes_rendered());
        cpu_seconds = ranks->by_rank(sepia::process_cpu_seconds());
      }
      if (!root) return 0;
      // The SystemC run's own time: less the waits for the renderer and the display's
      // work, which run in the loop.
      r.render_wait_seconds = frames.wait_seconds();
      r.display_wall_seconds = display.result().wall_seconds;
      r.sim_wall_seconds =
          std::max(0.0, r.sim_wall_seconds - r.render_wait_seconds - r.display_wall_seconds);
    }

    const sepia::DisplayResult& shown = display.result();
    sepia::write_wave_saves(opt, trace_paths, r, shown.first_mismatch);
    const nlohmann::json speed = sepia::measure_simulation_speed(opt, r);
    sepia::RunTimes times;
    // Everything but writing report.json itself: parsing, rendering, the run, the
    // display's checks and PNGs, and the speed anchor.
    times.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    times.golden_wall_seconds = shown.golden_wall_seconds;
    nlohmann::json report = sepia::make_report(opt, scene, r, shown, trace_paths, speed, times);
    if (r.ranks > 1) {
      // Only across ranks (so a one-process report is as it was): how the run was spread.
      report["ranks"] = {
          {"count", r.ranks},
          {"lookahead_ns", r.lookahead.to_seconds() * 1e9},
          {"sync_windows", r.sync_windows},
          {"sync_windows_per_frame", static_cast<double>(r.sync_windows) / opt.frames},
          {"markers_across_ranks", r.markers_across_ranks},
          {"base_planes_rendered", base_planes_rendered},
          // What the windows' exchanges cost, by rank (WindowSync::Cost): collectives and
          // bytes are the same from run to run, the seconds are wall-clock (waits included).
          {"window_collectives_per_frame", per_frame(r.window_collectives, opt.frames)},
          {"window_bytes_sent_per_frame", per_frame(r.window_bytes_sent, opt.frames)},
          {"window_collective_seconds", r.window_collective_seconds},
          {"window_booking_seconds", r.window_booking_seconds},
          {"cpu_seconds", cpu_seconds}};
    }
    if (opt.trace_on_mismatch && shown.first_mismatch && shown.first_mismatch->board >= 0) {
      // A re-run that fails is said, and the run's own report is still written.
      try {
        const sepia::MismatchTrace t = sepia::trace_mismatch(opt, *shown.first_mismatch, r);
        report["first_mismatch"]["trace"] = {{"fst", t.trace},
                                             {"save_files", t.save_files},
                                             {"log", t.log},
                                             {"frames", t.frames},
                                             {"same_in_rerun", t.same}};
      } catch (const std::runtime_error& e) {
        std::cerr << "sepia-sim: error: --trace-on-mismatch: " << e.what() << "\n";
        report["first_mismatch"]["trace"] = nullptr;
      }
    }
    sepia::write_report(opt, scene, report, r, shown, times);
    // The retry follows golden's answer to each packet; an rtl network interface that
    // answered otherwise is a board bug, however right the frames are.
    if (r.answer_mismatches > 0) {
      std::cerr << "sepia-sim: error: the rtl boards' sepia_net_rx answered " << r.answer_mismatches
                << " packet(s) otherwise than golden (report.json answer_mismatches)\n";
      return 1;
    }
    return shown.bitexact ? 0 : 1;
  } catch (const sc_core::sc_report& e) {
    // An exception out of a SystemC process (a frame the topology cannot composite)
    // reaches here as a report: its message alone, on one line.
    std::string msg = e.get_msg();
    for (auto& ch : msg) {
      if (ch == '\n') ch = ' ';
    }
    std::cerr << "sepia-sim: error: " << msg << "\n";
    return fail(1);
  } catch (const std::exception& e) {
    std::cerr << "sepia-sim: error: " << e.what() << "\n";
    return fail(1);
  }
}
