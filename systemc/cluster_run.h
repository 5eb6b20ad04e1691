// Runs the cluster co-simulation for a sequence of frames and measures it.
// One call per process: SystemC elaborates once.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cluster_top.h"
#include "frame_log.h"

namespace sepia {

struct ClusterResult {
  std::vector<ImageRgba8> sbps;      // the display's SBP of each frame
  std::vector<ImageWide> wide_sbps;  // frames at channel_bits > 8: the SBPs at that width
  std::vector<std::vector<uint32_t>> depth_sbps;  // depth frames: each SBP pixel's depth
  FrameLog<double> latency_ms;                    // frame tick to the display's last tile
  // Sustained frame rate. Measured, (frames - 1) / (last completion - first completion),
  // from 2 frames on; for 1 frame derived: 1 / max(busiest resource's busy time, frame
  // period), with simulated_fps_measured false.
  double simulated_fps = 0;
  bool simulated_fps_measured = false;
  std::string busiest_resource;        // network link, board blend or rendering: busy time
  bool tick_bound = true;              // the rate is the frame tick's (within 1%)
  double link_utilization_max = 0;     // busiest link's busy time / simulated time
  uint64_t board_cycles = 0;           // summed over boards: rtl cycles clocked, model busy
  uint64_t board_busy_cycles = 0;      // summed over boards: a tile in the board, or CSR writes
  uint64_t board_busy_cycles_max = 0;  // the busiest board's (what busiest_resource uses)
  uint64_t rtl_board_cycles = 0;       // of those, clocked in the Verilated RTL
  // rtl: cycles a board sat at rest with its clock gated, not clocked (BoardTiming::
  // gate_idle_clock); off, board_cycles holds them
  uint64_t board_gated_cycles = 0;
  uint64_t packets = 0, contention_waits = 0;
  uint64_t handshake_violations = 0;  // AXI-Stream and credit rules the rtl boards broke
  // Of the rtl boards' batches, those a worker thread clocked (--threads): depends on the
  // machine's load, so it is no result of the simulation.
  uint64_t worker_batches = 0;
  // The pool's own counts (batch_pool.h; this rank's, of the pool this cluster shares with
  // the lockstep clusters of its thread count).
  BatchPool::Stats batch_stats;
  double sim_wall_seconds = 0;      // wall time of the SystemC run alone
  double render_wait_seconds = 0;   // of the run's wall time, waiting for frames to render
  double display_wall_seconds = 0;  // of it, the display sink's work (checks, PNGs)
  int network_levels = 0;
  // Delivery (network.h) in all, and (sparse) the frames where something went wrong:
  // retries, crc_errors, timeouts, failovers, lost_tiles (the transmitters' give-ups).
  DeliveryCounts delivery;
  std::map<int, DeliveryCounts> delivery_faults;
  DeliveryCounts delivery_of(int frame) const;  // zero for a clean frame
  // rtl boards: packets their net_rx dropped (CSRs), and the damaged packets the links
  // brought them; equal when the RTL rejects every packet the golden check rejects.
  uint64_t rtl_rx_errors = 0, rtl_damaged = 0;
  // Every answer a receiver gave (Network::answers: the RTL's at rtl boards), the RTL answers
  // that differ from golden's or came after the sender's timeout, the rtl boards' CSR counts
  // of answers and duplicates, and the duplicates the network brought them.
  std::vector<Network::Answer> answers;
  uint64_t answer_mismatches = 0, answers_pending = 0;
  Board::AnswerCounts rtl_answer_csrs;
  uint64_t rtl_frames_done = 0;  // the rtl boards' FRAMES_DONE CSRs, summed
  uint64_t rtl_duplicates_sent = 0;
  // Damaged packets to rtl boards whose sender acted on the RTL's answer, and those the RTL
  // did not answer by the sender's timeout (Network::rtl_answers_acted_on, _late).
  uint64_t rtl_answers_acted_on = 0, rtl_answers_late = 0;
  // rtl: frames aborted (CTRL.net_end) while local tiles of them were still to go through.
  uint64_t rtl_net_end_local_pending = 0;
  // rtl: answers the boards' net_rx gave while their frame's thread was held sending or
  // between frames (BoardRtl::serve_rx).
  uint64_t rtl_served_answers = 0;
  // By frame: ok (nothing went wrong), recovered (packets resent or paths failed over, the
  // frame whole), degraded (whole but for the bricks of dead boards: missing_bricks),
  // lost (the watchdog ended it: lost_reason says why). A byte a frame.
  enum FrameStatus : uint8_t { kOk, kRecovered, kDegraded, kLost };
  FrameLog<FrameStatus> frame_status;
  static const char* status_name(FrameStatus s);
  std::string status(int frame) const {
    return status_name(frame_status.at(static_cast<size_t>(frame)));
  }
  std::map<int, std::string> lost_reason;  // the lost frames only
  std::string reason(int frame) const;
  std::vector<Failure> failures;                     // what the run broke
  std::vector<int> missing_bricks(int frame) const;  // the boards dead by then
  int frames_ok = 0, frames_recovered = 0, frames_degraded = 0, frames_lost = 0;
  // Spread over ranks (ClusterConfig::ranks): how many, the conservative windows' count and
  // lookahead (window_sync.h), and the frame-abort markers that crossed ranks. One process:
  // 1 rank (its windows counted too), 0 with ClusterConfig::windowed off.
  int ranks = 0;
  uint64_t sync_windows = 0, markers_across_ranks = 0;
  sc_core::sc_time lookahead;
  // Each rank's WindowSync::Cost, by rank (across ranks only).
  std::vector<uint64_t> window_collectives, window_bytes_sent;
  std::vector<double> window_collective_seconds, window_booking_seconds;
};

// Frames rendered in the loop (frame_source.h): the hosts take each from `frames` at its
// tick, the display hands each SBP to `sink` as it completes; r.sbps stays empty.
// progress: print a line on stderr about once a second of wall time.
ClusterResult run_cluster(FrameSource& frames, FrameSink& sink, const ClusterConfig& cfg,
                          bool progress);
struct StreamJob {
  FrameSource* frames;
  FrameSink* sink;
  ClusterConfig cfg;
};
std::vector<ClusterResult> run_streams_lockstep(const std::vector<StreamJob>& jobs, bool progress);

// Frames made beforehand (tests): every SBP comes back in r.sbps.
ClusterResult run_cluster(const std::vector<FrameScene>& frames,
                          const std::vector<PipelinePlan>& plans, const ClusterConfig& cfg,
                          bool progress);

// Several clusters, independent but in one SystemC simulation (lockstep in simulated
// time): the same frames at different fidelity levels or quanta, or different node
// counts, compared in one run. sim_wall_seconds is the whole run's.
struct ClusterJob {
  const std::vector<FrameScene>* frames;
  const std::vector<PipelinePlan>* plans;
  ClusterConfig cfg;
};
std::vector<ClusterResult> run_clusters_lockstep(const std::vector<ClusterJob>& jobs,
                                                 bool progress);
std::vector<ClusterResult> run_clusters_lockstep(const std::vector<FrameScene>& frames,
                                                 const std::vector<PipelinePlan>& plans,
                                                 const std::vector<ClusterConfig>& cfgs,
                                                 bool progress);

}  // namespace sepia
