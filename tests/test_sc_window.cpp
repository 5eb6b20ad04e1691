// The network's conservative windows (window_sync.h) in one process: a cluster whose sends
// are booked window by window, in the canonical order, through LocalExchange (the same code
// an mpirun rank runs, less MPI) gives what the cluster booking each send as it is made
// gives, bit for bit and cycle for cycle, clean and faulted, model and rtl, chain and
// switched. The two run side by side in one SystemC simulation. Across 2 MPI ranks:
// tests/check_mpi_ranks.py (cli.mpi_*).
#include <catch2/catch.hpp>

#include "cluster_run.h"
#include "layer_scene.h"
#include "sc_small_orbit.h"

using namespace sepia;

namespace {

void require_same(const ClusterResult& a, const ClusterResult& w) {
  REQUIRE(w.sbps.size() == a.sbps.size());
  for (size_t f = 0; f < a.sbps.size(); ++f) REQUIRE(w.sbps[f].px == a.sbps[f].px);
  REQUIRE(w.latency_ms == a.latency_ms);
  CHECK(w.board_cycles == a.board_cycles);
  CHECK(w.board_busy_cycles == a.board_busy_cycles);
  CHECK(w.board_busy_cycles_max == a.board_busy_cycles_max);
  CHECK(w.board_gated_cycles == a.board_gated_cycles);
  CHECK(w.packets == a.packets);
  CHECK(w.contention_waits == a.contention_waits);
  CHECK(w.simulated_fps == a.simulated_fps);
  CHECK(w.delivery.attempts == a.delivery.attempts);
  CHECK(w.delivery.retries == a.delivery.retries);
  CHECK(w.delivery.crc_errors == a.delivery.crc_errors);
  CHECK(w.delivery.timeouts == a.delivery.timeouts);
  CHECK(w.delivery.failovers == a.delivery.failovers);
  CHECK(w.delivery.duplicates == a.delivery.duplicates);
  CHECK(w.delivery.lost_tiles == a.delivery.lost_tiles);
  CHECK(w.rtl_rx_errors == a.rtl_rx_errors);
  CHECK(w.rtl_answer_csrs.nacks == a.rtl_answer_csrs.nacks);
  CHECK(w.answer_mismatches == a.answer_mismatches);
  CHECK(w.answers == a.answers);
  CHECK(w.frame_status == a.frame_status);
  CHECK(a.sync_windows == 0);
  CHECK(w.sync_windows > 0);  // it did go window by window
}

// The frames run unwindowed and windowed side by side.
std::vector<ClusterResult> both(const PlannedFrames& p, ClusterConfig cfg) {
  ClusterConfig as_sent = cfg;
  as_sent.windowed = false;
  cfg.windowed = true;
  return run_clusters_lockstep(p.frames, p.plans, {as_sent, cfg}, false);
}

ClusterConfig config(int nodes, bool rtl, bool switched) {
  ClusterConfig cfg;
  cfg.network.switched = switched;
  cfg.network.record_answers = true;
  cfg.board_is_rtl.assign(static_cast<size_t>(nodes), rtl);
  return cfg;
}

}  // namespace

TEST_CASE("window: one rank windowed equals unwindowed, model switched, 5 bricks", "[window]") {
  const PlannedFrames p = small_orbit(5, true);
  const auto r = both(p, config(5, false, true));
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed, rtl chain, 5 slabs", "[window]") {
  const PlannedFrames p = small_orbit(5, false);
  const auto r = both(p, config(5, true, false));
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed, rtl switched, 7 bricks", "[window]") {
  const PlannedFrames p = small_orbit(7, true);
  const auto r = both(p, config(7, true, true));
  require_same(r[0], r[1]);
}

// Lost and damaged packets, their answers, resends and failovers: the faults drawn in the
// windows' order are the ones drawn as the sends are made.
void faulted(bool rtl) {
  std::vector<FrameScene> scenes;
  for (int f = 0; f < 6; ++f) scenes.push_back(layer_frame_scene(5, 67, 45, 16, f));
  const PlannedFrames p = plan_frames(std::move(scenes), false);
  ClusterConfig cfg = config(5, rtl, true);
  cfg.network.faults.link_ber = 2e-5;
  cfg.network.faults.drop = 0.05;
  cfg.network.faults.seed = 7;
  const auto r = both(p, cfg);
  REQUIRE(r[0].delivery.retries > 0);  // the faults did strike
  REQUIRE(r[0].delivery.crc_errors > 0);
  require_same(r[0], r[1]);
}

TEST_CASE("window: one rank windowed equals unwindowed with faults, model", "[window]") {
  faulted(false);
}

TEST_CASE("window: one rank windowed equals unwindowed with faults, rtl", "[window]") {
  faulted(true);
}

namespace {

// Two senders whose packets meet on the display's link at the same instant, the higher
// endpoint's thread registered (and so, in this kernel, run) first.
struct SameTimeSenders : sc_core::sc_module {
  sc_core::sc_port<network_if> net;
  std::vector<std::pair<int, sc_core::sc_time>> left;  // (sender, when its packet had left)
  SC_HAS_PROCESS(SameTimeSenders);
  explicit SameTimeSenders(sc_core::sc_module_name n) : sc_module(n) {
    SC_THREAD(high);
    SC_THREAD(low);
  }
  void send(int src) {
    auto t = std::make_shared<Tile>();
    t->tile_id = src;
    t->px.assign(64, 0);
    t->src = src;
    t->seq = 0;
    net->transfer(src, 4, t, 0);
    left.emplace_back(src, sc_core::sc_time_stamp());
  }
  void high() { send(3); }
  void low() { send(1); }
};

}  // namespace

TEST_CASE("window: same-time sends are booked in sender order on every rank", "[window]") {
  NetworkConfig cfg;
  cfg.faults = FaultConfig{};
  Network net("net", 4, cfg);  // endpoints 0-3 and the display, 4: one crossbar
  LocalExchange one_rank;
  WindowSync window("window", net, 4, one_rank);
  SameTimeSenders s("senders");
  s.net(net);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  // Both reach the display's link at 0; the canonical order gives it to sender 1 first,
  // whichever thread the kernel ran first (an order another rank's kernel need not share).
  REQUIRE(s.left.size() == 2);
  CHECK(s.left[0].first == 1);
  CHECK(s.left[1].first == 3);
  CHECK(s.left[0].second < s.left[1].second);
  CHECK(net.contention_waits() == 1);
  CHECK(window.windows() > 0);
}

TEST_CASE("window: the lookahead is the serialisation of the frames' smallest active tile",
          "[window]") {
  const PlannedFrames p = small_orbit(5, true);
  const auto r = both(p, config(5, false, true));
  require_same(r[0], r[1]);
  size_t fewest = 0;
  for (const FrameScene& s : p.frames) {
    for (int t : active_tiles(s)) {
      const size_t n = static_cast<size_t>(s.grid.tile_width(t)) * s.grid.tile_height(t);
      if (fewest == 0 || n < fewest) fewest = n;
    }
  }
  REQUIRE(fewest > 1);
  // A header of 3 words, a word a pixel and the CRC, 4 bytes a word, at 125 MB/s.
  const double bytes = 4.0 * (3 + fewest + 1);
  CHECK(r[1].lookahead == sc_core::sc_time(bytes / 125e6, sc_core::SC_SEC));
}

namespace {

// One packet of `pixels` pixels, sent at 0 to the display over a network windowed for
// tiles of at least `min_pixels`: the window guard must let it through when the bound
// holds (min_pixels <= pixels) and stop the run when the window is longer than the packet.
void one_packet(int pixels, int min_pixels) {
  struct Sender : sc_core::sc_module {
    sc_core::sc_port<network_if> net;
    int pixels;
    sc_core::sc_time left;
    SC_HAS_PROCESS(Sender);
    Sender(sc_core::sc_module_name n, int p) : sc_module(n), pixels(p) { SC_THREAD(run); }
    void run() {
      auto t = std::make_shared<Tile>();
      t->bits = 8;
      t->px.assign(static_cast<size_t>(pixels), 0);
      net->transfer(0, 2, t, 0);
      left = sc_core::sc_time_stamp();
    }
  };
  NetworkConfig cfg;
  cfg.faults = FaultConfig{};
  Network net("net", 2, cfg);
  LocalExchange one_rank;
  WindowSync window("window", net, 2, one_rank, min_pixels);
  Sender s("sender", pixels);
  s.net(net);
  sc_core::sc_start(sc_core::sc_time(1, sc_core::SC_MS));
  // It left after its serialisation: the window's end at the earliest.
  CHECK(s.left >= window.lookahead());
  CHECK(window.lookahead() == net.lookahead(min_pixels));
}

}  // namespace

TEST_CASE("window: a lookahead of the smallest tile's packet holds for that packet", "[window]") {
  one_packet(39, 39);
}

TEST_CASE("window: a lookahead one pixel longer than the smallest packet stops the run",
          "[window]") {
  // The guard's message says the lookahead is too long (rather than a different result).
  REQUIRE_THROWS_WITH(one_packet(39, 40), Catch::Contains("the lookahead is too long"));
}
