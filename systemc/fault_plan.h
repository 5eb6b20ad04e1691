// Faults on the links, decided as pure functions of (seed, what, source, destination,
// frame, tile, attempt): never of event order or timing, so every fidelity level (and every
// thread count) sees the same faults for the same --seed.
//
// A packet of `bits` bits on a link with bit error rate `link_ber` gets each bit flipped
// independently with that probability (the flips' positions are drawn by geometric skips,
// so a clean packet costs one draw); `drop` is the probability it is lost whole (it never
// arrives: the sender's timeout catches it).
#pragma once

#include <cstdint>
#include <string>
#include <systemc>
#include <vector>

namespace sepia {

struct FaultConfig {
  uint64_t seed = 1;
  double link_ber = 0;  // per bit, on every link a packet crosses (once end to end)
  double drop = 0;      // per packet
  // Resends of one packet before the transmitter gives it up (the tile is then lost).
  int max_retries = 8;
  // A packet not answered this long after it started is resent (ServerNet-II's
  // transaction timeout; well above a 32x32 tile's 33 us on a 125 MB/s link).
  sc_core::sc_time ack_timeout = sc_core::sc_time(100, sc_core::SC_US);
  bool active() const { return link_ber > 0 || drop > 0; }
};

struct LinkFault {
  bool dropped = false;
  std::vector<uint64_t> flipped_bits;  // ascending bit positions on the wire (apply_flips)
};

// What one attempt of a data packet suffers.
LinkFault link_fault(const FaultConfig& f, int src, int dst, int frame, int tile, int attempt,
                     uint64_t bits);
// What the answer (ACK or NACK) to that attempt suffers on its way back from the receiver
// `src` to the sender `dst`: lost with --drop, damaged with --link-ber over its `bits`. The
// sender's interface drops a damaged answer (its CRC), so either way the sender times out.
LinkFault answer_fault(const FaultConfig& f, int src, int dst, int frame, int tile, int attempt,
                       uint64_t bits);

// Flips the bits in a packet's link words of word_bits bits each (4W at channel width W):
// bit b is bit b % word_bits of word b / word_bits.
void apply_flips(std::vector<uint64_t>& words, const std::vector<uint64_t>& bits,
                 unsigned word_bits);

// The delivery counts of a frame (or of a run): what the transmitters' retry loop did.
struct DeliveryCounts {
  uint64_t packets = 0;     // data packets delivered (each once)
  uint64_t attempts = 0;    // data packets put on the links, resends included
  uint64_t retries = 0;     // resends (after a NACK or a timeout)
  uint64_t crc_errors = 0;  // damaged packets the receiver's check rejected (NACKed)
  uint64_t timeouts = 0;    // attempts never answered (the packet was lost)
  uint64_t failovers = 0;   // paths moved to the other fabric
  uint64_t lost_tiles = 0;  // packets given up after max_retries
  uint64_t acks = 0;        // ACK and NACK packets sent back
  uint64_t nacks = 0;       // of them NACKs
  uint64_t duplicates = 0;  // resends of a packet already accepted (its ACK lost): ACKed again
  uint64_t acks_lost = 0;   // ACKs lost or damaged on the way back (the sender timed out)
  uint64_t nacks_lost = 0;  // NACKs likewise
  DeliveryCounts& operator+=(const DeliveryCounts& o) {
    packets += o.packets;
    attempts += o.attempts;
    retries += o.retries;
    crc_errors += o.crc_errors;
    timeouts += o.timeouts;
    failovers += o.failovers;
    lost_tiles += o.lost_tiles;
    acks += o.acks;
    nacks += o.nacks;
    duplicates += o.duplicates;
    acks_lost += o.acks_lost;
    nacks_lost += o.nacks_lost;
    return *this;
  }
  friend bool operator==(const DeliveryCounts& a, const DeliveryCounts& b) {
    return a.packets == b.packets && a.attempts == b.attempts && a.retries == b.retries &&
           a.crc_errors == b.crc_errors && a.timeouts == b.timeouts && a.failovers == b.failovers &&
           a.lost_tiles == b.lost_tiles && a.acks == b.acks && a.nacks == b.nacks &&
           a.duplicates == b.duplicates && a.acks_lost == b.acks_lost &&
           a.nacks_lost == b.nacks_lost;
  }
};

// A component that breaks at a frame (--fail, --stall).
struct Failure {
  enum Kind {
    kBoardFail,   // board N dies at frame F: frames from F are remapped around it (degraded)
    kBoardStall,  // board N stops answering at frame F: its frames never end (the watchdog)
    kFabric,      // fabric X or Y dies at frame F: every path on it fails over
    kSwitch,      // a crossbar of one fabric dies (its level and word, network.h's names)
    kLink,        // endpoint E's link to its leaf switch on one fabric (a chain: cable E)
  };
  Kind kind = kBoardFail;
  int index = 0;   // the board, the switch's word, the link's endpoint
  int frame = 0;   // from this frame on (the frame a packet belongs to)
  int fabric = 0;  // 0 X, 1 Y
  int level = 0;   // a switch's level, 0 the leaves
  int tiles = 0;   // kBoardStall: packets of frame F the board sends before it stops
};

// Parses one --fail / --stall value; false with *error naming what is wrong. --fail takes
// board:N@F, fabric:X@F (or Y), switch:[X.|Y.]L<level>.<word>@F, link:[X.|Y.]<endpoint>@F;
// --stall takes board:N@F or board:N@F.T (in frame F, after sending T packets of it).
bool parse_failure(const std::string& spec, Failure::Kind kind, Failure* out, std::string* error);

// The boards failed (kBoardFail) at or before `frame`, ascending.
std::vector<int> failed_boards(const std::vector<Failure>& failures, int frame);

}  // namespace sepia
