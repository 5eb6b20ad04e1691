// FrameLog (systemc/frame_log.h), the per-frame record behind report.json's arrays: every
// entry reads back as written, across the chunks it spilled to its temporary file, and a long
// record holds no more than a chunk in memory (what keeps a 10^5-frame run's memory that of a
// 10^3-frame one: cli.streaming_memory_bounded).
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "frame_log.h"

using namespace sepia;

namespace {
constexpr size_t kChunk = FrameLog<double>::kChunk;
}

TEST_CASE("frame_log.reads_back_every_entry_across_spilled_chunks", "[frame_log]") {
  const size_t n = GENERATE(size_t{0}, size_t{1}, kChunk - 1, kChunk, kChunk + 1, 5 * kChunk + 17);
  std::mt19937_64 rng(n);
  std::vector<double> want(n);
  FrameLog<double> log;
  for (double& w : want) {
    w = std::ldexp(static_cast<double>(rng() >> 11), -40);
    log.push_back(w);
  }
  REQUIRE(log.size() == n);
  CHECK(log.empty() == (n == 0));
  CHECK(log.to_vector() == want);
  // Out of order too: each read from a spilled chunk other than the cached one re-reads it.
  for (int k = 0; k < 200 && n > 0; ++k) {
    const size_t i = rng() % n;
    REQUIRE(log[i] == want[i]);
  }
  if (n > 0) CHECK(log.back() == want.back());
  CHECK_THROWS_AS(log.at(n), std::out_of_range);
  CHECK(log.in_memory() == n % kChunk);
}

TEST_CASE("frame_log.holds_at_most_a_chunk_in_memory", "[frame_log]") {
  FrameLog<uint8_t> log;
  for (size_t i = 0; i < 20 * kChunk + 3; ++i) {
    log.push_back(static_cast<uint8_t>(i * 7));
    REQUIRE(log.in_memory() < kChunk);
  }
  for (size_t i = 0; i < log.size(); ++i) REQUIRE(log[i] == static_cast<uint8_t>(i * 7));
}

TEST_CASE("frame_log.copies_are_deep_and_moves_leave_it_empty", "[frame_log]") {
  FrameLog<int> a;
  for (int i = 0; i < static_cast<int>(2 * kChunk + 5); ++i) a.push_back(i);
  FrameLog<int> b = a;
  CHECK(b == a);
  // Appending to the copy past a chunk boundary writes its own file: a is unchanged.
  for (int i = 0; i < static_cast<int>(kChunk); ++i) b.push_back(-i);
  CHECK(b != a);
  REQUIRE(a.size() == 2 * kChunk + 5);
  for (size_t i = 0; i < a.size(); ++i) REQUIRE(a[i] == static_cast<int>(i));
  CHECK(b[a.size()] == 0);
  CHECK(b.back() == -static_cast<int>(kChunk - 1));
  FrameLog<int> c = std::move(a);
  CHECK(a.empty());
  CHECK(c.size() == 2 * kChunk + 5);
  CHECK(c[kChunk + 1] == static_cast<int>(kChunk + 1));
  a.push_back(42);  // a moved-from log is an empty one, usable again
  CHECK(a.size() == 1);
  CHECK(a[0] == 42);
}
