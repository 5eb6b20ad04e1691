// The SystemC cluster: every frame at the display equals the golden composition along the
// frame's pipeline, at every fidelity level, on both topologies. One SystemC simulation
// per test case (ctest runs each case in its own process).
#include <catch2/catch.hpp>

#include "board_driver.h"
#include "cluster_run.h"
#include "layer_scene.h"

using namespace sepia;

namespace {

struct Case {
  int nodes = 5, frames = 3;
  bool switched = true;
  bool reverse_order = false;  // visibility order N-1 .. 0
  std::vector<bool> rtl;
  uint64_t quantum = 256;
  double link_bytes_per_second = 125e6;
};

ClusterResult run_case(const Case& c) {
  const int w = 67, h = 45;  // not multiples of the tile: edge tiles are clipped
  std::vector<FrameScene> scenes;
  for (int f = 0; f < c.frames; ++f) {
    scenes.push_back(layer_frame_scene(c.nodes, w, h, 16, f));
    if (c.reverse_order) std::reverse(scenes.back().order.begin(), scenes.back().order.end());
  }
  const PlannedFrames p = plan_frames(std::move(scenes), !c.switched);
  const auto& golden = p.golden;
  ClusterConfig cfg;
  cfg.network.switched = c.switched;
  cfg.board.quantum_cycles = c.quantum;
  cfg.network.link_bytes_per_second = c.link_bytes_per_second;
  cfg.board_is_rtl = c.rtl;
  ClusterResult r = run_cluster(p.frames, p.plans, cfg, false);
  REQUIRE(r.sbps.size() == golden.size());
  for (size_t f = 0; f < golden.size(); ++f) {
    INFO("frame " << f);
    CHECK(r.sbps[f].px == golden[f].px);
  }
  return r;
}

}  // namespace

TEST_CASE("cluster, all boards rtl, switched: frames equal golden", "[sc]") {
  Case c;
  c.rtl.assign(5, true);
  const ClusterResult r = run_case(c);
  CHECK(r.rtl_board_cycles == r.board_cycles);
  CHECK(r.board_cycles > 0);
  CHECK(r.handshake_violations == 0);
}

TEST_CASE("cluster, model boards, chain, descending order (local in front)", "[sc]") {
  Case c;
  c.switched = false;
  c.reverse_order = true;
  const ClusterResult r = run_case(c);
  CHECK(r.rtl_board_cycles == 0);
}

TEST_CASE("cluster, mixed fidelity (board 2 rtl), chain, quantum 1", "[sc]") {
  Case c;
  c.switched = false;
  c.rtl = {false, false, true, false, false};
  c.quantum = 1;
  const ClusterResult r = run_case(c);
  CHECK(r.rtl_board_cycles > 0);
  CHECK(r.rtl_board_cycles < r.board_cycles);
}

TEST_CASE("cluster, one node: frames equal golden", "[sc]") {
  Case c;
  c.nodes = 1;
  c.rtl = {true};
  run_case(c);
}

TEST_CASE("cluster: a daisy chain refuses a non-monotone visibility order", "[sc]") {
  FrameScene s = layer_frame_scene(4, 32, 32, 16, 0);
  s.order = {1, 0, 2, 3};
  CHECK_THROWS_AS(plan_pipeline(s, true), std::invalid_argument);
  s.order = {1, 1, 2, 3};
  CHECK_THROWS_AS(plan_pipeline(s, false), std::invalid_argument);
  CHECK_NOTHROW(plan_pipeline(s = layer_frame_scene(4, 32, 32, 16, 0), true));
}

namespace {

// Cycles from pushing the frame's tiles (after its CSR writes) to each tile's packet
// having wholly left the Verilated board, clocked one cycle at a time.
std::vector<uint64_t> board_out_cycles(int net, int local, uint64_t* config_cycles) {
  BoardDriver b;
  b.set_tx_auto_credit(true);
  golden::BoardFrameConfig bc;
  bc.node = 1;
  bc.next_hop = 2;
  bc.tile_words = 256;
  bc.tile_ids = 16;
  bc.net_tiles = static_cast<uint16_t>(net);
  bc.local_tiles = static_cast<uint16_t>(local);
  uint64_t c0 = b.cycles();
  b.configure_frame(bc);
  *config_cycles = b.cycles() - c0;
  for (int i = 0; i < net; ++i) {
    packet::Header h{0, 1, 0, static_cast<uint16_t>(i), 256};
    const auto pkt = packet::build(h, std::vector<uint64_t>(256, 0x80808080u), 8);
    b.push_rx_packet(std::vector<uint32_t>(pkt.begin(), pkt.end()));
  }
  for (int i = 0; i < local; ++i)
    b.push_local_tile(static_cast<uint16_t>(i), std::vector<uint32_t>(256, 0x40404040u));
  c0 = b.cycles();
  std::vector<uint64_t> out;
  TxPacket p;
  while (out.size() < static_cast<size_t>(std::max(net, local)) && b.cycles() - c0 < 10000) {
    b.run(1);
    while (b.pop_tx_packet(&p)) out.push_back(b.cycles() - c0);
  }
  return out;
}

}  // namespace

// BoardModel's cycle counts (systemc/board.h) are the Verilated board's.
TEST_CASE("board timing: the model's stage cycles are the rtl board's", "[sc]") {
  const BoardTiming t;
  const uint64_t words = 256 + t.packet_overhead_cycles;
  const uint64_t local_out = t.decision_cycles + t.pipeline_latency_cycles + 256 + 1;
  uint64_t config = 0;
  const auto local = board_out_cycles(0, 3, &config);
  CHECK(config == t.csr_config_cycles);
  // A local tile: no receive stage; tiles back to back at the transmitter's rate.
  CHECK(local == std::vector<uint64_t>{local_out, local_out + words + t.decision_cycles,
                                       local_out + 2 * (words + t.decision_cycles)});
  // A network tile: received whole first; blended with a local one, no later.
  CHECK(board_out_cycles(1, 0, &config) == std::vector<uint64_t>{words + local_out});
  CHECK(board_out_cycles(1, 1, &config) == std::vector<uint64_t>{words + local_out});
}

// With links far faster than the board, the boards' own rate bounds the frame: the model
// keeps the rtl's latency (within a clock a node, plus one) there too.
TEST_CASE("cluster timing, board bound: model latency = rtl latency at quantum 1", "[sc]") {
  std::vector<FrameScene> frames;
  std::vector<PipelinePlan> plans;
  for (int f = 0; f < 3; ++f) {
    frames.push_back(layer_frame_scene(5, 67, 45, 16, f));
    plans.push_back(plan_pipeline(frames.back(), false));
  }
  ClusterConfig rtl, model;
  rtl.network.link_bytes_per_second = model.network.link_bytes_per_second = 1e12;
  rtl.board_is_rtl.assign(5, true);
  rtl.board.quantum_cycles = 1;
  const auto r = run_clusters_lockstep(frames, plans, {rtl, model}, false);
  const double clock_ms = rtl.board.clock_period.to_seconds() * 1e3;
  for (size_t f = 0; f < frames.size(); ++f) {
    INFO("frame " << f << ": rtl " << r[0].latency_ms[f] << " ms, model " << r[1].latency_ms[f]);
    CHECK(std::abs(r[0].latency_ms[f] - r[1].latency_ms[f]) <= (5 + 1) * clock_ms);
  }
}
