// The tile mailbox alone: a tile is visible from its arrival time, taken by (frame, id)
// whatever order the tiles were posted or arrived in; try_take never blocks; a tile posted
// twice is an error. One SystemC simulation per test case.
#include <catch2/catch.hpp>
#include <functional>

#include "tile_mailbox.h"

using namespace sepia;

namespace {

struct Proc : sc_core::sc_module {
  std::function<void()> body;
  Proc(sc_core::sc_module_name n, std::function<void()> b) : sc_module(n), body(std::move(b)) {
    SC_HAS_PROCESS(Proc);
    SC_THREAD(run);
  }
  void run() { body(); }
};

TilePtr tile(int frame, int id) {
  auto t = std::make_shared<Tile>();
  t->frame = frame;
  t->tile_id = id;
  return t;
}

const sc_core::sc_time us(1, sc_core::SC_US);

}  // namespace

TEST_CASE("mailbox: take blocks until the tile's arrival and reports it", "[sc][mailbox]") {
  TileMailbox box("box");
  sc_core::sc_time taken_at, arrival;
  Proc poster("poster", [&] { box.post(tile(0, 4), 3 * us); });
  Proc taker("taker", [&] {
    box.take(0, 4, &arrival);
    taken_at = sc_core::sc_time_stamp();
  });
  sc_core::sc_start();
  CHECK(taken_at == 3 * us);
  CHECK(arrival == 3 * us);
  CHECK(box.pending() == 0);
}

TEST_CASE("mailbox: try_take sees a tile only once it has arrived", "[sc][mailbox]") {
  TileMailbox box("box");
  bool before = true, at = false, again = true;
  sc_core::sc_time arrival;
  Proc p("p", [&] {
    box.post(tile(1, 2), 2 * us);
    before = box.try_take(1, 2) != nullptr;
    sc_core::wait(2 * us);
    at = box.try_take(1, 2, &arrival) != nullptr;
    again = box.try_take(1, 2) != nullptr;  // taken: gone
  });
  sc_core::sc_start();
  CHECK_FALSE(before);
  CHECK(at);
  CHECK(arrival == 2 * us);
  CHECK_FALSE(again);
}

TEST_CASE("mailbox: tiles are taken by key whatever their arrival order", "[sc][mailbox]") {
  TileMailbox box("box");
  std::vector<std::pair<int, sc_core::sc_time>> got;  // (id, when taken)
  std::vector<sc_core::sc_time> arrived;
  Proc poster("poster", [&] {
    box.post(tile(0, 2), 1 * us);  // arrives first
    box.post(tile(0, 0), 5 * us);
    box.post(tile(1, 0), 2 * us);  // the next frame's tile 0, before this frame's
    box.post(tile(0, 1), 3 * us);
  });
  Proc taker("taker", [&] {
    sc_core::sc_time a;
    for (int id : {0, 1, 2}) {  // the order the receiver needs
      box.take(0, id, &a);
      got.emplace_back(id, sc_core::sc_time_stamp());
      arrived.push_back(a);
    }
    box.take(1, 0, &a);
    got.emplace_back(10, sc_core::sc_time_stamp());
    arrived.push_back(a);
  });
  sc_core::sc_start();
  const std::vector<std::pair<int, sc_core::sc_time>> want = {
      {0, 5 * us}, {1, 5 * us}, {2, 5 * us}, {10, 5 * us}};
  CHECK(got == want);
  CHECK(arrived == std::vector<sc_core::sc_time>{5 * us, 3 * us, 1 * us, 2 * us});
}

TEST_CASE("mailbox: the arrival event fires at each arrival", "[sc][mailbox]") {
  TileMailbox box("box");
  std::vector<sc_core::sc_time> fired;
  Proc poster("poster", [&] {
    box.post(tile(0, 0), 1 * us);
    box.post(tile(0, 1), 4 * us);
  });
  Proc watcher("watcher", [&] {
    for (int i = 0; i < 2; ++i) {
      sc_core::wait(box.arrival_event());
      fired.push_back(sc_core::sc_time_stamp());
    }
  });
  sc_core::sc_start();
  CHECK(fired == std::vector<sc_core::sc_time>{1 * us, 4 * us});
}

TEST_CASE("mailbox: a tile posted twice is an error", "[sc][mailbox]") {
  TileMailbox box("box");
  Proc poster("poster", [&] {
    box.post(tile(0, 3), us);
    box.post(tile(0, 3), us);
  });
  CHECK_THROWS_WITH(sc_core::sc_start(), Catch::Contains("posted twice"));
}
