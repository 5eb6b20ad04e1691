#include "board_regs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "golden_blend.h"

namespace sepia::regs {

std::vector<Write> frame_writes(const FrameConfig& cfg) {
  std::vector<Write> w;
  const size_t ids = cfg.tile_pixels ? cfg.tile_pixels->size() : 0;
  Write table{kTileTableBase, std::vector<uint32_t>(ids)};
  for (size_t i = 0; i < ids; ++i) table.words[i] = static_cast<uint32_t>((*cfg.tile_pixels)[i]);
  for (int t : cfg.net_tiles) table.words.at(static_cast<size_t>(t)) |= kTableNet;
  for (int t : cfg.local_tiles) table.words.at(static_cast<size_t>(t)) |= kTableLocal;
  if (ids) w.push_back(std::move(table));
  auto reg = [&](unsigned r, uint32_t v) { w.push_back(Write{csr_addr(r), {v}}); };
  reg(csr::kOp, static_cast<uint32_t>(cfg.op) | (cfg.local_front ? 0x100u : 0u));
  reg(csr::kNode, static_cast<uint32_t>(cfg.node & 0xffff) |
                      (static_cast<uint32_t>(cfg.next_hop & 0xffff) << 16));
  reg(csr::kFrame, static_cast<uint32_t>(cfg.frame));
  // A depth frame's tile is two words a pixel (its colour and its depth).
  reg(csr::kTileWords, static_cast<uint32_t>((cfg.depth ? 2 : 1) * cfg.tile_size * cfg.tile_size));
  reg(csr::kTileIds, static_cast<uint32_t>(ids));
  reg(csr::kTileCount, static_cast<uint32_t>(cfg.net_tiles.size()) |
                           (static_cast<uint32_t>(cfg.local_tiles.size()) << 16));
  reg(csr::kCtrl, csr::kCtrlStart);
  return w;
}

namespace {

RegisterFile::Result fail(tlm::tlm_response_status s, std::string why) {
  RegisterFile::Result r;
  r.status = s;
  r.error = std::move(why);
  return r;
}

}  // namespace

RegisterFile::Result RegisterFile::transport(tlm::tlm_generic_payload& p) {
  const uint64_t a = p.get_address();
  if (p.get_byte_enable_ptr()) {
    return fail(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE, "byte enables are not supported");
  }
  if (p.get_streaming_width() < p.get_data_length()) {
    return fail(tlm::TLM_BURST_ERROR_RESPONSE, "streaming bursts are not supported");
  }
  if (a < kCsrBase + 4 * kCsrCount) {
    if ((a - kCsrBase) % 4) return fail(tlm::TLM_ADDRESS_ERROR_RESPONSE, "unaligned CSR address");
    return csr(p, static_cast<unsigned>((a - kCsrBase) / 4));
  }
  if (a >= kTileTableBase && a < kTileTableBase + 4 * kTileTableWords) {
    if (!p.is_write()) return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, "the tile table is write-only");
    const uint64_t first = (a - kTileTableBase) / 4, n = p.get_data_length() / 4;
    if ((a - kTileTableBase) % 4 || p.get_data_length() % 4 || first + n > kTileTableWords) {
      return fail(tlm::TLM_BURST_ERROR_RESPONSE, "tile table writes are whole words inside it");
    }
    if (table_.size() < first + n) table_.resize(first + n);
    std::memcpy(table_.data() + first, p.get_data_ptr(), 4 * n);
    return {};
  }
  if (a >= kLocalTileBase && (a - kLocalTileBase) % kLocalTileStride == 0 &&
      (a - kLocalTileBase) / kLocalTileStride < kTileTableWords) {
    return dma(p, static_cast<int>((a - kLocalTileBase) / kLocalTileStride));
  }
  return fail(tlm::TLM_ADDRESS_ERROR_RESPONSE, "no register or window at this address");
}

RegisterFile::Result RegisterFile::csr(tlm::tlm_generic_payload& p, unsigned reg) {
  // The RTL's status and counters are BoardDriver::status()'s, not the socket's.
  if (reg >= csr::kStatus && reg < csr::kFramesDone) {
    return fail(tlm::TLM_ADDRESS_ERROR_RESPONSE, "CSR " + std::to_string(reg) + " is not mapped");
  }
  if (p.get_data_length() != 4) {
    return fail(tlm::TLM_BURST_ERROR_RESPONSE, "a CSR access is one 32-bit word");
  }
  uint32_t v = 0;
  if (p.is_read()) {
    v = reg == csr::kFramesDone ? frames_done_ : reg == csr::kCtrl ? 0 : csr_[reg];
    std::memcpy(p.get_data_ptr(), &v, 4);
    return {};
  }
  if (!p.is_write())
    return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, "ignore commands are not supported");
  if (reg == csr::kFramesDone)
    return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, "FRAMES_DONE is read-only");
  std::memcpy(&v, p.get_data_ptr(), 4);
  if (reg != csr::kCtrl) {
    csr_[reg] = v;
    return {};
  }
  if (v != csr::kCtrlStart) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "CTRL: only start is modeled");
  }
  return start();
}

RegisterFile::Result RegisterFile::start() {
  auto c = std::make_shared<FrameConfig>();
  const uint32_t op = csr_[csr::kOp];
  if ((op & 0xff) >= golden::kBlendOpCount) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE,
                "OP: code " + std::to_string(op & 0xff) + " is no operator (0.." +
                    std::to_string(golden::kBlendOpCount - 1) + ", golden::BlendOp)");
  }
  c->op = static_cast<golden::BlendOp>(op & 0xff);
  c->local_front = op & 0x100;
  c->node = static_cast<int>(csr_[csr::kNode] & 0xffff);
  c->next_hop = static_cast<int>(csr_[csr::kNode] >> 16);
  if (c->node != node_) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE,
                "NODE: a frame for board " + std::to_string(c->node) + ", not this one");
  }
  c->frame = static_cast<int>(csr_[csr::kFrame]);
  const uint32_t words = csr_[csr::kTileWords];
  // A square tile's pixels, or with the depth operator twice that (2 n^2 is no square): a
  // depth frame, two words a pixel.
  const auto square = [](uint32_t n) {
    const auto e = static_cast<uint32_t>(std::lround(std::sqrt(static_cast<double>(n))));
    return e * e == n ? static_cast<int>(e) : 0;
  };
  c->depth = c->op == golden::BlendOp::kDepth && words % 2 == 0 && square(words) == 0 &&
             square(words / 2) > 0;
  c->tile_size = square(c->depth ? words / 2 : words);
  if (words == 0 || c->tile_size == 0 || words > kLocalTileStride / 4) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE,
                "TILE_WORDS: " + std::to_string(words) +
                    " is not a square tile (or, with op depth, twice one) of the port's size");
  }
  const uint32_t ids = csr_[csr::kTileIds];
  if (ids > table_.size()) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "TILE_IDS: more ids than the tile table holds");
  }
  auto pixels = std::make_shared<std::vector<int>>(ids);
  for (uint32_t i = 0; i < ids; ++i) {
    const uint32_t e = table_[i];
    (*pixels)[i] = static_cast<int>(e & 0xffff);
    if ((e & 0xffff) > words) {
      return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "tile table: a tile larger than TILE_WORDS");
    }
    if (e & kTableNet) c->net_tiles.push_back(static_cast<int>(i));
    if (e & kTableLocal) c->local_tiles.push_back(static_cast<int>(i));
  }
  const uint32_t count = csr_[csr::kTileCount];
  if (c->net_tiles.size() != (count & 0xffff) || c->local_tiles.size() != (count >> 16)) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "TILE_COUNT disagrees with the tile table");
  }
  c->tile_pixels = std::move(pixels);
  current_ = c;
  Result r;
  r.started = std::move(c);
  return r;
}

RegisterFile::Result RegisterFile::dma(tlm::tlm_generic_payload& p, int tile_id) {
  if (!p.is_write()) return fail(tlm::TLM_COMMAND_ERROR_RESPONSE, "the DMA port is write-only");
  if (!current_) return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "DMA tile before any frame started");
  const FrameConfig& c = *current_;
  if (tile_id >= static_cast<int>(c.tile_pixels->size()) ||
      !std::binary_search(c.local_tiles.begin(), c.local_tiles.end(), tile_id)) {
    return fail(tlm::TLM_GENERIC_ERROR_RESPONSE, "DMA tile " + std::to_string(tile_id) +
                                                     " is not a local tile of frame " +
                                                     std::to_string(c.frame));
  }
  const size_t n = static_cast<size_t>((*c.tile_pixels)[static_cast<size_t>(tile_id)]);
  const size_t nw = c.depth ? 2 * n : n;  // a depth frame: a colour and a depth word a pixel
  const unsigned bpp = dma_bytes_per_pixel(bits_);
  if (p.get_data_length() != bpp * nw) {
    return fail(tlm::TLM_BURST_ERROR_RESPONSE,
                "DMA tile " + std::to_string(tile_id) + ": length is not its pixels");
  }
  auto t = std::make_shared<Tile>();
  t->frame = c.frame;
  t->tile_id = tile_id;
  t->bits = bits_;
  std::vector<uint64_t> words(nw);
  if (bpp == sizeof(uint64_t)) {
    std::memcpy(words.data(), p.get_data_ptr(), bpp * nw);
  } else {
    std::vector<uint32_t> w(nw);
    std::memcpy(w.data(), p.get_data_ptr(), bpp * nw);
    std::copy(w.begin(), w.end(), words.begin());
  }
  set_payload_words(*t, words, c.depth);
  Result r;
  r.local_tile = std::move(t);
  return r;
}

}  // namespace sepia::regs
