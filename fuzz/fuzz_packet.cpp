// libFuzzer: the golden packet parser (golden/sepia_packet.h). The first byte picks the
// channel width (8, 12 or 16); the rest is link words of 4 * width bits (8 bytes each,
// masked to the link's width: a link word has no other bits). Properties:
//   - parse never reads outside the words it is given (ASan) and always classifies;
//   - a packet it accepts is exactly build() of what it returned (nothing is lost or
//     invented);
//   - build() of any header and payload parses back to the same header and payload;
//   - one flipped bit in a built packet is never accepted.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "sepia_packet.h"

using namespace sepia;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const unsigned kWidths[3] = {8, 12, 16};
  const unsigned width = kWidths[data[0] % 3];
  const uint64_t mask = width >= 16 ? ~uint64_t{0} : (uint64_t{1} << (4 * width)) - 1;
  std::vector<uint64_t> words((size - 1) / 8);
  for (size_t i = 0; i < words.size(); ++i) {
    std::memcpy(&words[i], data + 1 + 8 * i, 8);
    words[i] &= mask;
  }
  // As received.
  const packet::Parsed p = packet::parse(words, width);
  if (p.error == packet::Error::kNone) {
    if (p.payload.size() != p.header.length) std::abort();
    if (packet::build(p.header, p.payload, width) != words) std::abort();
  }
  // As sent: the first words give a header, the rest the payload.
  if (words.size() >= 2) {
    packet::Header h;
    h.source = static_cast<uint8_t>(words[0]);
    h.destination = static_cast<uint8_t>(words[0] >> 8);
    h.tile = static_cast<uint16_t>(words[0] >> 16);
    h.frame = static_cast<uint32_t>(words[1]) & packet::kFrameMask;  // 24 bits on the wire
    h.seq = static_cast<uint8_t>(words[1] >> packet::kFrameBits);
    const std::vector<uint64_t> payload(words.begin() + 2, words.end());
    h.length = static_cast<uint16_t>(payload.size());
    std::vector<uint64_t> built = packet::build(h, payload, width);
    const packet::Parsed q = packet::parse(built, width);
    if (q.error != packet::Error::kNone || !(q.header == h) || q.payload != payload) std::abort();
    // any one bit of the link words flipped (which: a hash of the first two words)
    const uint64_t pick = (words[0] ^ (words[1] << 17)) * 0x9E3779B97F4A7C15ull >> 8;
    const unsigned bits = 4 * width;
    const size_t word = static_cast<size_t>(pick % built.size());
    const unsigned bit = static_cast<unsigned>((pick / built.size()) % bits);
    built[word] ^= uint64_t{1} << bit;
    if (packet::parse(built, width).error == packet::Error::kNone) std::abort();
  }
  return 0;
}
