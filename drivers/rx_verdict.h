// What the board's receiver must do with one packet of link words, in its priority
// (rtl/sepia_net_rx.v: header, then length, then CRC): the reference the board-top test
// and the receiver fuzzer both count the board's error counters against.
#pragma once

#include <cstdint>
#include <vector>

#include "board_driver.h"
#include "golden_board.h"
#include "sepia_packet.h"

namespace sepia::rx {

enum Kind { kGood, kHeader, kLength, kCrc };

inline Kind classify(const std::vector<uint32_t>& w, const golden::BoardFrameConfig& cfg) {
  const size_t n = w.size();
  bool hdr = (w[0] >> 24) != packet::kMagic || ((w[0] >> 8) & 0xff) != cfg.node ||
             (w[0] & 0xff) != packet::kVersion;
  if (n >= 3) {
    const uint32_t len = w[2] & 0xffff;
    hdr = hdr || len != cfg.tile_words || len == 0 || len > BoardDriver::kSlotWords;
  }
  if (hdr) return kHeader;
  if (n != packet::kHeaderWords + cfg.tile_words + 1) return kLength;
  const std::vector<uint64_t> w64(w.begin(), w.end());
  return packet::crc(w64.data(), n - 1, 8) == w.back() ? kGood : kCrc;
}

}  // namespace sepia::rx
