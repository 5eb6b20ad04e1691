// The golden model's arithmetic against hand-computed values and exact rational rounding.
#include <catch2/catch.hpp>
#include <random>

#include "golden_blend.h"
#include "golden_compose.h"
#include "image.h"

using namespace sepia;
using namespace sepia::golden;

TEST_CASE("mul_round: hand-computed 8-bit values", "[golden]") {
  CHECK(mul_round(0, 0, 8) == 0);
  CHECK(mul_round(0, 255, 8) == 0);
  CHECK(mul_round(255, 255, 8) == 255);
  CHECK(mul_round(255, 1, 8) == 1);
  CHECK(mul_round(128, 128, 8) == 64);  // 64.25
  CHECK(mul_round(1, 127, 8) == 0);     // 0.498
  CHECK(mul_round(1, 128, 8) == 1);     // 0.502
  CHECK(mul_round(200, 100, 8) == 78);  // 78.43
  CHECK(mul_round(51, 5, 8) == 1);      // exactly 1
}

// round(a*b/M) computed with no shortcut: floor((2ab + M) / 2M). M is odd, so no ties.
static uint32_t exact_round(uint64_t a, uint64_t b, unsigned w) {
  const uint64_t m = (1u << w) - 1;
  return static_cast<uint32_t>((2 * a * b + m) / (2 * m));
}

TEST_CASE("mul_round equals exact rounding, exhaustively for 8 and 12 bits", "[golden]") {
  for (unsigned w : {8u, 12u}) {
    const uint32_t m = channel_max(w);
    uint64_t mismatches = 0;
    for (uint32_t a = 0; a <= m; ++a) {
      for (uint32_t b = 0; b <= m; ++b) mismatches += mul_round(a, b, w) != exact_round(a, b, w);
    }
    INFO("width " << w);
    CHECK(mismatches == 0);
  }
}

TEST_CASE("mul_round equals exact rounding for 16 bits (random and edges)", "[golden]") {
  std::mt19937_64 rng(16);
  uint64_t mismatches = 0;
  for (int i = 0; i < 2000000; ++i) {
    const uint32_t a = rng() & 0xffff, b = rng() & 0xffff;
    mismatches += mul_round(a, b, 16) != exact_round(a, b, 16);
  }
  for (uint32_t a : {0u, 1u, 2u, 32767u, 32768u, 65534u, 65535u}) {
    for (uint32_t b = 0; b <= 65535; ++b)
      mismatches += mul_round(a, b, 16) != exact_round(a, b, 16);
  }
  CHECK(mismatches == 0);
}

TEST_CASE("over8: hand-computed pixels, 0 and 255 in colour and alpha", "[golden]") {
  const uint32_t clear = pack_rgba8(0, 0, 0, 0);
  const uint32_t opaque_red = pack_rgba8(255, 0, 0, 255);
  const uint32_t opaque_blue = pack_rgba8(0, 0, 255, 255);
  const uint32_t half_red = pack_rgba8(128, 0, 0, 128);
  CHECK(over8(clear, opaque_blue) == opaque_blue);      // transparent front: back shows
  CHECK(over8(opaque_red, opaque_blue) == opaque_red);  // opaque front hides the back
  CHECK(over8(clear, clear) == clear);
  CHECK(over8(half_red, opaque_blue) == pack_rgba8(128, 0, 127, 255));
  CHECK(over8(half_red, half_red) == pack_rgba8(192, 0, 0, 192));  // 128 + 63.75 -> 64
  CHECK(over8(pack_rgba8(255, 255, 255, 0), pack_rgba8(255, 255, 255, 255)) ==
        pack_rgba8(255, 255, 255, 255));  // additive light saturates, never wraps
  CHECK(over8(pack_rgba8(200, 0, 0, 0), pack_rgba8(100, 0, 0, 0)) == pack_rgba8(255, 0, 0, 0));
}

TEST_CASE("over is associative on premultiplied data within 2 LSB", "[golden]") {
  // Exact associativity does not hold after rounding: each grouping rounds twice, so the
  // two may differ by up to 2 LSB. That bound is what makes the grouping of a blending
  // tree a free choice; the board and the golden model always use the same grouping.
  std::mt19937 rng(7);
  auto random_premult = [&] {
    const uint32_t a = rng() & 0xff;
    return pack_rgba8(rng() % (a + 1), rng() % (a + 1), rng() % (a + 1), a);
  };
  int worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const uint32_t x = random_premult(), y = random_premult(), z = random_premult();
    const uint32_t l = over8(over8(x, y), z), r = over8(x, over8(y, z));
    for (int c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(int(channel8(l, c)) - int(channel8(r, c))));
    }
  }
  CHECK(worst <= 2);
  CHECK(worst >= 1);  // and rounding does show: the check can see a difference
}

TEST_CASE("compose_front_to_back follows the order and checks its input", "[golden]") {
  ImageRgba8 a(2, 1, pack_rgba8(255, 0, 0, 255)), b(2, 1, pack_rgba8(0, 0, 255, 255));
  CHECK(compose_front_to_back({a, b}).px[0] == a.px[0]);
  CHECK(compose_front_to_back({a, b}, {1, 0}).px[0] == b.px[0]);
  CHECK_THROWS_AS(compose_front_to_back({a, ImageRgba8(3, 1)}), std::invalid_argument);
  CHECK_THROWS_AS(compose_front_to_back({a}, {1}), std::invalid_argument);
  CHECK_THROWS_AS(compose_front_to_back({}), std::invalid_argument);
}
