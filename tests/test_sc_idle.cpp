// Idle cycles: an rtl board at rest (BoardDriver::at_rest: nothing in it can change before
// more input) has its clock gated until its next arrival (BoardTiming::gate_idle_clock).
// Gating off, the board clocks those cycles instead, and run_at_rest checks each of them
// changed nothing. Gating must change nothing but the cycles evaluated: each case runs the
// same frames with gating on and off, as clusters in one SystemC simulation (lockstep), on
// 5 and 7 nodes (one board traced), chain and switched, at several quanta, and compares pixels,
// every frame latency, every span of the timeline (each packet's time on each link, each board's
// transmissions), packet counts, simulated fps and busy cycles exactly. The driver-level
// cases hold the rest test itself: found within a few cycles of the last word, never while
// a tile is in the pipeline, and a gap clocked at rest or skipped gives the same packets and
// counters (all but the free-running CYCLES).
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "board_driver.h"
#include "cluster_run.h"
#include "sc_small_orbit.h"
#include "sepia_packet.h"

using namespace sepia;

namespace {

// The timeline's events, sorted, with the cluster's name (which differs between the
// clusters of one lockstep run) taken out.
std::vector<std::string> timeline_events(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = std::regex_replace(ss.str(), std::regex("cluster[0-9]+"), "cluster");
  std::vector<std::string> ev;
  std::istringstream lines(text);
  for (std::string l; std::getline(lines, l);) ev.push_back(l);
  std::sort(ev.begin(), ev.end());
  return ev;
}

void same_gated_or_not(bool switched) {
  const std::vector<int> node_counts = {5, 7};
  const std::vector<uint64_t> quanta = {1, 37, 256};
  std::vector<PlannedFrames> planned;
  for (int n : node_counts) planned.push_back(small_orbit(n, switched));
  std::vector<ClusterJob> jobs;
  std::vector<std::string> timelines;
  for (size_t i = 0; i < node_counts.size(); ++i) {
    for (uint64_t q : quanta) {
      for (bool gate : {true, false}) {
        ClusterConfig cfg;
        cfg.network.switched = switched;
        cfg.board.quantum_cycles = q;
        cfg.board.gate_idle_clock = gate;
        cfg.board_is_rtl.assign(static_cast<size_t>(node_counts[i]), true);
        // On 7 nodes board 2 is traced: the traced build, dumping, rests and gates alike.
        if (node_counts[i] == 7) {
          cfg.traces.resize(7);
          cfg.traces[2].path = "test_sc_idle_" + std::string(switched ? "sw" : "chain") + "_" +
                               std::to_string(jobs.size()) + ".fst";
        }
        cfg.timeline_path = "test_sc_idle_" + std::string(switched ? "sw" : "chain") + "_" +
                            std::to_string(jobs.size()) + ".json";
        timelines.push_back(cfg.timeline_path);
        jobs.push_back(ClusterJob{&planned[i].frames, &planned[i].plans, cfg});
      }
    }
  }
  const std::vector<ClusterResult> r = run_clusters_lockstep(jobs, false);
  for (size_t j = 0; j < r.size(); j += 2) {
    const ClusterResult& on = r[j];
    const ClusterResult& off = r[j + 1];
    const size_t i = j / (2 * quanta.size());
    INFO(node_counts[i] << " nodes, quantum " << quanta[(j / 2) % quanta.size()]);
    REQUIRE(on.sbps.size() == planned[i].golden.size());
    REQUIRE(off.sbps.size() == planned[i].golden.size());
    for (size_t f = 0; f < on.sbps.size(); ++f) {
      INFO("frame " << f);
      CHECK(on.sbps[f].px == planned[i].golden[f].px);
      CHECK(off.sbps[f].px == on.sbps[f].px);
    }
    CHECK(on.latency_ms == off.latency_ms);  // exactly: the same simulated times
    CHECK(on.simulated_fps == off.simulated_fps);
    CHECK(on.board_busy_cycles == off.board_busy_cycles);
    CHECK(on.board_busy_cycles_max == off.board_busy_cycles_max);
    CHECK(on.packets == off.packets);
    CHECK(on.contention_waits == off.contention_waits);
    CHECK(on.handshake_violations == 0);
    CHECK(off.handshake_violations == 0);
    CHECK(on.link_utilization_max == off.link_utilization_max);
    CHECK(on.busiest_resource == off.busiest_resource);
    // Every packet at the same time on every link, every board's spans the same.
    const auto ev_on = timeline_events(timelines[j]);
    CHECK(ev_on.size() > 10);
    CHECK(ev_on == timeline_events(timelines[j + 1]));
    // Not vacuous: gating skipped cycles, and off, the board clocked just those.
    CHECK(on.board_gated_cycles > 0);
    CHECK(off.board_gated_cycles == 0);
    CHECK(on.board_cycles + on.board_gated_cycles == off.board_cycles);
  }
}

// One 16x16 frame on a board: a network tile and a local tile of the same id, blended.
struct OneTile {
  golden::BoardFrameConfig cfg;
  std::vector<uint32_t> packet, local;
  OneTile() {
    cfg.op = golden::BlendOp::kOver;
    cfg.node = 3;
    cfg.next_hop = 4;
    cfg.frame = 1;
    cfg.tile_words = 256;
    cfg.tile_ids = 4;
    cfg.net_tiles = 1;
    cfg.local_tiles = 1;
    std::vector<uint64_t> px(256);
    for (size_t i = 0; i < px.size(); ++i) px[i] = 0x80402010u + static_cast<uint32_t>(i);
    packet::Header h;
    h.destination = 3;
    h.frame = 1;
    h.tile = 2;
    h.length = 256;
    for (uint64_t w : packet::build(h, px, BoardDriver::kWidth)) {
      packet.push_back(static_cast<uint32_t>(w));
    }
    for (size_t i = 0; i < 256; ++i) local.push_back(0x40200000u + static_cast<uint32_t>(i));
  }
};

// Runs the frame, the network tile `gap` cycles after the local tile is waiting; the gap
// clocked at rest (`clock_gap`) or skipped.
struct Run {
  std::vector<TxPacket> out;
  BoardStatus status;
  uint64_t rest_after_local = 0, rest_after_net = 0;
};
Run run_one(uint64_t gap, bool clock_gap) {
  const OneTile t;
  BoardDriver b(false, BoardBuild::kOver);
  b.set_tx_auto_credit(true);
  b.configure_frame(t.cfg);
  b.push_local_tile(2, t.local);
  Run r;
  r.rest_after_local = b.run_to_rest(100000);
  REQUIRE(b.at_rest());  // the local tile waits for its partner: nothing moves
  CHECK(b.tx_packets() == 0);
  CHECK(b.run_to_rest(1000) == 0);  // at rest, it stays so: nothing clocked
  if (clock_gap) b.run_at_rest(gap);
  b.push_rx_packet(t.packet);
  CHECK_FALSE(b.at_rest());
  r.rest_after_net = b.run_to_rest(100000);
  REQUIRE(b.at_rest());
  for (TxPacket p; b.pop_tx_packet(&p);) r.out.push_back(std::move(p));
  r.status = b.status();
  return r;
}

}  // namespace

TEST_CASE("idle: rtl chain on 5 and 7 nodes at quanta 1 37 256: the same gated or not",
          "[sc][idle]") {
  same_gated_or_not(false);
}

TEST_CASE("idle: rtl switched on 5 and 7 nodes at quanta 1 37 256: the same gated or not",
          "[sc][idle]") {
  same_gated_or_not(true);
}

TEST_CASE("idle: rest is found within a few cycles and never with a tile in the board",
          "[sc][idle]") {
  // Every build's layout is recognised (else its boards would never rest, nor be gated).
  for (bool traced : {false, true}) {
    for (BoardBuild build : {BoardBuild::kFull, BoardBuild::kOver}) {
      BoardDriver probe(traced, build);
      INFO("traced " << traced << ", build " << to_string(build));
      CHECK(probe.rest_detectable());
    }
  }
  const Run skipped = run_one(5000, false);
  const Run clocked = run_one(5000, true);
  // The local tile's first word is offered and held (no partner yet): rest within a few
  // cycles of the frame's start, not after a drain window.
  CHECK(skipped.rest_after_local <= 8);
  // With the partner, the tile goes through: a packet of 256 words + header and CRC takes
  // at least 260 cycles from the first word in (528 for a network tile: BoardTiming), and
  // rest comes only once the packet is out, within a few cycles.
  CHECK(skipped.rest_after_net >= 528);
  CHECK(skipped.rest_after_net <= 528 + 8);
  REQUIRE(skipped.out.size() == 1);
  REQUIRE(clocked.out.size() == 1);
  CHECK(skipped.out[0].words == clocked.out[0].words);
  CHECK(skipped.out[0].words.size() == 256 + packet::kHeaderWords + 1);
  CHECK(skipped.rest_after_local == clocked.rest_after_local);
  CHECK(skipped.rest_after_net == clocked.rest_after_net);
  // Every counter but CYCLES the same; CYCLES counts the gap clocked.
  const BoardStatus& a = skipped.status;
  const BoardStatus& b = clocked.status;
  CHECK(a.frame_done);
  CHECK(a.frame_done == b.frame_done);
  CHECK(a.tx_credits == b.tx_credits);
  CHECK(a.net_in == b.net_in);
  CHECK(a.tiles_out == b.tiles_out);
  CHECK(a.blended == 1);
  CHECK(a.blended == b.blended);
  CHECK(a.pass_net == b.pass_net);
  CHECK(a.pass_local == b.pass_local);
  CHECK(a.rx_drops == b.rx_drops);
  CHECK(a.tx_stall_cycles == b.tx_stall_cycles);
  CHECK(a.credit_wait_cycles == b.credit_wait_cycles);
  CHECK(a.frames_done == b.frames_done);
  CHECK(b.cycles == a.cycles + 5000);
}

TEST_CASE("idle: run_at_rest refuses a board that is not at rest", "[sc][idle]") {
  const OneTile t;
  BoardDriver b(false, BoardBuild::kOver);
  b.set_tx_auto_credit(true);
  b.configure_frame(t.cfg);
  CHECK_FALSE(b.at_rest());
  CHECK_THROWS_AS(b.run_at_rest(1), std::logic_error);
  // With random stalls the RNG draws on idle cycles too: never at rest.
  BoardDriver s(false, BoardBuild::kOver);
  s.set_stalls(BoardStalls{0, 0, 10, 7});
  CHECK_FALSE(s.rest_detectable());
  s.run_to_rest(100);
  CHECK_FALSE(s.at_rest());
}
