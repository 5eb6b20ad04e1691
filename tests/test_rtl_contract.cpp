// The board's contract, held: every `define of rtl/sepia_defs.vh (the CSR map, the field
// positions and widths, the opcodes, the packet's magic and version) against the C++ that
// names the same value: drivers/board_driver.h csr::, golden/golden_blend.h BlendOp,
// golden/sepia_packet.h, golden/golden_board.h's field types. A value changed on either
// side, a define with no C++ counterpart here, or one of this table's names missing from
// the header fails.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>

#include "board_driver.h"
#include "golden_blend.h"
#include "golden_board.h"
#include "sepia_packet.h"

using namespace sepia;
using golden::BlendOp;

namespace {

// `define NAME VALUE lines: VALUE plain decimal or a sized literal (5'd3, 8'h5E, 4'b1010).
std::map<std::string, uint64_t> read_defines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::map<std::string, uint64_t> d;
  const std::regex def(R"(^\s*`define\s+(\w+)(\s+([^/\s]+))?)");
  const std::regex sized(R"(^(\d+)'([dhb])([0-9a-fA-F_]+)$)");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, def)) continue;
    if (!m[3].matched) continue;  // the include guard
    const std::string name = m[1], value = m[3];
    std::smatch v;
    uint64_t x = 0;
    if (std::regex_match(value, v, sized)) {
      std::string digits = v[3];
      digits.erase(std::remove(digits.begin(), digits.end(), '_'), digits.end());
      const int base = v[2] == "d" ? 10 : v[2] == "h" ? 16 : 2;
      x = std::stoull(digits, nullptr, base);
      const unsigned bits = std::stoul(v[1]);
      if (bits < 64 && x >> bits) throw std::runtime_error(name + ": " + value + " overflows");
    } else if (std::all_of(value.begin(), value.end(), [](char c) { return std::isdigit(c); })) {
      x = std::stoull(value);
    } else {
      throw std::runtime_error(path + ": cannot read the value of " + name + ": " + value);
    }
    if (!d.emplace(name, x).second) throw std::runtime_error(name + " is defined twice");
  }
  return d;
}

// The bits an unsigned value needs.
constexpr unsigned bits_of(uint64_t v) {
  unsigned n = 0;
  for (; v; v >>= 1) ++n;
  return n;
}
constexpr unsigned log2_exact(uint64_t v) { return v && !(v & (v - 1)) ? bits_of(v) - 1 : 99; }

template <class T>
constexpr unsigned bits_in(const T&) {
  return 8 * sizeof(T);
}

// Every define and the C++ value it must equal.
std::map<std::string, uint64_t> cpp_contract() {
  const golden::BoardFrameConfig cfg;
  auto op = [](BlendOp o) { return static_cast<uint64_t>(o); };
  return {
      // field widths
      {"SEPIA_CSR_ADDR_W", csr::kAddrBits},
      {"SEPIA_CSR_DATA_W", csr::kDataBits},
      {"SEPIA_OP_W", bits_of(golden::kBlendOpCount - 1)},
      {"SEPIA_NODE_W", bits_in(cfg.node)},
      {"SEPIA_FRAME_W", bits_in(cfg.frame)},
      {"SEPIA_TILE_W", bits_in(cfg.tile_ids)},
      {"SEPIA_LEN_W", bits_in(cfg.tile_words)},
      {"SEPIA_CREDIT_W", bits_of(csr::kStatusCreditsMask)},
      {"SEPIA_SEQ_W", packet::kSeqBits},
      {"SEPIA_WIRE_FRAME_W", packet::kFrameBits},
      // CSR addresses
      {"SEPIA_CSR_CTRL", csr::kCtrl},
      {"SEPIA_CSR_OP", csr::kOp},
      {"SEPIA_CSR_NODE", csr::kNode},
      {"SEPIA_CSR_FRAME", csr::kFrame},
      {"SEPIA_CSR_TILE_WORDS", csr::kTileWords},
      {"SEPIA_CSR_TILE_IDS", csr::kTileIds},
      {"SEPIA_CSR_TILE_COUNT", csr::kTileCount},
      {"SEPIA_CSR_STATUS", csr::kStatus},
      {"SEPIA_CSR_NET_IN", csr::kNetIn},
      {"SEPIA_CSR_TILES_OUT", csr::kTilesOut},
      {"SEPIA_CSR_CRC_ERRORS", csr::kCrcErrors},
      {"SEPIA_CSR_HEADER_ERRORS", csr::kHeaderErrors},
      {"SEPIA_CSR_LENGTH_ERRORS", csr::kLengthErrors},
      {"SEPIA_CSR_OVERFLOWS", csr::kOverflows},
      {"SEPIA_CSR_RX_DROPS", csr::kRxDrops},
      {"SEPIA_CSR_STALE", csr::kStale},
      {"SEPIA_CSR_NET_BAD", csr::kNetBad},
      {"SEPIA_CSR_LOCAL_BAD", csr::kLocalBad},
      {"SEPIA_CSR_BLENDED", csr::kBlended},
      {"SEPIA_CSR_PASS_NET", csr::kPassNet},
      {"SEPIA_CSR_PASS_LOCAL", csr::kPassLocal},
      {"SEPIA_CSR_TX_STALL_CYCLES", csr::kTxStallCycles},
      {"SEPIA_CSR_CREDIT_WAIT_CYCLES", csr::kCreditWaitCycles},
      {"SEPIA_CSR_CYCLES", csr::kCycles},
      {"SEPIA_CSR_FRAMES_DONE", csr::kFramesDone},
      {"SEPIA_CSR_ACKS_SENT", csr::kAcksSent},
      {"SEPIA_CSR_NACKS_SENT", csr::kNacksSent},
      {"SEPIA_CSR_DUPLICATES", csr::kDuplicates},
      {"SEPIA_CSR_COUNTERS", csr::kCounters},
      // CSR fields
      {"SEPIA_CTRL_START_BIT", log2_exact(csr::kCtrlStart)},
      {"SEPIA_CTRL_NET_END_BIT", log2_exact(csr::kCtrlNetEnd)},
      {"SEPIA_CTRL_CLEAR_BIT", log2_exact(csr::kCtrlClear)},
      {"SEPIA_OP_FRONT_BIT", log2_exact(csr::kOpLocalFront)},
      {"SEPIA_NODE_HOP_LSB", csr::kNodeNextHopShift},
      {"SEPIA_COUNT_LOCAL_LSB", csr::kTileCountLocalShift},
      {"SEPIA_STATUS_ACTIVE_BIT", log2_exact(csr::kStatusActive)},
      {"SEPIA_STATUS_DONE_BIT", log2_exact(csr::kStatusDone)},
      {"SEPIA_STATUS_CREDITS_LSB", csr::kStatusCreditsShift},
      // operators
      {"SEPIA_OP_CLEAR", op(BlendOp::kClear)},
      {"SEPIA_OP_SRC", op(BlendOp::kSrc)},
      {"SEPIA_OP_DST", op(BlendOp::kDst)},
      {"SEPIA_OP_OVER", op(BlendOp::kOver)},
      {"SEPIA_OP_OVER_REVERSE", op(BlendOp::kOverReverse)},
      {"SEPIA_OP_IN", op(BlendOp::kIn)},
      {"SEPIA_OP_IN_REVERSE", op(BlendOp::kInReverse)},
      {"SEPIA_OP_OUT", op(BlendOp::kOut)},
      {"SEPIA_OP_OUT_REVERSE", op(BlendOp::kOutReverse)},
      {"SEPIA_OP_ATOP", op(BlendOp::kAtop)},
      {"SEPIA_OP_ATOP_REVERSE", op(BlendOp::kAtopReverse)},
      {"SEPIA_OP_XOR", op(BlendOp::kXor)},
      {"SEPIA_OP_ADD", op(BlendOp::kAdd)},
      {"SEPIA_OP_SATURATE", op(BlendOp::kSaturate)},
      {"SEPIA_OP_MAX", op(BlendOp::kMax)},
      {"SEPIA_OP_MIN", op(BlendOp::kMin)},
      {"SEPIA_OP_DEPTH", op(BlendOp::kDepth)},
      {"SEPIA_OP_COUNT", golden::kBlendOpCount},
      // packet
      {"SEPIA_PKT_MAGIC", packet::kMagic},
      {"SEPIA_PKT_VERSION", packet::kVersion},
      {"SEPIA_PKT_HEADER_WORDS", packet::kHeaderWords},
  };
}

}  // namespace

TEST_CASE("contract: every define of rtl/sepia_defs.vh equals its C++ constant",
          "[rtl][contract]") {
  const auto vh = read_defines(SEPIA_DEFS_VH);
  const auto cpp = cpp_contract();
  for (const auto& [name, value] : vh) {
    INFO(name << " = " << value << " in rtl/sepia_defs.vh");
    REQUIRE(cpp.count(name) == 1);  // a define the C++ side does not name
    CHECK(cpp.at(name) == value);
  }
  for (const auto& [name, value] : cpp) {
    INFO(name << " (C++ " << value << ")");
    CHECK(vh.count(name) == 1);  // named here, gone from the header
  }
}

TEST_CASE("contract: the opcodes' names, the packet's field types and the counter block",
          "[rtl][contract]") {
  const auto vh = read_defines(SEPIA_DEFS_VH);
  // Each code's name (golden::blend_op_name) is the define's: SEPIA_OP_<NAME> = code.
  for (unsigned code = 0; code < golden::kBlendOpCount; ++code) {
    std::string name = golden::blend_op_name(static_cast<BlendOp>(code));
    for (auto& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    INFO("SEPIA_OP_" << name);
    REQUIRE(vh.count("SEPIA_OP_" + name) == 1);
    CHECK(vh.at("SEPIA_OP_" + name) == code);
  }
  // The packet header's fields are as wide as the configuration's.
  const packet::Header h;
  CHECK(8 * sizeof(h.source) == vh.at("SEPIA_NODE_W"));
  CHECK(8 * sizeof(h.destination) == vh.at("SEPIA_NODE_W"));
  CHECK(8 * sizeof(h.frame) == vh.at("SEPIA_FRAME_W"));
  CHECK(8 * sizeof(h.tile) == vh.at("SEPIA_TILE_W"));
  CHECK(8 * sizeof(h.length) == vh.at("SEPIA_LEN_W"));
  CHECK(8 * sizeof(h.seq) == vh.at("SEPIA_SEQ_W"));
  // The counters are one block from NET_IN, in the order the status struct reads them.
  CHECK(vh.at("SEPIA_CSR_DUPLICATES") + 1 - vh.at("SEPIA_CSR_NET_IN") ==
        vh.at("SEPIA_CSR_COUNTERS"));
  CHECK(vh.at("SEPIA_CSR_NET_IN") == vh.at("SEPIA_CSR_STATUS") + 1);
}

TEST_CASE("contract: the parser reads the literal forms the header may use", "[rtl][contract]") {
  const std::string path = "test_rtl_contract_forms.vh";
  {
    std::ofstream f(path);
    f << "`ifndef X_VH\n`define X_VH\n`define A 12  // c\n`define B 5'd17\n`define C 8'h5E\n"
         "`define D 4'b1010\n`endif\n";
  }
  const auto d = read_defines(path);
  CHECK(d.size() == 4);
  CHECK(d.at("A") == 12);
  CHECK(d.at("B") == 17);
  CHECK(d.at("C") == 0x5E);
  CHECK(d.at("D") == 10);
  {
    std::ofstream f(path);
    f << "`define E 3'd9\n";
  }
  CHECK_THROWS_WITH(read_defines(path), Catch::Contains("overflows"));
  {
    std::ofstream f(path);
    f << "`define F (1 + 2)\n";
  }
  CHECK_THROWS_WITH(read_defines(path), Catch::Contains("cannot read the value of F"));
  std::remove(path.c_str());
}
