// Faults in the loop (README, "Faults"): damaged and lost packets are NACKed or time out
// and are resent, so every frame still equals golden; the faults are a pure function of
// the seed, so rtl and model see the same ones and count the same. One SystemC simulation
// per test case (ctest runs each case in its own process).
#include <catch2/catch.hpp>
#include <regex>

#include "cluster_run.h"
#include "golden_sbp.h"
#include "layer_scene.h"

using namespace sepia;

namespace {

struct Case {
  int nodes = 8, frames = 18, width = 160, height = 160;
  double ber = 0, drop = 0;
  uint64_t seed = 1;
};

PlannedFrames frames_of(const Case& c) {
  std::vector<FrameScene> scenes;
  for (int f = 0; f < c.frames; ++f) {
    scenes.push_back(layer_frame_scene(c.nodes, c.width, c.height, 16, f));
  }
  return plan_frames(std::move(scenes), false);
}

ClusterConfig config_of(const Case& c, bool rtl) {
  ClusterConfig cfg;
  cfg.network.record_answers = true;  // answers compared packet by packet
  cfg.network.faults.link_ber = c.ber;
  cfg.network.faults.drop = c.drop;
  cfg.network.faults.seed = c.seed;
  cfg.board_is_rtl.assign(static_cast<size_t>(c.nodes), rtl);
  return cfg;
}

// A 5-node cluster on a 67x45 image (odd sizes: edge tiles), `frames` frames.
Case small_case(int frames) {
  Case c;
  c.nodes = 5;
  c.frames = frames;
  c.width = 67;
  c.height = 45;
  return c;
}

// The pipeline order of small_case's frame f (its first board has no network input).
std::vector<int> small_plan_chain(int f) {
  const Case c = small_case(f + 1);
  return frames_of(c).plans.at(static_cast<size_t>(f)).chain;
}

// The frames of c run at model and at rtl side by side, both with `failures`.
std::vector<ClusterResult> model_and_rtl(const Case& c, const PlannedFrames& p,
                                         const std::vector<Failure>& failures = {}) {
  std::vector<ClusterConfig> cfgs = {config_of(c, false), config_of(c, true)};
  for (auto& cfg : cfgs) cfg.failures = failures;
  return run_clusters_lockstep(p.frames, p.plans, cfgs, false);
}

void check_pixels(const ClusterResult& r, const PlannedFrames& p) {
  REQUIRE(r.sbps.size() == p.golden.size());
  for (size_t f = 0; f < p.golden.size(); ++f) {
    INFO("frame " << f);
    CHECK(r.sbps[f].px == p.golden[f].px);
  }
}

// Every failed attempt was resent and none was given up: each damaged packet recovered.
void check_recovered(const ClusterResult& r) {
  CHECK(r.delivery.lost_tiles == 0);
  // A NACK lost on the way back is a CRC error the sender saw as a timeout: one resend.
  CHECK(r.delivery.retries == r.delivery.crc_errors - r.delivery.nacks_lost + r.delivery.timeouts);
  CHECK(r.delivery.attempts == r.delivery.packets + r.delivery.retries);
  // Every packet that arrived was answered: new ones, damaged ones and duplicates.
  CHECK(r.delivery.acks == r.delivery.packets + r.delivery.crc_errors + r.delivery.duplicates);
  CHECK(r.delivery.nacks == r.delivery.crc_errors);
  CHECK(r.delivery_faults.size() <= r.frame_status.size());
}

// The bound: at a link BER of 3e-5 a 16x16 tile's 1040-byte packet is damaged with
// probability 1 - (1 - 3e-5)^8320 = 0.22, so 8 resends all fail with 0.22^9 ~ 1e-6.
void ber_case(double ber) {
  Case c;
  c.ber = ber;
  c.drop = 1e-3;
  const PlannedFrames p = frames_of(c);
  const ClusterResult r = run_cluster(p.frames, p.plans, config_of(c, false), false);
  INFO("packets " << r.delivery.packets << ", crc errors " << r.delivery.crc_errors << ", timeouts "
                  << r.delivery.timeouts);
  CHECK(r.delivery.packets >= 10000);
  CHECK(r.delivery.crc_errors > 0);
  CHECK(r.delivery.timeouts > 0);
  check_recovered(r);
  check_pixels(r, p);
}

// The bound at rtl: the same >= 10^4 packets at both levels side by side, every frame
// golden, every damaged packet recovered, and rtl = model in every count and status.
void ber_case_rtl(double ber) {
  Case c;
  c.ber = ber;
  c.drop = 1e-3;
  const PlannedFrames p = frames_of(c);
  const auto rs = model_and_rtl(c, p);
  const ClusterResult &model = rs.at(0), &rtl = rs.at(1);
  INFO("packets " << rtl.delivery.packets << ", crc errors " << rtl.delivery.crc_errors
                  << ", timeouts " << rtl.delivery.timeouts);
  CHECK(rtl.delivery.packets >= 10000);
  CHECK(rtl.delivery.crc_errors > 0);
  CHECK(rtl.delivery.timeouts > 0);
  check_recovered(rtl);
  check_pixels(rtl, p);
  CHECK(model.delivery == rtl.delivery);
  for (int f = 0; f < c.frames; ++f) {
    INFO("frame " << f);
    CHECK(model.delivery_of(f) == rtl.delivery_of(f));
    CHECK(model.status(f) == rtl.status(f));
  }
  CHECK(rtl.rtl_rx_errors == rtl.rtl_damaged);
}

}  // namespace

TEST_CASE("faults: no faults, every packet acknowledged once, none resent", "[sc][faults]") {
  Case c;
  c.frames = 2;
  const PlannedFrames p = frames_of(c);
  const ClusterResult r = run_cluster(p.frames, p.plans, config_of(c, false), false);
  CHECK(r.delivery.packets == r.packets);
  CHECK(r.delivery.packets > 0);
  CHECK(r.delivery.acks == r.delivery.packets);
  CHECK(r.delivery.retries == 0);
  CHECK(r.delivery.crc_errors == 0);
  CHECK(r.delivery.timeouts == 0);
  check_pixels(r, p);
}

TEST_CASE("faults: no faults, the answers cost link time and no latency", "[sc][faults]") {
  Case c;
  c.frames = 3;
  const PlannedFrames p = frames_of(c);
  ClusterConfig with = config_of(c, false), without = with;
  without.network.acks = false;
  const auto rs = run_clusters_lockstep(p.frames, p.plans, {with, without}, false);
  CHECK(rs[0].latency_ms == rs[1].latency_ms);
  CHECK(rs[0].link_utilization_max > rs[1].link_utilization_max);
  // An answer is 16 bytes against a 16x16 tile's 1040: a link's busy time grows by at most
  // 16/1040 of the data it carries back the other way.
  CHECK(rs[0].link_utilization_max <= rs[1].link_utilization_max * (1 + 16.0 / 1040) + 1e-12);
  WARN("busiest link with answers " << rs[0].link_utilization_max << ", without "
                                    << rs[1].link_utilization_max);
}

TEST_CASE("faults: link BER 1e-6, drop 1e-3, >= 10^4 packets: every frame golden", "[sc][faults]") {
  ber_case(1e-6);
}

TEST_CASE("faults: link BER 1e-5, drop 1e-3, >= 10^4 packets: every frame golden", "[sc][faults]") {
  ber_case(1e-5);
}

TEST_CASE(
    "faults: link BER 3e-5 (the stated bound), drop 1e-3, >= 10^4 packets: every frame "
    "golden",
    "[sc][faults]") {
  ber_case(3e-5);
}

TEST_CASE(
    "faults: rtl: link BER 3e-5 (the stated bound), drop 1e-3, >= 10^4 packets: every frame "
    "golden, rtl = model",
    "[sc][faults][rtl_bound]") {
  ber_case_rtl(3e-5);
}

TEST_CASE("faults: rtl and model see the same faults and count the same, frame by frame",
          "[sc][faults]") {
  Case c = small_case(3);
  c.ber = 3e-5;
  c.drop = 5e-3;
  c.seed = 7;
  const PlannedFrames p = frames_of(c);
  const auto rs = model_and_rtl(c, p);
  const ClusterResult &model = rs.at(0), &rtl = rs.at(1);
  check_pixels(model, p);
  check_pixels(rtl, p);
  check_recovered(rtl);
  CHECK(rtl.delivery.crc_errors > 0);
  CHECK(model.delivery == rtl.delivery);
  for (int f = 0; f < c.frames; ++f) {
    INFO("frame " << f);
    CHECK(model.delivery_of(f) == rtl.delivery_of(f));
    CHECK(model.status(f) == rtl.status(f));
  }
  // The Verilated net_rx dropped (and counted in its CSRs) every damaged packet the links
  // brought an rtl board, as the golden check did.
  CHECK(rtl.rtl_damaged > 0);
  CHECK(rtl.rtl_rx_errors == rtl.rtl_damaged);
}

// Delivery in the RTL (rtl/sepia_net_rx.v): at rtl every board's answers are its net_rx's,
// read off the board top's answer port, and the sender of a damaged packet waits for that
// answer and acts on it (its time and its kind); at model golden decides them. Answers suffer faults too (lost with --drop, damaged with --link-ber), so
// some ACKs are lost, their packets resent, and the receivers drop the duplicates and ACK
// again. For the same seed both levels give the same answer to every packet, the same
// counts, and the CSRs count what golden counts.
TEST_CASE("faults: rtl's net_rx and golden give the same answer to every packet",
          "[sc][faults][ack]") {
  Case c = small_case(3);
  c.ber = 3e-5;
  c.drop = 2e-2;
  c.seed = 11;
  const PlannedFrames p = frames_of(c);
  const auto rs = model_and_rtl(c, p);
  const ClusterResult &model = rs.at(0), &rtl = rs.at(1);
  check_pixels(model, p);
  check_pixels(rtl, p);
  check_recovered(model);
  check_recovered(rtl);
  CHECK(rtl.answer_mismatches == 0);
  CHECK(rtl.answers_pending == 0);
  // Every damaged packet to an rtl board was answered by its RTL before the sender's
  // timeout, and the sender acted on that answer; the model's senders on golden's.
  CHECK(rtl.rtl_damaged > 0);
  CHECK(rtl.rtl_answers_acted_on == rtl.rtl_damaged);
  CHECK(rtl.rtl_answers_late == 0);
  CHECK(model.rtl_answers_acted_on == 0);
  // Some of them reached a board held sending or between frames, whose receiver still
  // answered in time (BoardRtl::serve_rx).
  CHECK(rtl.rtl_served_answers > 0);
  REQUIRE(model.answers.size() == rtl.answers.size());
  CHECK(model.answers == rtl.answers);
  CHECK(model.delivery == rtl.delivery);
  for (int f = 0; f < c.frames; ++f) {
    INFO("frame " << f);
    CHECK(model.delivery_of(f) == rtl.delivery_of(f));
    CHECK(model.status(f) == rtl.status(f));
  }
  // Each kind happened: NACKs, lost answers, duplicates.
  CHECK(rtl.delivery.nacks > 0);
  CHECK(rtl.delivery.acks_lost > 0);
  CHECK(rtl.delivery.duplicates > 0);
  // The CSRs of the rtl boards count golden's answers to the boards' packets.
  uint64_t acks = 0, nacks = 0;
  for (const auto& a : model.answers) {
    if (a.dst < c.nodes) ++(a.nack ? nacks : acks);
  }
  CHECK(nacks > 0);
  CHECK(rtl.rtl_answer_csrs.acks == acks);
  CHECK(rtl.rtl_answer_csrs.nacks == nacks);
  CHECK(rtl.rtl_answer_csrs.duplicates == rtl.rtl_duplicates_sent);
  CHECK(rtl.rtl_duplicates_sent > 0);
}

TEST_CASE("faults: the faults are the seed's: same seed, same counts, another seed, other counts",
          "[sc][faults]") {
  Case c;
  c.nodes = 5;
  c.frames = 3;
  c.ber = 3e-5;
  c.drop = 5e-3;
  const PlannedFrames p = frames_of(c);
  Case other = c;
  other.seed = 2;
  const auto rs = run_clusters_lockstep(
      p.frames, p.plans, {config_of(c, false), config_of(c, false), config_of(other, false)},
      false);
  CHECK(rs[0].delivery == rs[1].delivery);
  CHECK(rs[0].latency_ms == rs[1].latency_ms);
  CHECK_FALSE(rs[0].delivery == rs[2].delivery);
  for (const auto& r : rs) check_pixels(r, p);
}

namespace {

// Tile `id` of an SBP image.
std::vector<uint32_t> tile_of(const ImageRgba8& img, const TileGrid& g, int id) {
  std::vector<uint32_t> px;
  for (int y = g.y0(id); y < g.y0(id) + g.tile_height(id); ++y) {
    for (int x = g.x0(id); x < g.x0(id) + g.tile_width(id); ++x) px.push_back(img.at(x, y));
  }
  return px;
}

// A frame never lies: one whole is golden; a lost one's every tile is golden's or was
// never shown (transparent), and some tile is missing.
void check_never_lies(const ClusterResult& r, const PlannedFrames& p) {
  REQUIRE(r.sbps.size() == p.golden.size());
  REQUIRE(r.frame_status.size() == p.golden.size());
  for (size_t f = 0; f < p.golden.size(); ++f) {
    const int fi = static_cast<int>(f);
    INFO("frame " << f << ": " << r.status(fi) << " " << r.reason(fi));
    if (r.status(fi) != "lost") {
      CHECK(r.sbps[f].px == p.golden[f].px);
      continue;
    }
    CHECK_FALSE(r.reason(fi).empty());
    const TileGrid& g = p.frames[f].grid;
    int missing = 0;
    for (int id : active_tiles(p.frames[f])) {
      const auto got = tile_of(r.sbps[f], g, id);
      if (got == tile_of(p.golden[f], g, id)) continue;
      ++missing;
      CHECK(got == std::vector<uint32_t>(got.size(), 0));
    }
    CHECK(missing > 0);
  }
}

}  // namespace

// Frame abort: with no resends, a packet lost on the way is given up; its receiver is told,
// ends that frame's network stream (CTRL.net_end at rtl) and passes the news on, so the
// frame is lost at once with the hop's name, and the frames after it run as usual. Seeds
// (found by trying 1 to 40 at drop 2e-3 on small_case(6)): 4 gives up one tile, of frame 4
// alone; 10 also gives up packets that had arrived (only their ACKs were lost): no abort.
namespace {

std::vector<ClusterResult> abort_case(uint64_t seed) {
  Case c = small_case(6);
  c.drop = 2e-3;
  c.seed = seed;
  const PlannedFrames p = frames_of(c);
  std::vector<ClusterConfig> cfgs = {config_of(c, false), config_of(c, true)};
  for (auto& cfg : cfgs) cfg.board.max_retries = 0;
  const auto rs = run_clusters_lockstep(p.frames, p.plans, cfgs, false);
  const std::regex given_up("tile [0-9]+ given up between [0-9] and [0-9] after 0 retries");
  for (const ClusterResult& r : rs) {
    REQUIRE(r.frame_status.size() == 6);
    CHECK(r.delivery.lost_tiles > 0);
    int lost = 0, whole_after_lost = 0;
    for (int f = 0; f < 6; ++f) {
      INFO("frame " << f << ": " << r.status(f) << " " << r.reason(f));
      if (r.status(f) == "lost") {
        ++lost;
        CHECK(std::regex_match(r.reason(f), given_up));
        CHECK(r.delivery_of(f).lost_tiles > 0);
        // Not the watchdog's: the frame ended well before its deadline (4 periods).
        CHECK(r.latency_ms[static_cast<size_t>(f)] < 2 * 1000.0 / 30);
      } else {
        CHECK(r.reason(f).empty());
        if (lost > 0) ++whole_after_lost;
      }
    }
    CHECK(lost > 0);
    CHECK(whole_after_lost > 0);  // a later frame is not affected
    CHECK(r.frames_lost == lost);
    check_never_lies(r, p);
  }
  CHECK(rs[0].frame_status == rs[1].frame_status);
  for (int f = 0; f < 6; ++f) CHECK(rs[0].reason(f) == rs[1].reason(f));
  CHECK(rs[0].delivery_faults == rs[1].delivery_faults);
  CHECK(rs[0].delivery == rs[1].delivery);
  CHECK(rs[1].answer_mismatches == 0);
  CHECK(rs[1].answers_pending == 0);
  // Every rtl board top finished every frame, the aborted one too (CTRL.net_end).
  CHECK(rs[1].rtl_frames_done == 5 * 6);
  return rs;
}

}  // namespace

TEST_CASE("faults: a tile given up aborts its frame alone: lost with the reason, later ok",
          "[sc][faults]") {
  const auto rs = abort_case(4);
  for (const ClusterResult& r : rs) {
    for (int f = 0; f < 6; ++f) {
      INFO("frame " << f);
      CHECK(r.status(f) == (f == 4 ? "lost" : "ok"));
    }
    CHECK(r.delivery.lost_tiles == 1);
  }
}

TEST_CASE("faults: a packet given up that had arrived (its ACKs lost) aborts nothing",
          "[sc][faults]") {
  const auto rs = abort_case(10);
  for (const ClusterResult& r : rs) {
    int arrived_given_up = 0;  // frames with a give-up that are whole
    for (int f = 0; f < 6; ++f) {
      if (r.status(f) != "lost" && r.delivery_of(f).lost_tiles > 0) ++arrived_given_up;
    }
    CHECK(arrived_given_up > 0);
  }
}

namespace {

// Golden of frame f without the bricks of `dead`: their base planes gone, their nodes out of
// the pipeline (a degraded frame's truth).
std::vector<uint32_t> golden_without(const PlannedFrames& p, size_t f, const std::vector<int>& dead) {
  FrameScene s = p.frames[f];
  PipelinePlan plan = p.plans[f];
  for (int n : dead) {
    s.nodes[static_cast<size_t>(n)].img = ImageRgba8();
    plan.chain.erase(std::find(plan.chain.begin(), plan.chain.end(), n));
  }
  return golden_compose_sbp(s, plan).px;
}

// A board stuck from frame 1 of 6 (--stall): the cluster manager declares it dead, so frame
// 1 (and the frames already under way with it, at most `lost_max` in all) is lost with the
// reason, and every later frame is degraded, naming its brick, bit-exact with golden without
// it; rtl and model agree on every status, reason and count. Returns the first degraded.
// `handoff`: the host drivers watch their boards' DMA handoff (HostTiming::handoff_timeout);
// off, the watchdog alone finds a board at the head.
int stalled_case(int board, int watchdog, int lost_max, const std::string& reason1,
                 int tiles = 0, bool handoff = true) {
  const Case c = small_case(6);
  const PlannedFrames p = frames_of(c);
  std::vector<ClusterConfig> cfgs = {config_of(c, false), config_of(c, true)};
  for (auto& cfg : cfgs) {
    if (!handoff) cfg.host.handoff_timeout = sc_core::SC_ZERO_TIME;
    Failure stall{Failure::kBoardStall, board, 1};
    stall.tiles = tiles;
    cfg.failures = {stall};
    cfg.watchdog_periods = watchdog;
  }
  const auto rs = run_clusters_lockstep(p.frames, p.plans, cfgs, false);
  int first_degraded = -1;
  for (const ClusterResult& r : rs) {
    REQUIRE(r.frame_status.size() == 6);
    CHECK(r.status(0) == "ok");
    CHECK(r.sbps[0].px == p.golden[0].px);
    INFO("frame 1: " << r.reason(1));
    CHECK(r.status(1) == "lost");
    CHECK(r.reason(1).find(reason1) != std::string::npos);
    int f = 2;
    for (; f < 6 && r.status(f) == "lost"; ++f) {
      INFO("frame " << f << ": " << r.reason(f));
      CHECK(r.reason(f) == "board " + std::to_string(board) +
                               " stopped answering: declared dead, its tiles will not come");
      // Aborted at once, not by the watchdog.
      CHECK(r.latency_ms[static_cast<size_t>(f)] < 1000.0 / 30);
    }
    CHECK(f - 1 <= lost_max);
    CHECK(f < 6);  // some frame after it is shown
    for (; f < 6; ++f) {
      INFO("frame " << f);
      CHECK(r.status(f) == "degraded");
      CHECK(r.missing_bricks(f) == std::vector<int>{board});
      CHECK(r.sbps[static_cast<size_t>(f)].px ==
            golden_without(p, static_cast<size_t>(f), {board}));
    }
    CHECK(r.frames_ok + r.frames_lost + r.frames_degraded == 6);
    first_degraded = 6 - r.frames_degraded;
  }
  CHECK(rs[0].frame_status == rs[1].frame_status);
  for (int f = 0; f < 6; ++f) CHECK(rs[0].reason(f) == rs[1].reason(f));
  CHECK(rs[0].delivery_faults == rs[1].delivery_faults);
  CHECK(rs[0].delivery == rs[1].delivery);
  CHECK(rs[1].answer_mismatches == 0);
  return first_degraded;
}

}  // namespace

// Its upstream sender's packets go unanswered on both fabrics until it gives them up
// (--max-retries 8: about 1 ms): the board is declared dead then, during frame 1, which is
// aborted at the board's next hop; frame 2 on, not yet handed out, is remapped.
TEST_CASE("faults: a stalled board with a sender is declared dead: frame lost, later degraded",
          "[sc][faults]") {
  const int board = small_plan_chain(1).at(2);
  CHECK(stalled_case(board, 4, 1, "board " + std::to_string(board) + " stopped answering") == 2);
}

// At the pipeline's head nobody sends to it. With its host's driver not watching the DMA
// handoff, the watchdog ends frame 1 (one period, -w 1), and the manager declares dead the
// board that never began it. Frame 2, handed out at the same tick, may already hold it
// (then it is aborted, lost at once).
TEST_CASE("faults: a stalled board at the head is declared dead by the watchdog, later degraded",
          "[sc][faults]") {
  const int board = small_plan_chain(1).at(0);
  const int first = stalled_case(board, 1, 2, "watchdog: ", 0, false);
  CHECK(first >= 2);
  CHECK(first <= 3);
}

// Its host DMAs it frame 1's tiles and the board, between frames, takes none: the driver's
// DMA timeout (1 ms) reports it, and the manager declares it dead during frame 1, long
// before the watchdog (4 periods): frame 1 lost at once, frame 2 on remapped, degraded.
TEST_CASE("faults: a stalled board at the head is declared dead by its host's driver, later "
          "degraded",
          "[sc][faults]") {
  const int board = small_plan_chain(1).at(0);
  CHECK(stalled_case(board, 4, 1, "board " + std::to_string(board) + " stopped answering") == 2);
}

// In mid-frame (--stall board:N@1.3): it sends 3 packets of frame 1 and hangs; its receiver
// still answers frame 1's packets, so it is found out in frame 2, when its sender's packets go
// unanswered: frames 1 and 2 are aborted (the tiles it did send are not marked), 3 on degraded.
TEST_CASE("faults: a board stalled in mid-frame is declared dead: two frames lost, then degraded",
          "[sc][faults]") {
  const int board = small_plan_chain(1).at(2);
  const std::string dead = "board " + std::to_string(board) + " stopped answering";
  CHECK(stalled_case(board, 4, 2, dead, 3) == 3);
}

TEST_CASE("faults: a dead board: later frames remapped around it, degraded naming its brick",
          "[sc][faults]") {
  const Case c = small_case(4);
  const PlannedFrames p = frames_of(c);
  const auto rs = model_and_rtl(c, p, {Failure{Failure::kBoardFail, 3, 2}});
  for (const ClusterResult& r : rs) {
    REQUIRE(r.frame_status.size() == 4);
    REQUIRE(r.sbps.size() == 4);
    for (size_t f = 0; f < 4; ++f) {
      INFO("frame " << f);
      const int fi = static_cast<int>(f);
      if (f < 2) {
        CHECK(r.status(fi) == "ok");
        CHECK(r.missing_bricks(fi).empty());
        CHECK(r.sbps[f].px == p.golden[f].px);
        continue;
      }
      CHECK(r.status(fi) == "degraded");
      CHECK(r.missing_bricks(fi) == std::vector<int>{3});
      // Golden without brick 3: its base plane gone, its node out of the pipeline.
      FrameScene s = p.frames[f];
      s.nodes[3].img = ImageRgba8();
      PipelinePlan plan = p.plans[f];
      plan.chain.erase(std::find(plan.chain.begin(), plan.chain.end(), 3));
      CHECK(r.sbps[f].px == golden_compose_sbp(s, plan).px);
      CHECK(r.sbps[f].px != p.golden[f].px);  // the brick is missing indeed
    }
    CHECK(r.frames_degraded == 2);
  }
  CHECK(rs[0].frame_status == rs[1].frame_status);
}

TEST_CASE("faults: at a BER past the bound, every frame is golden or marked lost", "[sc][faults]") {
  Case c = small_case(6);
  c.ber = 1.5e-4;  // a packet damaged with probability 0.71: some give up after 8 resends
  c.seed = 3;
  const PlannedFrames p = frames_of(c);
  const auto rs = model_and_rtl(c, p);
  for (const ClusterResult& r : rs) {
    CHECK(r.delivery.lost_tiles > 0);
    CHECK(r.frames_lost > 0);
    check_never_lies(r, p);
  }
  CHECK(rs[0].frame_status == rs[1].frame_status);
  CHECK(rs[0].delivery_faults == rs[1].delivery_faults);
  CHECK(rs[1].answer_mismatches == 0);
  CHECK(rs[1].answers_pending == 0);
}

namespace {

// A part of fabric X dies at frame 1: the frame-1 packets on paths through it time out and
// fail over to Y (frame 1 recovered); from frame 2 on every path is on Y already: ok.
void failover_case(const Failure& dead, bool with_rtl) {
  Case c;
  c.frames = 4;
  c.width = 96;
  c.height = 80;
  const PlannedFrames p = frames_of(c);
  std::vector<ClusterConfig> cfgs = {config_of(c, false)};
  if (with_rtl) cfgs.push_back(config_of(c, true));
  for (auto& cfg : cfgs) cfg.failures = {dead};
  const auto rs = run_clusters_lockstep(p.frames, p.plans, cfgs, false);
  for (const ClusterResult& r : rs) {
    check_pixels(r, p);
    REQUIRE(r.frame_status.size() == 4);
    CHECK(r.status(0) == "ok");
    CHECK(r.status(1) == "recovered");
    CHECK(r.delivery_of(1).failovers > 0);
    CHECK(r.delivery_of(1).failovers == r.delivery_of(1).timeouts);
    CHECK(r.status(2) == "ok");  // the stated bound: ok again one frame later
    CHECK(r.status(3) == "ok");
    CHECK(r.delivery.lost_tiles == 0);
  }
  if (with_rtl) {
    CHECK(rs[0].frame_status == rs[1].frame_status);
    CHECK(rs[0].delivery_faults == rs[1].delivery_faults);
  }
}

}  // namespace

TEST_CASE("faults: a dead leaf switch on X: failover to Y, ok again a frame later",
          "[sc][faults]") {
  Failure f;
  f.kind = Failure::kSwitch;
  f.level = 0;
  f.index = 0;  // the leaf of endpoints 0..5
  f.frame = 1;
  failover_case(f, true);
}

TEST_CASE("faults: fabric X dies: every path fails over to Y, ok again a frame later",
          "[sc][faults]") {
  Failure f;
  f.kind = Failure::kFabric;
  f.frame = 1;
  failover_case(f, false);
}

TEST_CASE("faults: a dead endpoint link on X: its paths fail over, ok again a frame later",
          "[sc][faults]") {
  Failure f;
  f.kind = Failure::kLink;
  f.index = 4;
  f.frame = 1;
  failover_case(f, false);
}

TEST_CASE("faults: --fail and --stall specs parse, and bad ones are named", "[faults]") {
  Failure f;
  std::string err;
  REQUIRE(parse_failure("switch:Y.L1.0@3", Failure::kBoardFail, &f, &err));
  CHECK(f.kind == Failure::kSwitch);
  CHECK(f.fabric == 1);
  CHECK(f.level == 1);
  CHECK(f.index == 0);
  CHECK(f.frame == 3);
  REQUIRE(parse_failure("link:7@2", Failure::kBoardFail, &f, &err));
  CHECK(f.kind == Failure::kLink);
  CHECK(f.fabric == 0);
  CHECK(f.index == 7);
  REQUIRE(parse_failure("board:2@5", Failure::kBoardStall, &f, &err));
  CHECK(f.kind == Failure::kBoardStall);
  CHECK(f.tiles == 0);
  REQUIRE(parse_failure("board:2@5.7", Failure::kBoardStall, &f, &err));
  CHECK((f.index == 2 && f.frame == 5 && f.tiles == 7));
  CHECK_FALSE(parse_failure("board:2@5.7", Failure::kBoardFail, &f, &err));  // a stall's alone
  CHECK_FALSE(parse_failure("board:2@5.", Failure::kBoardStall, &f, &err));
  CHECK_FALSE(parse_failure("fabric:X@1", Failure::kBoardStall, &f, &err));
  CHECK(err.find("--stall fabric:X@1") != std::string::npos);
  CHECK_FALSE(parse_failure("board:2", Failure::kBoardFail, &f, &err));
  CHECK(err.find("--fail board:2") != std::string::npos);
}

// Frame abort at a board still holding local tiles: the given-up packet was the last of its
// network stream, so a local tile of a later id waits in the aligner for that stream to
// end (CTRL.net_end), then goes on; the frame is lost alone. Seed 45 (found by trying 1 to
// 300 at drop 1e-3, --max-retries 0, on small_case(8)): frame 7's abort reaches board 4
// with 1 of its 9 local tiles still to go through; frames 8 and 9 run as usual.
TEST_CASE("faults: rtl frame abort while local tiles are pending: that frame lost alone",
          "[sc][faults]") {
  Case c = small_case(10);
  c.drop = 1e-3;
  c.seed = 45;
  const PlannedFrames p = frames_of(c);
  std::vector<ClusterConfig> cfgs = {config_of(c, false), config_of(c, true)};
  for (auto& cfg : cfgs) cfg.board.max_retries = 0;
  const auto rs = run_clusters_lockstep(p.frames, p.plans, cfgs, false);
  const ClusterResult &model = rs.at(0), &rtl = rs.at(1);
  CHECK(rtl.rtl_net_end_local_pending == 1);
  for (const ClusterResult* r : {&model, &rtl}) {
    REQUIRE(r->frame_status.size() == 10);
    for (int f = 0; f < 10; ++f) {
      INFO("frame " << f << ": " << r->reason(f));
      CHECK(r->status(f) == (f == 7 ? "lost" : "ok"));
    }
    CHECK(r->reason(7).find(" given up between ") != std::string::npos);
    check_never_lies(*r, p);
  }
  CHECK(model.frame_status == rtl.frame_status);
  CHECK(model.reason(7) == rtl.reason(7));
  CHECK(model.delivery == rtl.delivery);
  CHECK(rtl.answer_mismatches == 0);
  CHECK(rtl.rtl_frames_done == 5 * 10);  // every board top finished every frame, 7 too
}
