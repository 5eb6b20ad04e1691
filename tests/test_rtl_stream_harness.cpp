// The valid/ready harness (drivers/stream_harness.h) on its own, with hand-made streams:
// the checker flags valid dropped before ready and a payload changed while held, and
// nothing else; a source holds its item until it fires and pauses only between items; a
// sink's ready follows its pause generator; percent pauses replay from a seed.
#include <catch2/catch.hpp>
#include <utility>
#include <vector>

#include "stall_rng.h"
#include "stream_harness.h"

using namespace sepia;

TEST_CASE("harness: the checker flags the two rules and nothing else", "[rtl][harness]") {
  stream::Checker<std::pair<uint32_t, bool>> c;
  // legal: a transfer at once, a word held three cycles unchanged, idle, then another
  CHECK_FALSE(c.check(true, true, {1, false}));
  CHECK_FALSE(c.check(true, false, {2, false}));
  CHECK_FALSE(c.check(true, false, {2, false}));
  CHECK_FALSE(c.check(true, true, {2, false}));
  CHECK_FALSE(c.check(false, false, {9, true}));  // idle: the payload may be anything
  CHECK_FALSE(c.check(true, true, {3, true}));
  CHECK(c.violations() == 0);
  // valid dropped while held
  CHECK_FALSE(c.check(true, false, {4, false}));
  CHECK(c.check(false, false, {4, false}));
  CHECK(c.violations() == 1);
  // payload changed while held: the data, then the other field
  CHECK_FALSE(c.check(true, false, {5, false}));
  CHECK(c.check(true, false, {6, false}));
  CHECK(c.check(true, true, {6, true}));
  CHECK(c.violations() == 3);
  // after a transfer the next word may differ
  CHECK_FALSE(c.check(true, true, {7, false}));
  CHECK(c.violations() == 3);
}

TEST_CASE("harness: a source holds its item until it fires, pauses between items",
          "[rtl][harness]") {
  stream::Source s;
  std::vector<bool> pauses = {true, false, true, true, false};
  size_t k = 0;
  s.set_pause_generator(stream::Pause([&] { return k < pauses.size() && pauses[k++]; }));
  CHECK_FALSE(s.drive(true));  // paused
  CHECK(s.drive(true));        // offers
  CHECK_FALSE(s.fire(false));
  CHECK_FALSE(s.advance());
  CHECK(s.drive(true));  // held: the generator is not asked while offering
  CHECK(k == 2);
  CHECK(s.drive(false));  // held even if the driver had nothing new
  CHECK(s.fire(true));
  CHECK(s.advance());
  CHECK_FALSE(s.drive(true));  // paused twice between items
  CHECK_FALSE(s.drive(true));
  CHECK(s.drive(true));
  CHECK(s.drive(false));  // held
  s.fire(true);
  s.advance();
  CHECK_FALSE(s.drive(false));  // nothing to offer
  // withdraw (tests only) breaks the rule, and a checker sees it
  stream::Source bad;
  bad.set_withdraw(stream::Pause([] { return true; }));
  stream::Checker<int> c;
  CHECK(bad.drive(true));
  c.check(bad.offering(), false, 1);
  CHECK_FALSE(bad.drive(true));
  c.check(bad.offering(), false, 1);
  CHECK(c.violations() == 1);
}

TEST_CASE("harness: a sink's ready, its stall count, and seeded percent pauses", "[rtl][harness]") {
  StallRng rng;
  rng.seed(7);
  stream::Sink<int> sink;
  sink.set_pause_generator(stream::Pause(&rng, 40));
  std::vector<bool> readies;
  uint64_t stalls = 0, taken = 0;
  for (int i = 0; i < 1000; ++i) {
    readies.push_back(sink.drive());
    stalls += !readies.back();
    taken += sink.take(true, i);  // a source that changes its word every cycle...
  }
  CHECK(taken == 1000 - stalls);
  CHECK(sink.stall_cycles() == stalls);
  CHECK(stalls > 300);
  CHECK(stalls < 500);
  CHECK(sink.violations() == stalls);  // ...breaks the rule at each cycle after a stall
  // the same seed, the same pauses; 0 percent never pauses and draws nothing
  StallRng again;
  again.seed(7);
  stream::Pause p(&again, 40), never(&again, 0);
  for (bool r : readies) {
    CHECK_FALSE(never());
    CHECK(p() == !r);
  }
}
