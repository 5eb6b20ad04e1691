// The Sepia-2 network packet, modeled on ServerNet-II: the golden model of the link that
// rtl/sepia_net_tx.v builds and rtl/sepia_net_rx.v checks.
//
// A packet is a sequence of link words, each one pixel wide (4 * channel width bits: 32 for
// 8-bit channels; header and CRC words use the low 32 bits, the rest zero):
//   word 0  header 0: magic 0x5E [31:24] | source node [23:16] | destination node [15:8] |
//           version 2 [7:0]
//   word 1  header 1: sequence number [31:24] | frame id, its low 24 bits [23:0]
//           (version 1 had the frame id's 32 bits here and no sequence number; the header
//           stays 3 words, so packets and their link time did not grow)
//   word 2  header 2: tile id [31:16] | payload length in words (pixels) [15:0]
//   words 3 .. 3+length-1: payload, one premultiplied RGBA pixel a word
//   last    trailer: CRC-32 (zlib's crc32(): reflected 0xEDB88320, init and final xor
//           0xFFFFFFFF) over the header and payload words, each word's bytes taken
//           least significant first; tlast marks this word.
// A receiver drops (and counts) a packet whose CRC, magic, version, destination or length
// field is wrong, or whose tlast comes early (truncated) or late (too long).
// Sequence number: the transmitter's count of packets sent, mod 256 (rtl/sepia_net_tx.v
// stamps it); a resend (the host driver's, after a NACK or a timeout) carries the same one.
// Answers (ServerNet-II's ACK/NACK): the receiver answers every packet it finishes, ACK(seq)
// for a good one, NACK for a dropped one, carrying the sequence field as it arrived (maybe
// damaged; 0 if the packet ended before word 1). A good packet equal in source, seq, frame
// and tile to the last one accepted is a resend whose ACK was lost: a duplicate, dropped,
// counted and ACKed again. The answer is a sideband of the link (rtl/sepia_board_top.v's
// net_rx_ans_*); on the links it costs an answer packet's time: a header and a CRC word.
// A packet carries its frame id's low 24 bits; the receiver takes the id nearest its own
// configured frame with those bits (rtl/sepia_board_top.v), so ids wrap as before, and a
// tile more than 2^23 frames stale would be mistaken (155 hours at 30 frames/s).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sepia::packet {

constexpr uint32_t kMagic = 0x5E;
constexpr uint32_t kVersion = 2;
constexpr size_t kHeaderWords = 3;
constexpr unsigned kSeqBits = 8;
constexpr unsigned kFrameBits = 24;  // of the frame id, on the wire
constexpr uint32_t kFrameMask = (uint32_t{1} << kFrameBits) - 1;

struct Header {
  uint8_t source = 0;
  uint8_t destination = 0;
  uint32_t frame = 0;
  uint16_t tile = 0;
  uint16_t length = 0;  // payload words
  uint8_t seq = 0;      // sequence number
  friend bool operator==(const Header& a, const Header& b) {
    return a.source == b.source && a.destination == b.destination && a.frame == b.frame &&
           a.tile == b.tile && a.length == b.length && a.seq == b.seq;
  }
};

// Bytes per link word at a channel width (8 -> 4, 12 -> 6, 16 -> 8).
constexpr unsigned word_bytes(unsigned width) { return width / 2; }

// zlib crc32 over n words of word_bytes(width) bytes each, least significant byte first.
uint32_t crc(const uint64_t* words, size_t n, unsigned width);

// Header + payload + CRC trailer. The frame id goes out as its low 24 bits (parse gives
// those back).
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
