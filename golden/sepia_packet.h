// The Sepia-2 network packet, modeled on ServerNet-II: the golden model of the link that
// rtl/sepia_net_tx.v builds and rtl/sepia_net_rx.v checks.
//
// A packet is a sequence of link words, each one pixel wide (4 * channel width bits: 32 for
// 8-bit channels; header and CRC words use the low 32 bits, the rest zero):
//   word 0  header 0: magic 0x5E [31:24] | source node [23:16] | destination node [15:8] |
//           version 1 [7:0]
//   word 1  header 1: frame id
//   word 2  header 2: tile id [31:16] | payload length in words (pixels) [15:0]
//   words 3 .. 3+length-1: payload, one premultiplied RGBA pixel a word
//   last    trailer: CRC-32 (zlib's crc32(): reflected 0xEDB88320, init and final xor
//           0xFFFFFFFF) over the header and payload words, each word's bytes taken
//           least significant first; tlast marks this word.
// A receiver drops (and counts) a packet whose CRC, magic, version, destination or length
// field is wrong, or whose tlast comes early (truncated) or late (too long).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sepia::packet {

constexpr uint32_t kMagic = 0x5E;
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderWords = 3;

struct Header {
  uint8_t source = 0;
  uint8_t destination = 0;
  uint32_t frame = 0;
  uint16_t tile = 0;
  uint16_t length = 0;  // payload words
  friend bool operator==(const Header& a, const Header& b) {
    return a.source == b.source && a.destination == b.destination && a.frame == b.frame &&
           a.tile == b.tile && a.length == b.length;
  }
};

// Bytes per link word at a channel width (8 -> 4, 12 -> 6, 16 -> 8).
constexpr unsigned word_bytes(unsigned width) { return width / 2; }

// zlib crc32 over n words of word_bytes(width) bytes each, least significant byte first.
uint32_t crc(const uint64_t* words, size_t n, unsigned width);

// Header + payload + CRC trailer.
std::vector<uint64_t> build(const Header& h, const uint64_t* payload, size_t n, unsigned width);
inline std::vector<uint64_t> build(const Header& h, const std::vector<uint64_t>& payload,
                                   unsigned width) {
  return build(h, payload.data(), payload.size(), width);
}

enum class Error { kNone, kTruncated, kTooLong, kBadHeader, kBadCrc };
const char* error_name(Error e);

struct Parsed {
  Error error = Error::kNone;
  Header header;
  std::vector<uint64_t> payload;
};

// Checks a received packet (its words up to and including the tlast word) the way the
// receiver does: fewer words than a header and a trailer first (kTruncated), then the
// header words and magic/version (kBadHeader), then the word count against the length
// field (kTruncated / kTooLong), then the CRC (kBadCrc).
// Destination and length-versus-configured checks belong to the board (see golden_board.h).
Parsed parse(const uint64_t* words, size_t n, unsigned width);
inline Parsed parse(const std::vector<uint64_t>& words, unsigned width) {
  return parse(words.data(), words.size(), width);
}

}  // namespace sepia::packet
