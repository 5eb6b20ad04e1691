// The host node alone, against a recording target in place of a board: per frame, from its
// tick, the configuration's writes (the tile table, then the CSRs, CTRL.start last) take
// csr_write and all precede the frame's DMA; rendering takes samples / rate; each local
// tile is a DMA write to its port address annotated with a burst's set-up plus 4 bytes a
// pixel at the PCI rate; a board's error response stops the run. One SystemC simulation
// per test case.
#include <catch2/catch.hpp>

#include "board_regs.h"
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

HostFrame host_frame(int frame, std::vector<int> local, std::vector<int> pixels, uint64_t samples) {
  auto c = std::make_shared<FrameConfig>();
  c->frame = frame;
  c->local_tiles = local;
  c->tile_pixels = std::make_shared<const std::vector<int>>(pixels);
  c->tile_size = 16;
  c->node = 2;
  c->next_hop = 3;
  HostFrame hf;
  hf.config = c;
  hf.samples = samples;
  for (int id : local) {
    auto t = std::make_shared<Tile>();
    t->frame = frame;
    t->tile_id = id;
    t->px.assign(static_cast<size_t>(pixels[static_cast<size_t>(id)]), 0x80402010);
    hf.local_tiles.push_back(t);
  }
  return hf;
}

}  // namespace

TEST_CASE("host node: CSR writes precede the DMA and each is timed as the PCI bus", "[sc][host]") {
  const HostTiming timing;
  std::vector<HostFrame> frames;
  frames.push_back(host_frame(0, {0, 2}, {256, 256, 80}, 500000));  // 1 ms of rendering
  frames.push_back(host_frame(1, {2}, {256, 256, 80}, 0));
  const auto config0 = regs::frame_writes(*frames[0].config);
  const auto config1 = regs::frame_writes(*frames[1].config);
  HostNode host("host", frames, timing);
  Recorder board("board");
  host.board.bind(board.socket);
  sc_core::sc_start();

  const sc_core::sc_time render(1, sc_core::SC_MS);
  auto pci = [&](double pixels) {  // a burst's set-up, then 4 bytes a pixel
    return sc_core::sc_time(1, sc_core::SC_US) +
           sc_core::sc_time(4 * pixels / (528e6 * 0.8), sc_core::SC_SEC);
  };
  // Frame 0: its configuration, then tiles 0 and 2; frame 1 from its tick.
  REQUIRE(board.writes.size() == config0.size() + 2 + config1.size() + 1);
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
  CHECK(board.writes[i].addr == regs::local_tile_addr(2));
  CHECK(board.writes[i].bytes == 4 * 80);
  CHECK(board.writes[i].at == t0 + pci(80));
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
  std::vector<HostFrame> frames;
  frames.push_back(host_frame(0, {1}, {256, 256}, 0));
  HostNode host("host", frames, HostTiming{});
  Recorder board("board");
  board.fail_at = regs::local_tile_addr(1);
  host.board.bind(board.socket);
  CHECK_THROWS_WITH(sc_core::sc_start(), Catch::Contains("TLM_ADDRESS_ERROR_RESPONSE"));
}
