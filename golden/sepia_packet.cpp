#include "sepia_packet.h"

#include <zlib.h>

namespace sepia::packet {

uint32_t crc(const uint64_t* words, size_t n, unsigned width) {
  const unsigned nb = word_bytes(width);
  uLong c = crc32(0L, Z_NULL, 0);
  unsigned char buf[8];
  for (size_t i = 0; i < n; ++i) {
    for (unsigned b = 0; b < nb; ++b) buf[b] = static_cast<unsigned char>(words[i] >> (8 * b));
    c = crc32(c, buf, nb);
  }
  return static_cast<uint32_t>(c);
}

std::vector<uint64_t> build(const Header& h, const uint64_t* payload, size_t n, unsigned width) {
  std::vector<uint64_t> w;
  w.reserve(kHeaderWords + n + 1);
  w.push_back((kMagic << 24) | (uint32_t{h.source} << 16) | (uint32_t{h.destination} << 8) |
              kVersion);
  w.push_back((uint32_t{h.seq} << kFrameBits) | (h.frame & kFrameMask));
  w.push_back((uint32_t{h.tile} << 16) | h.length);
  const uint64_t mask = width >= 16 ? ~uint64_t{0} : (uint64_t{1} << (4 * width)) - 1;
  for (size_t i = 0; i < n; ++i) w.push_back(payload[i] & mask);
  w.push_back(crc(w.data(), w.size(), width));
  return w;
}

const char* error_name(Error e) {
  switch (e) {
    case Error::kNone:
      return "none";
    case Error::kTruncated:
      return "truncated";
    case Error::kTooLong:
      return "too long";
    case Error::kBadHeader:
      return "bad header";
    case Error::kBadCrc:
      return "bad crc";
  }
  return "?";
}

Parsed parse(const uint64_t* words, size_t n, unsigned width) {
  Parsed p;
  if (n < kHeaderWords + 1) {
    p.error = Error::kTruncated;
    return p;
  }
  const uint64_t h0 = words[0];
  if ((h0 >> 24) != kMagic || (h0 & 0xff) != kVersion || words[1] >> 32 || words[2] >> 32) {
    p.error = Error::kBadHeader;
    return p;
  }
  p.header.source = static_cast<uint8_t>(h0 >> 16);
  p.header.destination = static_cast<uint8_t>(h0 >> 8);
  p.header.frame = static_cast<uint32_t>(words[1]) & kFrameMask;
  p.header.seq = static_cast<uint8_t>(words[1] >> kFrameBits);
  p.header.tile = static_cast<uint16_t>(words[2] >> 16);
  p.header.length = static_cast<uint16_t>(words[2]);
  const size_t want = kHeaderWords + p.header.length + 1;
  if (n != want) {
    p.error = n < want ? Error::kTruncated : Error::kTooLong;
    return p;
  }
  if (words[n - 1] != crc(words, n - 1, width)) {
    p.error = Error::kBadCrc;
    return p;
  }
  p.payload.assign(words + kHeaderWords, words + n - 1);
  return p;
}

}  // namespace sepia::packet
