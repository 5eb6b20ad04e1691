// The host node alone, against a recording target in place of a board: per frame, from its
// tick, the configuration's writes (the tile table, then the CSRs, CTRL.start last) take
// csr_write and all precede the frame's DMA; rendering takes samples / rate; each local
// tile is a DMA write to its port address annotated with a burst's set-up plus 4 bytes a
// pixel at the PCI rate; a board's error response stops the run. One SystemC simulation
// per test case.
#include <catch2/catch.hpp>

#include "board_regs.h"
#include "frame_scene.h"
#include "host_node.h"

// clang-format off: after <systemc> and <tlm>
#include <tlm_utils/simple_target_socket.h>
// clang-format on

using namespace sepia;

namespace {

// Answers every write OK (or `fail_at` with an error) without syncing, and records when
// each write takes effect: the call's time plus its annotated delay.
struct Recorder : sc_core::sc_module {
  tlm_utils::simple_target_socket<Recorder> socket;
  struct Write {
    uint64_t addr;
    size_t bytes;
    sc_core::sc_time at;
  };
  std::vector<Write> writes;
  uint64_t fail_at = ~uint64_t{0};
  explicit Recorder(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_b_transport(this, &Recorder::b_transport);
  }
  void b_transport(tlm::tlm_generic_payload& p, sc_core::sc_time& delay) {
    writes.push_back({p.get_address(), p.get_data_length(), sc_core::sc_time_stamp() + delay});
    p.set_response_status(p.get_address() == fail_at ? tlm::TLM_ADDRESS_ERROR_RESPONSE
                                                     : tlm::TLM_OK_RESPONSE);
  }
};

// Frames for node 2 of 3 (nodes 0 and 1 see nothing, so node 2 is the last stage and sends
// to the display, 3): a 37x16 SBP of three tiles (256, 256 and 80 pixels); node 2's base
// plane spans x in [x0, 37).
struct Frames final : FrameSource {
  std::vector<ClusterFramePtr> list;
  int frame_count() const override { return static_cast<int>(list.size()); }
  int node_count() const override { return 3; }
  ClusterFramePtr frame(int f) override { return list.at(static_cast<size_t>(f)); }
  void add(int x0, uint64_t samples) {
    FrameScene s;
    s.frame = static_cast<int>(list.size());
    s.grid = TileGrid{37, 16, 16};
    s.nodes.resize(3);
    s.nodes[2].x0 = x0;
    s.nodes[2].img = ImageRgba8(37 - x0, 16, 0x80402010);
    s.nodes[2].samples = samples;
    s.order = {0, 1, 2};
    list.push_back(make_cluster_frame(s, plan_pipeline(s, false)));
  }
};

}  // namespace

TEST_CASE("host node: CSR writes precede the DMA and each is timed as the PCI bus", "[sc][host]") {
  const HostTiming timing;
  Frames frames;
  frames.add(0, 500000);  // tiles 0, 1 and 2; 1 ms of rendering
  frames.add(32, 0);      // tile 2 alone
  const auto config0 = regs::frame_writes(*host_frame(*frames.list[0], 2, 3).config);
  const auto config1 = regs::frame_writes(*host_frame(*frames.list[1], 2, 3).config);
  HostNode host("host", 2, timing);
  Recorder board("board");
  host.board.bind(board.socket);
  host.frames(frames);
  sc_core::sc_start();

  const sc_core::sc_time render(1, sc_core::SC_MS);
  auto pci = [&](double pixels) {  // a burst's set-up, then 4 bytes a pixel
    return sc_core::sc_time(1, sc_core::SC_US) +
           sc_core::sc_time(4 * pixels / (528e6 * 0.8), sc_core::SC_SEC);
  };
  // Frame 0: its configuration, then tiles 0, 1 and 2; frame 1 from its tick.
  REQUIRE(board.writes.size() == config0.size() + 3 + config1.size() + 1);
  size_t i = 0;
  for (const auto& w : config0) {
    INFO("frame 0 write " << i);
    CHECK(board.writes[i].addr == w.addr);
    CHECK(board.writes[i].bytes == 4 * w.words.size());
    CHECK(board.writes[i].at == timing.csr_write);  // the configuration's time, in all
    ++i;
  }
  CHECK(board.writes.at(i - 1).addr == regs::csr_addr(csr::kCtrl));
  CHECK(board.writes[i].addr == regs::local_tile_addr(0));
  CHECK(board.writes[i].bytes == 4 * 256);
  const sc_core::sc_time t0 = timing.csr_write + render + pci(256);
  CHECK(board.writes[i].at == t0);
  ++i;
  CHECK(board.writes[i].addr == regs::local_tile_addr(1));
  CHECK(board.writes[i].at == t0 + pci(256));
  ++i;
  CHECK(board.writes[i].addr == regs::local_tile_addr(2));
  CHECK(board.writes[i].bytes == 4 * 80);
  CHECK(board.writes[i].at == t0 + pci(256) + pci(80));
  ++i;
  for (const auto& w : config1) {
    CHECK(board.writes[i].addr == w.addr);
    CHECK(board.writes[i].at == timing.frame_period + timing.csr_write);
    ++i;
  }
  CHECK(board.writes[i].addr == regs::local_tile_addr(2));
  CHECK(board.writes[i].at == timing.frame_period + timing.csr_write + pci(80));
  CHECK(host.render_busy() == render);
}

TEST_CASE("host node: a board's error response stops the run", "[sc][host]") {
  Frames frames;
  frames.add(16, 0);  // tiles 1 and 2
  HostNode host("host", 2, HostTiming{});
  Recorder board("board");
  board.fail_at = regs::local_tile_addr(1);
  host.board.bind(board.socket);
  host.frames(frames);
  CHECK_THROWS_WITH(sc_core::sc_start(), Catch::Contains("TLM_ADDRESS_ERROR_RESPONSE"));
}
