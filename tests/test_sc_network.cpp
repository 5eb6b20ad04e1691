// The network channel alone: a packet's arrival is its serialisation plus a switch's
// set-up per switch on its route; packets that share a link queue (contention), disjoint
// routes do not; the chain has cables only to the next endpoint. One SystemC simulation per
// test case (ctest runs each case in its own process).
#include <catch2/catch.hpp>
#include <functional>

#include "network.h"

using namespace sepia;

namespace {

struct Sender : sc_core::sc_module {
  sc_core::sc_port<network_if> net;
  std::function<void(Sender&)> script;
  Sender(sc_core::sc_module_name n, std::function<void(Sender&)> s)
      : sc_module(n), net("net"), script(std::move(s)) {
    SC_HAS_PROCESS(Sender);
    SC_THREAD(run);
  }
  void run() { script(*this); }
};

// Takes (frame 0, id) from one endpoint and records when it arrived.
struct Receiver : sc_core::sc_module {
  sc_core::sc_port<tile_inbox_if> in;
  std::vector<int> ids;
  std::vector<sc_core::sc_time> at;
  Receiver(sc_core::sc_module_name n, std::vector<int> want)
      : sc_module(n), in("in"), ids(std::move(want)) {
    SC_HAS_PROCESS(Receiver);
    SC_THREAD(run);
  }
  void run() {
    for (int id : ids) {
      in->take(0, id);
      at.push_back(sc_core::sc_time_stamp());
    }
  }
};

TilePtr tile(int id) {
  auto t = std::make_shared<Tile>();
  t->tile_id = id;
  t->px.assign(256, 0);
  return t;
}

const NetworkConfig kCfg;
// 256 pixels: (header + 256 + CRC words) * 4 bytes at 125 MB/s.
const sc_core::sc_time kSer(static_cast<double>(wire_bytes(*tile(0))) / kCfg.link_bytes_per_second,
                            sc_core::SC_SEC);

}  // namespace

TEST_CASE("network: a route's switches each add their set-up", "[sc][network]") {
  // 7 boards + the display: 8 endpoints, two levels of 6-port switches.
  Network net("net", 7, kCfg);
  sc_core::sc_time left;
  Sender s("s", [&](Sender& s) {
    s.net->send(0, 1, tile(1));  // the same leaf switch
    left = sc_core::sc_time_stamp();
    s.net->send(0, 7, tile(7));  // up to the second level and down
  });
  s.net(net);
  Receiver near("near", {1}), far("far", {7});
  near.in(net.inbox[1]);
  far.in(net.inbox[7]);
  sc_core::sc_start();
  REQUIRE(net.levels() == 2);
  CHECK(left == kSer);  // the sender is held until its packet has left
  REQUIRE(near.at.size() == 1);
  REQUIRE(far.at.size() == 1);
  CHECK(near.at[0] == kSer + kCfg.switch_latency * 1.0);
  CHECK(far.at[0] == 2.0 * kSer + kCfg.switch_latency * 3.0);
  CHECK(net.packets_sent() == 2);
  CHECK(net.contention_waits() == 0);
}

TEST_CASE("network: packets sharing a link queue and disjoint routes do not", "[sc][network]") {
  Network net("net", 5, kCfg);
  Sender a("a", [](Sender& s) { s.net->send(0, 2, tile(0)); });
  Sender b("b", [](Sender& s) { s.net->send(1, 2, tile(1)); });  // into the same endpoint
  Sender c("c", [](Sender& s) { s.net->send(3, 4, tile(3)); });  // a route of its own
  a.net(net);
  b.net(net);
  c.net(net);
  Receiver r2("r2", {0, 1}), r4("r4", {3});
  r2.in(net.inbox[2]);
  r4.in(net.inbox[4]);
  sc_core::sc_start();
  REQUIRE(r2.at.size() == 2);
  REQUIRE(r4.at.size() == 1);
  const sc_core::sc_time one = kSer + kCfg.switch_latency * 1.0;
  CHECK(std::min(r2.at[0], r2.at[1]) == one);
  CHECK(std::max(r2.at[0], r2.at[1]) == one + kSer);  // waited for the link
  CHECK(r4.at[0] == one);
  CHECK(net.contention_waits() == 1);
  CHECK(net.busiest_link_time() == 2.0 * kSer);  // endpoint 2's down link
}

TEST_CASE("network: the chain has a cable to the next endpoint only", "[sc][network]") {
  NetworkConfig cfg;
  cfg.switched = false;
  Network net("net", 3, cfg);
  bool refused = false;
  Sender s("s", [&](Sender& s) {
    s.net->send(0, 1, tile(1));
    try {
      s.net->send(0, 2, tile(2));
    } catch (const std::logic_error&) {
      refused = true;
    }
  });
  s.net(net);
  Receiver r("r", {1});
  r.in(net.inbox[1]);
  sc_core::sc_start();
  REQUIRE(r.at.size() == 1);
  CHECK(r.at[0] == kSer + cfg.switch_latency);
  CHECK(refused);
  CHECK(net.levels() == 1);
}
