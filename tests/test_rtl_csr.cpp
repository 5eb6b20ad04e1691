// The control and status registers (rtl/sepia_csr.v) alone, by the map's C++ names
// (drivers/board_driver.h csr::, held to rtl/sepia_defs.vh by test_rtl_contract): reset
// values, every configuration register written and read back (its fields, zeros
// elsewhere) and driving its output, CTRL's pulses, STATUS, and each status counter
// counting its own event at its own address, the four receiver errors in rx drops, the
// frame-done rising edge once, CTRL.clear zeroing them all.
#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <vector>

#include "Vsepia_csr.h"
#include "board_driver.h"

using namespace sepia;

namespace {

struct Csr {
  VerilatedContext ctx;
  Vsepia_csr m{&ctx};
  Csr() {
    m.rst_ni = 0;
    m.csr_we_i = 0;
    clock();
    clock();
    m.rst_ni = 1;
  }
  void clock() {
    m.clk_i = 0;
    m.eval();
    m.clk_i = 1;
    m.eval();
  }
  void write(unsigned addr, uint32_t v) {
    m.csr_addr_i = static_cast<uint8_t>(addr);
    m.csr_wdata_i = v;
    m.csr_we_i = 1;
    clock();
    m.csr_we_i = 0;
  }
  uint32_t read(unsigned addr) {
    m.csr_addr_i = static_cast<uint8_t>(addr);
    m.eval();
    return m.csr_rdata_o;
  }
};

// Each event input, and the counter it feeds.
struct Event {
  const char* name;
  uint8_t& (*input)(Vsepia_csr&);  // the model's port (Verilator's ports are references)
  unsigned counter;
};
#define PORT(p) [](Vsepia_csr& m) -> uint8_t& { return m.p; }
const Event kEvents[] = {
    {"net in", PORT(ev_net_in_i), csr::kNetIn},
    {"tile out", PORT(ev_tile_out_i), csr::kTilesOut},
    {"crc", PORT(ev_crc_i), csr::kCrcErrors},
    {"header", PORT(ev_header_i), csr::kHeaderErrors},
    {"length", PORT(ev_length_i), csr::kLengthErrors},
    {"overflow", PORT(ev_overflow_i), csr::kOverflows},
    {"stale", PORT(ev_stale_i), csr::kStale},
    {"net bad", PORT(ev_net_bad_i), csr::kNetBad},
    {"local bad", PORT(ev_local_bad_i), csr::kLocalBad},
    {"blend", PORT(ev_blend_i), csr::kBlended},
    {"pass net", PORT(ev_pass_net_i), csr::kPassNet},
    {"pass local", PORT(ev_pass_local_i), csr::kPassLocal},
    {"tx stall", PORT(ev_tx_stall_i), csr::kTxStallCycles},
    {"credit wait", PORT(ev_credit_wait_i), csr::kCreditWaitCycles},
    {"ack", PORT(ev_ack_i), csr::kAcksSent},
    {"nack", PORT(ev_nack_i), csr::kNacksSent},
    {"duplicate", PORT(ev_dup_i), csr::kDuplicates},
};
#undef PORT

std::vector<uint32_t> counters(Csr& c) {
  std::vector<uint32_t> v;
  for (unsigned a = csr::kNetIn; a < csr::kNetIn + csr::kCounters; ++a) v.push_back(c.read(a));
  return v;
}

}  // namespace

TEST_CASE("csr: reset values, read back, configuration outputs", "[rtl][csr]") {
  Csr c;
  CHECK(c.read(csr::kOp) == 3u);  // over
  CHECK(c.m.cfg_op_o == 3u);
  for (unsigned a : {csr::kCtrl, csr::kNode, csr::kFrame, csr::kTileWords, csr::kTileIds,
                     csr::kTileCount, csr::kStatus})
    CHECK(c.read(a) == 0u);
  for (uint32_t v : counters(c)) CHECK(v == 0u);

  std::mt19937_64 rng(1);
  for (int round = 0; round < 200; ++round) {
    const uint32_t op = static_cast<uint32_t>(rng()), node = static_cast<uint32_t>(rng()),
                   frame = static_cast<uint32_t>(rng()), words = static_cast<uint32_t>(rng()),
                   ids = static_cast<uint32_t>(rng()), count = static_cast<uint32_t>(rng());
    c.write(csr::kOp, op);
    c.write(csr::kNode, node);
    c.write(csr::kFrame, frame);
    c.write(csr::kTileWords, words);
    c.write(csr::kTileIds, ids);
    c.write(csr::kTileCount, count);
    // fields only: op [4:0] and local front [8]; node [15:0]; words, ids [15:0]
    CHECK(c.read(csr::kOp) == (op & (0x1fu | csr::kOpLocalFront)));
    CHECK(c.read(csr::kNode) == (node & 0xffffu));
    CHECK(c.read(csr::kFrame) == frame);
    CHECK(c.read(csr::kTileWords) == (words & 0xffffu));
    CHECK(c.read(csr::kTileIds) == (ids & 0xffffu));
    CHECK(c.read(csr::kTileCount) == count);
    CHECK(c.m.cfg_op_o == (op & 0x1fu));
    CHECK(c.m.cfg_local_front_o == ((op & csr::kOpLocalFront) != 0));
    CHECK(c.m.cfg_node_id_o == (node & 0xffu));
    CHECK(c.m.cfg_next_hop_o == ((node >> csr::kNodeNextHopShift) & 0xffu));
    CHECK(c.m.cfg_frame_o == frame);
    CHECK(c.m.cfg_tile_words_o == (words & 0xffffu));
    CHECK(c.m.cfg_tile_ids_o == (ids & 0xffffu));
    CHECK(c.m.cfg_net_tiles_o == (count & 0xffffu));
    CHECK(c.m.cfg_local_tiles_o == (count >> csr::kTileCountLocalShift));
    // read-only and unmapped words ignore writes and read 0
    const unsigned a = csr::kNetIn + csr::kCounters + static_cast<unsigned>(rng() % 200);
    c.write(a, static_cast<uint32_t>(rng()));
    CHECK(c.read(a) == 0u);
    CHECK(c.read(csr::kCtrl) == 0u);
  }
}

TEST_CASE("csr: CTRL pulses and STATUS", "[rtl][csr]") {
  Csr c;
  for (uint32_t v = 0; v < 8; ++v) {
    c.m.csr_addr_i = csr::kCtrl;
    c.m.csr_wdata_i = v;
    c.m.csr_we_i = 1;
    c.m.clk_i = 0;
    c.m.eval();
    CHECK(c.m.start_o == ((v & csr::kCtrlStart) != 0));
    CHECK(c.m.net_end_o == ((v & csr::kCtrlNetEnd) != 0));
    c.m.csr_addr_i = csr::kFrame;  // a write elsewhere pulses nothing
    c.m.eval();
    CHECK(c.m.start_o == 0);
    CHECK(c.m.net_end_o == 0);
    c.m.csr_we_i = 0;
  }
  for (unsigned credits = 0; credits < 16; ++credits)
    for (unsigned active = 0; active < 2; ++active)
      for (unsigned done = 0; done < 2; ++done) {
        c.m.tx_credits_i = static_cast<uint8_t>(credits);
        c.m.frame_active_i = static_cast<uint8_t>(active);
        c.m.frame_done_i = static_cast<uint8_t>(done);
        CHECK(c.read(csr::kStatus) ==
              ((active ? csr::kStatusActive : 0u) | (done ? csr::kStatusDone : 0u) |
               (credits << csr::kStatusCreditsShift)));
      }
}

TEST_CASE("csr: each counter counts its event at its address, clear zeroes them", "[rtl][csr]") {
  Csr c;
  std::mt19937_64 rng(2);
  for (const Event& e : kEvents) {
    INFO("event " << e.name);
    const auto before = counters(c);
    const unsigned n = 1 + static_cast<unsigned>(rng() % 40),
                   gaps = static_cast<unsigned>(rng() % 10);
    for (unsigned k = 0; k < n; ++k) {
      e.input(c.m) = 1;
      c.clock();
      e.input(c.m) = 0;
    }
    for (unsigned k = 0; k < gaps; ++k) c.clock();
    const auto after = counters(c);
    const bool rx_error = e.counter == csr::kCrcErrors || e.counter == csr::kHeaderErrors ||
                          e.counter == csr::kLengthErrors || e.counter == csr::kOverflows;
    for (unsigned i = 0; i < csr::kCounters; ++i) {
      const unsigned a = csr::kNetIn + i;
      INFO("counter at " << a);
      uint32_t want = before[i];
      if (a == e.counter || (a == csr::kRxDrops && rx_error)) want += n;
      if (a == csr::kCycles) want += n + gaps;
      CHECK(after[i] == want);
    }
  }
  // Two receiver errors in one cycle are one drop.
  const uint32_t drops = c.read(csr::kRxDrops), crc = c.read(csr::kCrcErrors);
  c.m.ev_crc_i = c.m.ev_header_i = 1;
  c.clock();
  c.m.ev_crc_i = c.m.ev_header_i = 0;
  CHECK(c.read(csr::kRxDrops) == drops + 1);
  CHECK(c.read(csr::kCrcErrors) == crc + 1);
  // frame done counts its rising edges, not the cycles it is high.
  const uint32_t frames = c.read(csr::kFramesDone);
  c.m.frame_done_i = 1;
  for (int k = 0; k < 5; ++k) c.clock();
  c.m.frame_done_i = 0;
  c.clock();
  c.m.frame_done_i = 1;
  c.clock();
  c.m.frame_done_i = 0;
  CHECK(c.read(csr::kFramesDone) == frames + 2);
  // clear: every counter 0 the next cycle, the configuration kept
  c.write(csr::kFrame, 77);
  c.write(csr::kCtrl, csr::kCtrlClear);
  for (uint32_t v : counters(c)) CHECK(v == 0u);
  CHECK(c.read(csr::kFrame) == 77u);
  c.clock();
  CHECK(c.read(csr::kCycles) == 1u);
}
