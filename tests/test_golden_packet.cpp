// The golden link (golden/sepia_packet.h): CRC-32 equals zlib's crc32() on the packet's
// bytes, build/parse round trip at every width, and every damage class is reported.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "sepia_packet.h"

using namespace sepia;

TEST_CASE("packet: CRC-32 is zlib's crc32 over the words' bytes, least significant first",
          "[golden][packet]") {
  std::mt19937_64 rng(1);
  for (unsigned width : {8u, 12u, 16u}) {
    const unsigned nb = packet::word_bytes(width);
    for (int len : {1, 2, 3, 17, 256}) {
      std::vector<uint64_t> w(len);
      std::vector<unsigned char> bytes;
      for (auto& x : w) {
        x = rng() & (nb == 8 ? ~uint64_t{0} : (uint64_t{1} << (8 * nb)) - 1);
        for (unsigned b = 0; b < nb; ++b) bytes.push_back(static_cast<unsigned char>(x >> (8 * b)));
      }
      const uLong want = crc32(crc32(0L, Z_NULL, 0), bytes.data(), static_cast<uInt>(bytes.size()));
      CHECK(packet::crc(w.data(), w.size(), width) == static_cast<uint32_t>(want));
    }
  }
  // the check value of the standard CRC-32: "123456789" -> 0xCBF43926
  const std::vector<uint64_t> w = {0x34333231, 0x38373635};
  const unsigned char nine[] = "123456789";
  CHECK(crc32(crc32(0L, Z_NULL, 0), nine, 9) == 0xCBF43926u);
  CHECK(packet::crc(w.data(), 2, 8) == crc32(crc32(0L, Z_NULL, 0), nine, 8));
}

TEST_CASE("packet: build and parse round trip, damage is reported", "[golden][packet]") {
  std::mt19937_64 rng(2);
  for (unsigned width : {8u, 12u, 16u}) {
    std::vector<uint64_t> px(64);
    const uint64_t mask = width == 16 ? ~uint64_t{0} : (uint64_t{1} << (4 * width)) - 1;
    for (auto& p : px) p = rng() & mask;
    const packet::Header h{1, 2, 12345, 7, 64};
    const auto w = packet::build(h, px, width);
    REQUIRE(w.size() == 3 + 64 + 1);
    CHECK(w[0] == 0x5E010202u);
    const auto p = packet::parse(w, width);
    CHECK(p.error == packet::Error::kNone);
    CHECK(p.header == h);
    CHECK(p.payload == px);
    for (size_t i = 0; i < w.size(); ++i) {
      auto bad = w;
      bad[i] ^= uint64_t{1} << (rng() % 32);
      const auto e = packet::parse(bad, width).error;
      CHECK(e != packet::Error::kNone);
    }
    auto trunc = w;
    trunc.pop_back();
    CHECK(packet::parse(trunc, width).error == packet::Error::kTruncated);
    auto longer = w;
    longer.insert(longer.end() - 1, 5);
    CHECK(packet::parse(longer, width).error == packet::Error::kTooLong);
    auto magic = w;
    magic[0] ^= 0x80000000u;
    CHECK(packet::parse(magic, width).error == packet::Error::kBadHeader);
  }
}
