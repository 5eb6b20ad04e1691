#include "fault_plan.h"

#include <algorithm>
#include <cmath>
#include <regex>

namespace sepia {
namespace {

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A small generator seeded from the decision's whole key: the same key, the same draws.
struct KeyRng {
  uint64_t s;
  KeyRng(uint64_t seed, std::initializer_list<int64_t> key) : s(splitmix(seed)) {
    for (int64_t k : key) s = splitmix(s ^ static_cast<uint64_t>(k));
  }
  double uniform() {  // in (0, 1]
    s = splitmix(s);
    return (static_cast<double>(s >> 11) + 1.0) * 0x1.0p-53;
  }
};

}  // namespace

namespace {

LinkFault fault_of(const FaultConfig& f, int what, int src, int dst, int frame, int tile,
                   int attempt, uint64_t bits) {
  LinkFault lf;
  if (!f.active()) return lf;
  KeyRng rng(f.seed, {what, src, dst, frame, tile, attempt});
  if (f.drop > 0 && rng.uniform() <= f.drop) {
    lf.dropped = true;
    return lf;
  }
  if (f.link_ber <= 0) return lf;
  if (f.link_ber >= 1) {
    for (uint64_t b = 0; b < bits; ++b) lf.flipped_bits.push_back(b);
    return lf;
  }
  // Gaps between flipped bits are geometric: skip = floor(log(u) / log(1 - p)).
  const double l1p = std::log1p(-f.link_ber);
  double pos = std::floor(std::log(rng.uniform()) / l1p);
  while (pos < static_cast<double>(bits)) {
    lf.flipped_bits.push_back(static_cast<uint64_t>(pos));
    pos += 1 + std::floor(std::log(rng.uniform()) / l1p);
  }
  return lf;
}

}  // namespace

LinkFault link_fault(const FaultConfig& f, int src, int dst, int frame, int tile, int attempt,
                     uint64_t bits) {
  return fault_of(f, 0 /* data packet */, src, dst, frame, tile, attempt, bits);
}

LinkFault answer_fault(const FaultConfig& f, int src, int dst, int frame, int tile, int attempt,
                       uint64_t bits) {
  return fault_of(f, 1 /* answer */, src, dst, frame, tile, attempt, bits);
}

void apply_flips(std::vector<uint64_t>& words, const std::vector<uint64_t>& bits,
                 unsigned word_bits) {
  for (uint64_t b : bits) {
    const size_t w = static_cast<size_t>(b / word_bits);
    if (w < words.size()) words[w] ^= uint64_t{1} << (b % word_bits);
  }
}

bool parse_failure(const std::string& spec, Failure::Kind kind, Failure* out, std::string* error) {
  const char* flag = kind == Failure::kBoardStall ? "--stall" : "--fail";
  static const std::regex board(R"(board:([0-9]{1,4})@([0-9]{1,7}))");
  static const std::regex board_mid(R"(board:([0-9]{1,4})@([0-9]{1,7})\.([0-9]{1,5}))");
  static const std::regex fabric(R"(fabric:([XY])@([0-9]{1,7}))");
  static const std::regex sw(R"(switch:(?:([XY])\.)?L([0-9]{1,2})\.([0-9]{1,6})@([0-9]{1,7}))");
  static const std::regex link(R"(link:(?:([XY])\.)?([0-9]{1,5})@([0-9]{1,7}))");
  std::smatch m;
  *out = Failure{};
  auto fab = [](const std::ssub_match& s) { return s.matched && s.str() == "Y" ? 1 : 0; };
  if (std::regex_match(spec, m, board)) {
    out->kind = kind;
    out->index = std::stoi(m[1].str());
    out->frame = std::stoi(m[2].str());
    return true;
  }
  if (kind == Failure::kBoardStall && std::regex_match(spec, m, board_mid)) {
    out->kind = kind;
    out->index = std::stoi(m[1].str());
    out->frame = std::stoi(m[2].str());
    out->tiles = std::stoi(m[3].str());
    return true;
  }
  if (kind == Failure::kBoardFail && std::regex_match(spec, m, fabric)) {
    out->kind = Failure::kFabric;
    out->fabric = fab(m[1]);
    out->frame = std::stoi(m[2].str());
    return true;
  }
  if (kind == Failure::kBoardFail && std::regex_match(spec, m, sw)) {
    out->kind = Failure::kSwitch;
    out->fabric = fab(m[1]);
    out->level = std::stoi(m[2].str());
    out->index = std::stoi(m[3].str());
    out->frame = std::stoi(m[4].str());
    return true;
  }
  if (kind == Failure::kBoardFail && std::regex_match(spec, m, link)) {
    out->kind = Failure::kLink;
    out->fabric = fab(m[1]);
    out->index = std::stoi(m[2].str());
    out->frame = std::stoi(m[3].str());
    return true;
  }
  *error = std::string(flag) + " " + spec +
           (kind == Failure::kBoardStall
                ? ": expected board:N@F (board N, from frame F) or board:N@F.T (in frame F, "
                  "after sending T packets of it)"
                : ": expected board:N@F, fabric:X@F (or Y), switch:[X.]L<level>.<word>@F or "
                  "link:[X.]<endpoint>@F (from frame F)");
  return false;
}

std::vector<int> failed_boards(const std::vector<Failure>& failures, int frame) {
  std::vector<int> b;
  for (const Failure& f : failures) {
    if (f.kind == Failure::kBoardFail && f.frame <= frame) b.push_back(f.index);
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

}  // namespace sepia
