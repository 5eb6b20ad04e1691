// The CRC-32 step (rtl/sepia_crc32.v) alone, at every word width its parameter allows
// (DataWidth 8, 16, .. 64; the link uses 32, 48 and 64: 4 x the channel width), against
// zlib's crc32(): one step on a random register and word is zlib over the word's bytes,
// least significant first (the register is zlib's running value inverted), and a chain
// of steps from 0xFFFFFFFF, inverted at the end, is zlib over the whole message.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "Vsepia_crc32_w16.h"
#include "Vsepia_crc32_w24.h"
#include "Vsepia_crc32_w32.h"
#include "Vsepia_crc32_w40.h"
#include "Vsepia_crc32_w48.h"
#include "Vsepia_crc32_w56.h"
#include "Vsepia_crc32_w64.h"
#include "Vsepia_crc32_w8.h"

namespace {

// The step in C++ by zlib: bytes of the word, least significant first.
uint32_t zlib_step(uint32_t reg, uint64_t word, unsigned bits) {
  unsigned char b[8];
  for (unsigned i = 0; i < bits / 8; ++i) b[i] = static_cast<unsigned char>(word >> (8 * i));
  return ~static_cast<uint32_t>(crc32(~reg & 0xffffffffu, b, bits / 8));
}

template <class Model>
uint32_t rtl_step(Model& m, uint32_t reg, uint64_t word) {
  m.crc_i = reg;
  m.data_i = static_cast<std::remove_reference_t<decltype(m.data_i)>>(word);
  m.eval();
  return m.crc_o;
}

template <class Model>
void check_width(unsigned bits, uint64_t seed) {
  VerilatedContext ctx;
  Model m(&ctx);
  std::mt19937_64 rng(seed);
  const uint64_t mask = bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  // Corners, then random registers and words.
  size_t bad = 0;
  for (const uint32_t reg : {0u, 0xffffffffu, 0x80000000u, 1u})
    for (const uint64_t w : {uint64_t{0}, mask, uint64_t{1}, uint64_t{1} << (bits - 1)})
      bad += rtl_step(m, reg, w) != zlib_step(reg, w, bits);
  for (int i = 0; i < 20000; ++i) {
    const uint32_t reg = static_cast<uint32_t>(rng());
    const uint64_t w = rng() & mask;
    const uint32_t got = rtl_step(m, reg, w), want = zlib_step(reg, w, bits);
    if (got != want && bad < 5)
      UNSCOPED_INFO(std::hex << "reg " << reg << " word " << w << " rtl " << got << " zlib "
                             << want);
    bad += got != want;
  }
  CHECK(bad == 0);
  // A message of random length: chained steps = zlib over all its bytes.
  for (int msg = 0; msg < 50; ++msg) {
    std::vector<unsigned char> bytes;
    uint32_t reg = 0xffffffffu;
    for (int k = 1 + static_cast<int>(rng() % 300); k > 0; --k) {
      const uint64_t w = rng() & mask;
      reg = rtl_step(m, reg, w);
      for (unsigned i = 0; i < bits / 8; ++i)
        bytes.push_back(static_cast<unsigned char>(w >> (8 * i)));
    }
    CHECK(~reg == crc32(0, bytes.data(), static_cast<uInt>(bytes.size())));
  }
}

}  // namespace

TEST_CASE("crc32: one step at every DataWidth equals zlib, random and corner words", "[rtl][crc]") {
  check_width<Vsepia_crc32_w8>(8, 1);
  check_width<Vsepia_crc32_w16>(16, 2);
  check_width<Vsepia_crc32_w24>(24, 3);
  check_width<Vsepia_crc32_w32>(32, 4);
  check_width<Vsepia_crc32_w40>(40, 5);
  check_width<Vsepia_crc32_w48>(48, 6);
  check_width<Vsepia_crc32_w56>(56, 7);
  check_width<Vsepia_crc32_w64>(64, 8);
}

TEST_CASE("crc32: the standard check value", "[rtl][crc]") {
  // CRC-32 of "123456789" is 0xCBF43926 (zlib's, the packet's), one byte a step.
  VerilatedContext ctx;
  Vsepia_crc32_w8 m(&ctx);
  uint32_t reg = 0xffffffffu;
  for (const char c : std::string("123456789"))
    reg = rtl_step(m, reg, static_cast<unsigned char>(c));
  CHECK(~reg == 0xCBF43926u);
}
