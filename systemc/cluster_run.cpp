#include "cluster_run.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "board_rtl.h"
#include "worker_pool.h"

namespace sepia {

namespace {

// Spread over ranks: the boards' and hosts' counts summed (or the greatest taken) over
// every rank, on every rank; the network's are the same on every replica, and stay.
void reduce_over_ranks(RankExchange& ranks, ClusterResult& r, double& render_busy) {
  // One list of the summed counts (read, summed over the ranks, written back).
  uint64_t* const summed[] = {&r.board_cycles,
                              &r.rtl_board_cycles,
                              &r.worker_batches,
                              &r.board_gated_cycles,
                              &r.handshake_violations,
                              &r.board_busy_cycles,
                              &r.rtl_rx_errors,
                              &r.rtl_damaged,
                              &r.rtl_answer_csrs.acks,
                              &r.rtl_answer_csrs.nacks,
                              &r.rtl_answer_csrs.duplicates,
                              &r.rtl_frames_done,
                              &r.rtl_duplicates_sent,
                              &r.answer_mismatches,
                              &r.answers_pending,
                              &r.rtl_net_end_local_pending,
                              &r.rtl_served_answers};
  std::vector<uint64_t> sums;
  for (const uint64_t* p : summed) sums.push_back(*p);
  ranks.sum(sums);
  for (size_t i = 0; i < sums.size(); ++i) *summed[i] = sums[i];
  std::vector<uint64_t> maxes = {r.board_busy_cycles_max};
  ranks.max(maxes);
  r.board_busy_cycles_max = maxes[0];
  std::vector<double> dmax = {render_busy};
  ranks.max(dmax);
  render_busy = dmax[0];
}

// The transmitters' give-ups by frame (Board::lost_tiles), of every rank's boards.
std::map<int, uint64_t> lost_tiles_over_ranks(RankExchange* ranks, const ClusterTop& top) {
  std::map<int, uint64_t> lost;
  for (const auto& b : top.boards()) {
    for (const auto& [f, n] : b->lost_tiles()) lost[f] += n;
  }
  if (!ranks) return lost;
  std::vector<uint8_t> mine;
  for (const auto& [f, n] : lost) {
    const int64_t rec[2] = {f, static_cast<int64_t>(n)};
    const auto* p = reinterpret_cast<const uint8_t*>(rec);
    mine.insert(mine.end(), p, p + sizeof rec);
  }
  lost.clear();
  for (const auto& bytes : ranks->allgather(0, mine).bytes) {
    for (size_t i = 0; i + 16 <= bytes.size(); i += 16) {
      int64_t rec[2];
      std::copy(bytes.begin() + static_cast<long>(i), bytes.begin() + static_cast<long>(i + 16),
                reinterpret_cast<uint8_t*>(rec));
      lost[static_cast<int>(rec[0])] += static_cast<uint64_t>(rec[1]);
    }
  }
  return lost;
}

ClusterResult measure(ClusterTop& top, const ClusterConfig& cfg, int nframes) {
  const sc_core::sc_time period = cfg.host.frame_period;
  ClusterResult r;
  if (const WindowSync* w = top.window()) {
    r.ranks = cfg.ranks ? cfg.ranks->size() : 1;
    r.sync_windows = w->windows();
    r.lookahead = w->lookahead();
    std::vector<uint64_t> crossed = {w->remote_absent()};
    if (cfg.ranks) cfg.ranks->sum(crossed);
    r.markers_across_ranks = crossed[0];
    if (cfg.ranks) {
      const WindowSync::Cost& c = w->cost();
      r.window_collectives = cfg.ranks->by_rank<uint64_t>(c.collectives);
      r.window_bytes_sent = cfg.ranks->by_rank<uint64_t>(c.bytes_sent);
      r.window_collective_seconds = cfg.ranks->by_rank(c.collective_seconds);
      r.window_booking_seconds = cfg.ranks->by_rank(c.booking_seconds);
    }
  }
  // Busy time of each kind of resource over the run; the busiest bounds the rate.
  double board_busy = 0, render_busy = 0;
  for (const auto& b : top.boards()) {
    r.board_cycles += b->cycles();
    if (std::string(b->fidelity()) == "rtl") r.rtl_board_cycles += b->cycles();
    if (const auto* rtl = dynamic_cast<const BoardRtl*>(b.get())) {
      r.worker_batches += rtl->worker_batches();
      r.board_gated_cycles += rtl->gated_cycles();
    }
    r.handshake_violations += b->handshake_violations();
    r.board_busy_cycles += b->busy_cycles();
    r.board_busy_cycles_max = std::max(r.board_busy_cycles_max, b->busy_cycles());
  }
  r.batch_stats = top.batch_stats();
  for (const auto& h : top.hosts()) {
    render_busy = std::max(render_busy, h->render_busy().to_seconds());
  }
  // rtl boards: the packets still queued for their net_rx answered (after the run).
  for (const auto& b : top.boards()) b->finish_answers();
  for (const auto& b : top.boards()) {
    if (std::string(b->fidelity()) == "rtl") {
      r.rtl_rx_errors += b->rx_errors();
      r.rtl_damaged += top.network().damaged_to(b->id());
      const Board::AnswerCounts a = b->rx_answer_counts();
      r.rtl_answer_csrs.acks += a.acks;
      r.rtl_answer_csrs.nacks += a.nacks;
      r.rtl_answer_csrs.duplicates += a.duplicates;
      r.rtl_frames_done += b->rtl_frames_done();
      r.rtl_duplicates_sent += top.network().duplicates_to(b->id());
      if (const auto* rb = dynamic_cast<const BoardRtl*>(b.get())) {
        r.rtl_net_end_local_pending += rb->net_end_local_pending();
        r.rtl_served_answers += rb->served_answers();
      }
    }
  }
  r.answer_mismatches = top.network().answer_mismatches();
  r.answers_pending = top.network().answers_pending();
  r.rtl_answers_acted_on = top.network().rtl_answers_acted_on();
  r.rtl_answers_late = top.network().rtl_answers_late();
  if (cfg.ranks) reduce_over_ranks(*cfg.ranks, r, render_busy);
  const std::map<int, uint64_t> lost = lost_tiles_over_ranks(cfg.ranks, top);
  if (!top.has_display()) return r;  // another rank: rank 0 reports

  auto& disp = top.display();
  r.latency_ms = std::move(disp.latency_ms());
  const double first_done = disp.first_done().to_seconds();
  const double last_done = disp.last_done().to_seconds();
  // Busy cycles, not cycles clocked: an rtl board clocks only some of the cycles a tile
  // waits in it (none at rest, with its clock gated), and the busiest resource is the same
  // at both levels.
  board_busy = r.board_busy_cycles_max * cfg.board.clock_period.to_seconds();
  const double link_busy = top.network().busiest_link_time().to_seconds();
  const double busiest = std::max({board_busy, render_busy, link_busy});
  r.busiest_resource = busiest == link_busy    ? "network link"
                       : busiest == board_busy ? "board blend"
                                               : "rendering";
  const double per_frame = busiest / nframes;
  // With several frames the rate is measured from the completion times; with one, it is
  // the frame tick's unless a resource is busier than a frame period.
  if (nframes >= 2) {
    const double span = last_done - first_done;
    r.simulated_fps = span > 0 ? (nframes - 1) / span : 0;
    r.simulated_fps_measured = true;
  } else {
    r.simulated_fps = 1.0 / std::max(per_frame, period.to_seconds());
  }
  r.tick_bound = r.simulated_fps >= 0.99 / period.to_seconds();
  // Utilisation over the time the frames occupy: at least one frame period each.
  const double span = std::max(last_done, nframes * period.to_seconds());
  r.link_utilization_max = span > 0 ? link_busy / span : 0;
  r.packets = top.network().packets_sent();
  r.contention_waits = top.network().contention_waits();
  r.network_levels = top.network().levels();
  r.delivery = top.network().totals();
  r.delivery_faults = top.network().frame_faults();
  for (const auto& [f, n] : lost) {
    r.delivery_faults[f].lost_tiles += n;
    r.delivery.lost_tiles += n;
  }
  r.answers = top.network().answers();
  r.failures = top.failures();
  for (int f = 0; f < nframes; ++f) {
    const DeliveryCounts c = r.delivery_of(f);
    const auto missing = disp.missing_tiles().find(f);
    const auto aborted = disp.aborted().find(f);
    if (aborted != disp.aborted().end()) {
      r.lost_reason[f] = aborted->second;  // not the watchdog: told the tile would not come
      r.frame_status.push_back(ClusterResult::kLost);
      ++r.frames_lost;
    } else if (missing != disp.missing_tiles().end()) {
      std::string reason =
          "watchdog: " + std::to_string(missing->second) + " tile(s) missing at the deadline";
      if (c.lost_tiles) {
        reason += ", " + std::to_string(c.lost_tiles) + " packet(s) given up after max retries";
      }
      for (const Failure& fl : r.failures) {
        if (fl.kind == Failure::kBoardStall && fl.frame <= f) {
          reason += ", board " + std::to_string(fl.index) + " stalled";
        }
      }
      r.lost_reason[f] = reason;
      r.frame_status.push_back(ClusterResult::kLost);
      ++r.frames_lost;
    } else if (!failed_boards(r.failures, f).empty()) {
      r.frame_status.push_back(ClusterResult::kDegraded);
      ++r.frames_degraded;
    } else if (c.retries || c.failovers) {
      r.frame_status.push_back(ClusterResult::kRecovered);
      ++r.frames_recovered;
    } else {
      r.frame_status.push_back(ClusterResult::kOk);
      ++r.frames_ok;
    }
  }
  return r;
}

}  // namespace

DeliveryCounts ClusterResult::delivery_of(int frame) const {
  const auto it = delivery_faults.find(frame);
  return it == delivery_faults.end() ? DeliveryCounts{} : it->second;
}

const char* ClusterResult::status_name(FrameStatus s) {
  switch (s) {
    case kOk:
      return "ok";
    case kRecovered:
      return "recovered";
    case kDegraded:
      return "degraded";
    case kLost:
      return "lost";
  }
  return "?";
}

std::string ClusterResult::reason(int frame) const {
  const auto it = lost_reason.find(frame);
  return it == lost_reason.end() ? std::string() : it->second;
}

std::vector<int> ClusterResult::missing_bricks(int frame) const {
  return failed_boards(failures, frame);
}

std::vector<ClusterResult> run_streams_lockstep(const std::vector<StreamJob>& jobs, bool progress) {
  using namespace sc_core;
  std::vector<std::unique_ptr<ClusterTop>> tops;
  int nframes = 0;
  // Clusters that ask for the same thread count share a pool (so a lockstep run can
  // compare counts).
  std::map<int, std::shared_ptr<BatchPool>> pools;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const std::string name = jobs.size() == 1 ? "cluster" : "cluster" + std::to_string(i);
    auto& pool = pools[resolve_threads(jobs[i].cfg.threads)];
    if (!pool) pool = std::make_shared<BatchPool>(jobs[i].cfg.threads);
    tops.push_back(std::make_unique<ClusterTop>(name.c_str(), *jobs[i].frames, *jobs[i].sink,
                                                jobs[i].cfg, pool));
    nframes = std::max(nframes, jobs[i].frames->frame_count());
  }
  auto all_done = [&] {
    for (const auto& t : tops) {
      if (t->has_display() && !t->display().complete()) return false;
    }
    return true;
  };
  // Spread over ranks, every rank stops after the same period: when rank 0's display has
  // every frame, or no rank has anything left to do.
  RankExchange* ranks = jobs.at(0).cfg.ranks;
  if (ranks && ranks->size() > 1 && jobs.size() != 1) {
    throw std::invalid_argument("a run spread over ranks runs one cluster");
  }
  auto go_on = [&](bool done, bool pending) {
    if (!ranks) return !done && pending;
    std::vector<uint64_t> v = {done ? 0u : 1u, pending ? 1u : 0u};
    ranks->max(v);
    return v[0] && v[1];
  };

  // A run that takes more than 100 frame periods past its last tick, or more than a
  // minute of simulated time, is a hang.
  const sc_time period = jobs.at(0).cfg.host.frame_period;
  const sc_time limit = period * (nframes + 100.0) > sc_time(60, SC_SEC)
                            ? period * (nframes + 100.0)
                            : sc_time(60, SC_SEC);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  do {
    sc_start(period);
    const auto now = std::chrono::steady_clock::now();
    if (progress && tops[0]->has_display() && now - last_print > std::chrono::seconds(1)) {
      last_print = now;
      std::fprintf(stderr, "sepia-sim: %d/%d frames at %.1f ms simulated, %.1f s wall\n",
                   tops[0]->display().completed(), nframes, sc_time_stamp().to_seconds() * 1e3,
                   std::chrono::duration<double>(now - t0).count());
    }
  } while (go_on(all_done(), sc_pending_activity()) && sc_time_stamp() < limit);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (ranks) {
    // Rank 0 has not every frame: every rank stops with the error; rank 0's says why.
    std::vector<uint64_t> short_of = {all_done() ? 0u : 1u};
    ranks->max(short_of);
    if (short_of[0] && !tops[0]->has_display()) {
      throw std::runtime_error("the run stopped short of its frames on rank 0");
    }
  }
  for (size_t i = 0; i < tops.size(); ++i) {
    if (tops[i]->has_display() && !tops[i]->display().complete()) {
      throw std::runtime_error(
          "simulation stopped at " + sc_time_stamp().to_string() + " with the display holding " +
          std::to_string(tops[i]->display().completed()) + " of " +
          std::to_string(jobs[i].frames->frame_count()) + " frames (a hang or a lost tile)");
    }
  }
  std::vector<ClusterResult> results;
  for (size_t i = 0; i < tops.size(); ++i) {
    results.push_back(measure(*tops[i], jobs[i].cfg, jobs[i].frames->frame_count()));
    results.back().sim_wall_seconds = wall;
  }
  return results;
}

std::vector<ClusterResult> run_clusters_lockstep(const std::vector<ClusterJob>& jobs,
                                                 bool progress) {
  std::vector<std::unique_ptr<FrameList>> lists;
  std::vector<std::unique_ptr<FrameCollector>> sinks;
  std::vector<StreamJob> streams;
  for (const ClusterJob& j : jobs) {
    lists.push_back(std::make_unique<FrameList>(*j.frames, *j.plans));
    sinks.push_back(std::make_unique<FrameCollector>());
    streams.push_back(StreamJob{lists.back().get(), sinks.back().get(), j.cfg});
  }
  std::vector<ClusterResult> results = run_streams_lockstep(streams, progress);
  for (size_t i = 0; i < results.size(); ++i) {
    results[i].sbps = sinks[i]->take();
    results[i].wide_sbps = sinks[i]->take_wide();
    results[i].depth_sbps = sinks[i]->take_depth();
  }
  return results;
}

std::vector<ClusterResult> run_clusters_lockstep(const std::vector<FrameScene>& frames,
                                                 const std::vector<PipelinePlan>& plans,
                                                 const std::vector<ClusterConfig>& cfgs,
                                                 bool progress) {
  std::vector<ClusterJob> jobs;
  for (const auto& c : cfgs) jobs.push_back(ClusterJob{&frames, &plans, c});
  return run_clusters_lockstep(jobs, progress);
}

ClusterResult run_cluster(const std::vector<FrameScene>& frames,
                          const std::vector<PipelinePlan>& plans, const ClusterConfig& cfg,
                          bool progress) {
  return run_clusters_lockstep(frames, plans, {cfg}, progress).at(0);
}

ClusterResult run_cluster(FrameSource& frames, FrameSink& sink, const ClusterConfig& cfg,
                          bool progress) {
  return run_streams_lockstep({StreamJob{&frames, &sink, cfg}}, progress).at(0);
}

}  // namespace sepia
