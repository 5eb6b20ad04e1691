// What every board model must pass: one board alone, no cluster around it, driven through
// its TLM-2.0 target socket (CSR writes, the tile table, DMA of local tiles) with network
// packets posted into its `net_in` port and caught at its `net` port. The timed model and
// the rtl board run the same cases (TEMPLATE_TEST_CASE); a new model registered in
// board_factory.h joins by adding its name to the list below. One SystemC simulation per
// test case (ctest runs each case in its own process).
#include <catch2/catch.hpp>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include "board_factory.h"
#include "golden_blend.h"
#include "tile_mailbox.h"

// clang-format off: after <systemc> and <tlm>
#include <tlm_utils/simple_initiator_socket.h>
// clang-format on

using namespace sepia;

namespace {

struct Model {
  static constexpr const char* name = "model";
};
struct Rtl {
  static constexpr const char* name = "rtl";
};

constexpr int kBoard = 3, kNextHop = 5, kTileSize = 16;

// The next hop: records every packet the board sends.
struct CaptureNet : sc_core::sc_module, network_if {
  struct Sent {
    int src, dst;
    TilePtr tile;
    sc_core::sc_time at;
  };
  std::vector<Sent> sent;
  explicit CaptureNet(sc_core::sc_module_name n) : sc_module(n) {}
  void send(int src, int dst, TilePtr t) override {
    sent.push_back({src, dst, std::move(t), sc_core::sc_time_stamp()});
  }
};

std::vector<uint32_t> random_tile(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> px(n);
  for (auto& p : px) {  // premultiplied: no channel above alpha
    const uint32_t a = rng() & 0xff;
    p = a << 24;
    for (int c = 0; c < 3; ++c) p |= (a ? rng() % (a + 1) : 0) << (8 * c);
  }
  return px;
}

TilePtr make_tile(int frame, int id, std::vector<uint32_t> px) {
  auto t = std::make_shared<Tile>();
  t->frame = frame;
  t->tile_id = id;
  t->px.assign(px.begin(), px.end());  // 8-bit pixels in the tile's 64-bit words
  return t;
}

// A frame for the board: tile ids 0..pixels.size()-1 with these pixel counts.
FrameConfig frame_config(int frame, std::vector<int> net, std::vector<int> local,
                         std::vector<int> pixels, bool local_front = false) {
  FrameConfig c;
  c.frame = frame;
  c.net_tiles = std::move(net);
  c.local_tiles = std::move(local);
  c.tile_pixels = std::make_shared<const std::vector<int>>(std::move(pixels));
  c.tile_size = kTileSize;
  c.local_front = local_front;
  c.next_hop = kNextHop;
  c.node = kBoard;
  return c;
}

struct Bench : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<Bench> to_board;
  std::unique_ptr<Board> board;
  CaptureNet net;
  TileMailbox net_in;
  std::function<void(Bench&)> script;
  std::vector<tlm::tlm_response_status> responses;  // of every transaction, in order
  bool done = false;
  // What a frame's output must be, and when each input arrived.
  std::map<std::pair<int, int>, std::vector<uint32_t>> expected;
  std::map<std::pair<int, int>, sc_core::sc_time> last_input;

  Bench(sc_core::sc_module_name n, const char* fidelity, std::function<void(Bench&)> s)
      : sc_module(n), to_board("to_board"), net("net"), net_in("net_in"), script(std::move(s)) {
    BoardSpec spec;
    spec.id = kBoard;
    board = make_board(fidelity, "board", spec);
    board->net(net);
    board->net_in(net_in);
    to_board.bind(board->host);
    SC_HAS_PROCESS(Bench);
    SC_THREAD(run);
  }
  void run() {
    script(*this);
    done = true;
  }

  tlm::tlm_response_status transport(tlm::tlm_command cmd, uint64_t addr, uint32_t* words,
                                     size_t n) {
    tlm::tlm_generic_payload p;
    p.set_command(cmd);
    p.set_address(addr);
    p.set_data_ptr(reinterpret_cast<unsigned char*>(words));
    p.set_data_length(static_cast<unsigned>(4 * n));
    p.set_streaming_width(static_cast<unsigned>(4 * n));
    p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    to_board->b_transport(p, delay);
    if (delay > sc_core::SC_ZERO_TIME) wait(delay);
    responses.push_back(p.get_response_status());
    return p.get_response_status();
  }
  tlm::tlm_response_status write(uint64_t addr, std::vector<uint32_t> words) {
    return transport(tlm::TLM_WRITE_COMMAND, addr, words.data(), words.size());
  }
  uint32_t read(uint64_t addr, tlm::tlm_response_status* s = nullptr) {
    uint32_t v = 0xdeadbeef;
    const auto r = transport(tlm::TLM_READ_COMMAND, addr, &v, 1);
    if (s) *s = r;
    return v;
  }
  void configure(const FrameConfig& c) {
    for (const regs::Write& w : regs::frame_writes(c)) write(w.addr, w.words);
  }
  // The frame's inputs: DMA of its local tiles now, its network tiles posted to arrive
  // `net_delay` from now; what the board must send for each is noted.
  void feed(const FrameConfig& c, sc_core::sc_time net_delay, unsigned seed) {
    std::map<int, std::vector<uint32_t>> net_px, loc_px;
    for (int id : c.net_tiles) {
      net_px[id] = random_tile(static_cast<size_t>((*c.tile_pixels)[id]), seed + 2 * id);
      net_in.post(make_tile(c.frame, id, net_px[id]), sc_core::sc_time_stamp() + net_delay);
      last_input[{c.frame, id}] = sc_core::sc_time_stamp() + net_delay;
    }
    for (int id : c.local_tiles) {
      loc_px[id] = random_tile(static_cast<size_t>((*c.tile_pixels)[id]), seed + 2 * id + 1);
      write(regs::local_tile_addr(id), loc_px[id]);
      auto& at = last_input[{c.frame, id}];
      at = std::max(at, sc_core::sc_time_stamp());
    }
    for (auto& [id, px] : loc_px) {
      if (!net_px.count(id)) {
        expected[{c.frame, id}] = px;
        continue;
      }
      const auto& front = c.local_front ? px : net_px[id];
      const auto& back = c.local_front ? net_px[id] : px;
      std::vector<uint32_t> out(px.size());
      for (size_t k = 0; k < px.size(); ++k) out[k] = golden::over8(front[k], back[k]);
      expected[{c.frame, id}] = out;
    }
    for (auto& [id, px] : net_px) {
      if (!loc_px.count(id)) expected[{c.frame, id}] = px;
    }
  }
  void run_sim() { sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_MS)); }
  // Every expected tile sent once, in (frame, id) order, to the next hop, with its pixels,
  // and no sooner than a pixel a clock after its last input arrived.
  void check_outputs() {
    REQUIRE(done);
    REQUIRE(net.sent.size() == expected.size());
    auto want = expected.begin();
    const sc_core::sc_time stream = sc_core::sc_time(15152, sc_core::SC_PS) * 256.0;
    for (const auto& s : net.sent) {
      INFO("frame " << s.tile->frame << " tile " << s.tile->tile_id);
      CHECK(s.src == kBoard);
      CHECK(s.dst == kNextHop);
      CHECK(std::make_pair(s.tile->frame, s.tile->tile_id) == want->first);
      CHECK(s.tile->px == std::vector<uint64_t>(want->second.begin(), want->second.end()));
      CHECK(s.at >= last_input[want->first] + stream);
      ++want;
    }
  }
};

const sc_core::sc_time us(1, sc_core::SC_US);
const std::vector<int> kPixels = {256, 256, 256, 80};  // tile 3 an edge tile

}  // namespace

TEMPLATE_TEST_CASE("board conformance: matching tiles are blended", "[sc][conformance]", Model,
                   Rtl) {
  Bench b("bench", TestType::name, [](Bench& b) {
    const FrameConfig c = frame_config(0, {0, 2, 3}, {0, 2, 3}, kPixels);
    b.configure(c);
    b.feed(c, us, 1);
  });
  b.run_sim();
  b.check_outputs();
  for (auto r : b.responses) CHECK(r == tlm::TLM_OK_RESPONSE);
}

TEMPLATE_TEST_CASE("board conformance: either stream's lone tiles pass through",
                   "[sc][conformance]", Model, Rtl) {
  Bench b("bench", TestType::name, [](Bench& b) {
    const FrameConfig c = frame_config(0, {1, 3}, {0, 3}, kPixels, true);
    b.configure(c);
    b.feed(c, 5 * us, 2);
  });
  b.run_sim();
  b.check_outputs();
  CHECK(b.expected.size() == 3);  // 0 local, 1 network, 3 both
}

TEMPLATE_TEST_CASE("board conformance: an empty frame sends nothing and completes",
                   "[sc][conformance]", Model, Rtl) {
  uint32_t frames_done = 0;
  Bench b("bench", TestType::name, [&](Bench& b) {
    b.configure(frame_config(0, {}, {}, kPixels));
    const FrameConfig c = frame_config(1, {}, {2}, kPixels);
    b.configure(c);
    b.feed(c, us, 3);
    sc_core::wait(1, sc_core::SC_MS);
    frames_done = b.read(regs::csr_addr(csr::kFramesDone));
  });
  b.run_sim();
  b.check_outputs();
  CHECK(frames_done == 2);
}

TEMPLATE_TEST_CASE("board conformance: back-to-back frames come out in order", "[sc][conformance]",
                   Model, Rtl) {
  Bench b("bench", TestType::name, [](Bench& b) {
    for (int f = 0; f < 3; ++f) {  // every frame started before the board finished one
      const FrameConfig c = frame_config(f, {0, 1}, {1, 2}, kPixels, f % 2);
      b.configure(c);
      b.feed(c, us * (1.0 + f), 10 * f);
    }
  });
  b.run_sim();
  b.check_outputs();
  CHECK(b.expected.size() == 9);
}

TEMPLATE_TEST_CASE("board conformance: bad transactions get error responses and no hang",
                   "[sc][conformance]", Model, Rtl) {
  using namespace tlm;
  std::vector<tlm_response_status> got;
  Bench b("bench", TestType::name, [&](Bench& b) {
    got.push_back(b.write(regs::csr_addr(regs::kCsrCount), {0}));   // past the CSRs
    got.push_back(b.write(regs::csr_addr(csr::kFrame) + 2, {0}));   // unaligned
    got.push_back(b.write(0x80000000, {0}));                        // between windows
    got.push_back(b.write(regs::csr_addr(csr::kStatus), {0}));      // not mapped here
    got.push_back(b.write(regs::csr_addr(csr::kFramesDone), {0}));  // read-only
    got.push_back(b.write(regs::csr_addr(csr::kFrame), {0, 0}));    // two words at a CSR
    got.push_back(b.write(regs::local_tile_addr(0), std::vector<uint32_t>(256)));  // no frame
    tlm_response_status s;
    b.read(regs::local_tile_addr(0), &s);
    got.push_back(s);  // the DMA port is write-only
    FrameConfig bad = frame_config(0, {0}, {0}, kPixels);
    auto writes = regs::frame_writes(bad);
    writes[writes.size() - 2].words[0] = 2;  // TILE_COUNT: 2 network tiles, the table 1
    for (const auto& w : writes) b.write(w.addr, w.words);
    got.push_back(b.responses.back());  // CTRL.start refuses the frame
    // The board still works.
    const FrameConfig c = frame_config(1, {0}, {0}, kPixels);
    b.configure(c);
    b.feed(c, us, 4);
  });
  b.run_sim();
  b.check_outputs();
  const std::vector<tlm_response_status> want = {
      TLM_ADDRESS_ERROR_RESPONSE, TLM_ADDRESS_ERROR_RESPONSE, TLM_ADDRESS_ERROR_RESPONSE,
      TLM_ADDRESS_ERROR_RESPONSE, TLM_COMMAND_ERROR_RESPONSE, TLM_BURST_ERROR_RESPONSE,
      TLM_GENERIC_ERROR_RESPONSE, TLM_COMMAND_ERROR_RESPONSE, TLM_GENERIC_ERROR_RESPONSE};
  CHECK(got == want);
}

TEMPLATE_TEST_CASE("board conformance: tiles the frame does not list are dropped",
                   "[sc][conformance]", Model, Rtl) {
  using namespace tlm;
  std::vector<tlm_response_status> got;
  Bench b("bench", TestType::name, [&](Bench& b) {
    const FrameConfig c = frame_config(0, {2}, {1}, kPixels);
    b.configure(c);
    got.push_back(b.write(regs::local_tile_addr(7), std::vector<uint32_t>(256)));  // id >= ids
    got.push_back(b.write(regs::local_tile_addr(0), std::vector<uint32_t>(256)));  // not local
    got.push_back(b.write(regs::local_tile_addr(1), std::vector<uint32_t>(255)));  // short
    // Network tiles of ids the frame does not bring: never sent on.
    b.net_in.post(make_tile(0, 3, std::vector<uint32_t>(80, 0xff000000)), sc_core::SC_ZERO_TIME);
    b.net_in.post(make_tile(0, 9, std::vector<uint32_t>(256, 0xff000000)), sc_core::SC_ZERO_TIME);
    b.feed(c, us, 5);
    const FrameConfig next = frame_config(1, {}, {0}, kPixels);
    b.configure(next);
    b.feed(next, us, 6);
  });
  b.run_sim();
  b.check_outputs();
  const std::vector<tlm_response_status> want = {
      TLM_GENERIC_ERROR_RESPONSE, TLM_GENERIC_ERROR_RESPONSE, TLM_BURST_ERROR_RESPONSE};
  CHECK(got == want);
}
