// The board's host-side address map: what a host driver writes through a board's TLM-2.0
// target socket (Board::host), and the register file that decodes it. Every board model
// shares this decode (Board::b_transport), so every fidelity level answers a transaction
// alike.
//
//   address                          what                               access
//   kCsrBase + 4 * csr::k*           the CSRs at rtl/sepia_csr.v's       32-bit words
//                                    addresses (drivers/board_driver.h)
//   kTileTableBase + 4 * id          the frame's tile table: a word a     writes, bursts
//                                    tile id (pixels, in-network, local)
//   kLocalTileBase + id * kStride    the local-tile DMA port: the tile's  writes, 4 bytes a
//                                    pixels (premultiplied RGBA8)         pixel
//
// A depth frame (OP = depth and TILE_WORDS = 2 x a square: FrameConfig::depth) DMAs two
// words a pixel, its colour then its depth word (tile.h payload_words).
//
// CSR fields are rtl/sepia_csr.v's, widened where a cluster of up to 65535 endpoints needs
// it: NODE holds the board's endpoint in [15:0] and the next hop in [31:16] (the RTL has 8
// bits each; BoardRtl gives it the low bytes). The RTL needs only the tile counts; the
// SystemC boards take tiles by (frame, id), so the host also writes the tile table.
// CTRL.start commits the frame; a DMA tile belongs to the frame last started.
//
// Responses: an address no register or window decodes is TLM_ADDRESS_ERROR_RESPONSE; a
// read of a write-only window, or a write of a read-only register,
// TLM_COMMAND_ERROR_RESPONSE; a CSR access that is not one aligned 32-bit word, or a DMA
// whose length is not the tile's pixels, TLM_BURST_ERROR_RESPONSE; byte enables,
// TLM_BYTE_ENABLE_ERROR_RESPONSE; a frame that does not hold together at CTRL.start, or a
// DMA tile the started frame does not expect (no frame started, an id out of range or not
// local), TLM_GENERIC_ERROR_RESPONSE, and the board drops it.
#pragma once

#include <cstdint>
#include <string>
#include <tlm>
#include <vector>

#include "board_driver.h"
#include "tile.h"

namespace sepia::regs {

constexpr uint64_t kCsrBase = 0;
constexpr unsigned kCsrCount = csr::kFramesDone + 1;
constexpr uint64_t kTileTableBase = 0x10000;
constexpr uint64_t kTileTableWords = 0x10000;  // tile ids are 16 bits
constexpr uint64_t kLocalTileBase = 0x100000000;
constexpr uint64_t kLocalTileStride = 0x10000;                    // up to 16384 pixels a tile
constexpr uint32_t kTableNet = 1u << 16, kTableLocal = 1u << 17;  // [15:0]: pixels

constexpr uint64_t csr_addr(unsigned reg) { return kCsrBase + 4 * uint64_t{reg}; }
constexpr uint64_t local_tile_addr(int tile_id) {
  return kLocalTileBase + static_cast<uint64_t>(tile_id) * kLocalTileStride;
}

// One write of the host driver: a 32-bit CSR, or a burst of words.
struct Write {
  uint64_t addr = 0;
  std::vector<uint32_t> words;
};
// The writes that configure a frame, in order: the tile table, then the CSRs as
// BoardDriver::configure_frame writes them, CTRL.start last.
std::vector<Write> frame_writes(const FrameConfig& cfg);

// The board's side: a register file that decodes transactions into frames.
class RegisterFile {
 public:
  // `bits`: the board's channel width. A DMA pixel is a 32-bit word at 8 bits, a 64-bit
  // one (tile.h's packing) at 12 and 16 (dma_bytes_per_pixel).
  explicit RegisterFile(int node, unsigned bits = 8) : node_(node), bits_(bits) {}
  static unsigned dma_bytes_per_pixel(unsigned bits) { return bits == 8 ? 4 : 8; }

  struct Result {
    tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
    std::string error;       // why, when status is not OK
    FrameConfigPtr started;  // CTRL.start: the frame committed
    TilePtr local_tile;      // a DMA write: the tile, of the frame last started
  };
  Result transport(tlm::tlm_generic_payload& p);
  void frame_done() { ++frames_done_; }

 private:
  Result start();
  Result csr(tlm::tlm_generic_payload& p, unsigned reg);
  Result dma(tlm::tlm_generic_payload& p, int tile_id);

  int node_;
  unsigned bits_;
  uint32_t csr_[kCsrCount] = {};
  std::vector<uint32_t> table_;
  FrameConfigPtr current_;  // the frame last started
  uint32_t frames_done_ = 0;
};

}  // namespace sepia::regs
