// libFuzzer: the Verilated board (rtl/sepia_board_top.v through drivers/board_driver.h)
// fed arbitrary link words on its network port. The input picks a frame (operator, order,
// tile size 1..8 pixels, ids, the local tiles) and a list of packets, each either raw words
// (any length, any content) or a packet built with fuzzed fields (stale or current frame,
// any tile id, destination, length) and then damaged (bit flips, truncation, extra words).
// The board must:
//   - never hang: quiescent within a bound of cycles once the network side is closed;
//   - never overflow: no receive-slot overflow, no handshake violation (the driver
//     honours the receiver's credits);
//   - never blend a bad packet: the tiles it sends and its counters equal the golden
//     board's (golden/golden_board.h) fed only the packets that are intact, and every
//     damaged packet is counted under the error the receiver's priority gives it.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "board_driver.h"
#include "golden_board.h"
#include "rx_verdict.h"
#include "sepia_packet.h"

using namespace sepia;
using golden::BoardFrameConfig;
using golden::BoardTile;

namespace {

using rx::classify;
using rx::kCrc;
using rx::kGood;
using rx::kHeader;
using rx::Kind;
using rx::kLength;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_board_rx: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  BoardFrameConfig cfg;
  cfg.op = static_cast<golden::BlendOp>(in.ConsumeIntegralInRange<int>(0, 11));
  cfg.local_front = in.ConsumeBool();
  cfg.node = 3;
  cfg.next_hop = 9;
  cfg.frame = 100;
  cfg.tile_words = in.ConsumeIntegralInRange<uint16_t>(1, 8);
  cfg.tile_ids = in.ConsumeIntegralInRange<uint16_t>(1, 8);
  // Local tiles: ascending ids from a mask (the host's DMA is not under test here).
  std::vector<BoardTile> local;
  const uint8_t local_mask = in.ConsumeIntegral<uint8_t>();
  for (uint16_t id = 0; id < cfg.tile_ids; ++id) {
    if (!(local_mask >> id & 1)) continue;
    BoardTile t{cfg.frame, id, std::vector<uint64_t>(cfg.tile_words)};
    for (auto& p : t.px) p = in.ConsumeIntegral<uint32_t>();
    local.push_back(t);
  }
  cfg.local_tiles = static_cast<uint16_t>(local.size());
  // Network tiles: no count known in advance; end_network() closes the stream.
  cfg.net_tiles = 1000;

  std::vector<std::vector<uint32_t>> packets;
  std::vector<BoardTile> good;
  size_t expect[4] = {0, 0, 0, 0};
  size_t dups = 0;
  packet::Header last;
  bool have_last = false;
  const size_t npackets = in.ConsumeIntegralInRange<size_t>(0, 12);
  for (size_t k = 0; k < npackets && in.remaining_bytes() > 0; ++k) {
    std::vector<uint32_t> w;
    if (in.ConsumeBool()) {  // raw words
      const size_t n = in.ConsumeIntegralInRange<size_t>(1, cfg.tile_words + 8u);
      for (size_t i = 0; i < n; ++i) w.push_back(in.ConsumeIntegral<uint32_t>());
    } else {  // a built packet, then damaged
      packet::Header h;
      h.source = 7;
      h.destination =
          in.ConsumeProbability<float>() < 0.9f ? cfg.node : in.ConsumeIntegral<uint8_t>();
      h.frame = cfg.frame - (in.ConsumeProbability<float>() < 0.15f ? 1 : 0);
      h.tile = in.ConsumeIntegralInRange<uint16_t>(0, cfg.tile_ids + 1u);
      h.length = in.ConsumeProbability<float>() < 0.9f
                     ? cfg.tile_words
                     : in.ConsumeIntegralInRange<uint16_t>(0, cfg.tile_words + 3u);
      std::vector<uint64_t> px(h.length);
      for (auto& p : px) p = in.ConsumeIntegral<uint32_t>();
      for (uint64_t x : packet::build(h, px, 8)) w.push_back(static_cast<uint32_t>(x));
      const unsigned flips = in.ConsumeIntegralInRange<unsigned>(0, 3);
      for (unsigned f = 0; f < flips; ++f) {
        const size_t at = in.ConsumeIntegralInRange<size_t>(0, w.size() - 1);
        w[at] ^= 1u << in.ConsumeIntegralInRange<unsigned>(0, 31);
      }
      switch (in.ConsumeIntegralInRange<int>(0, 5)) {
        case 0:  // truncated: tlast early
          w.resize(in.ConsumeIntegralInRange<size_t>(1, w.size()));
          break;
        case 1:  // too long: words before the trailer
          w.insert(w.end() - 1, in.ConsumeIntegralInRange<size_t>(1, 3),
                   in.ConsumeIntegral<uint32_t>());
          break;
        default:
          break;
      }
    }
    const Kind kind = classify(w, cfg);
    if (kind == kGood) {
      const packet::Parsed p = packet::parse(std::vector<uint64_t>(w.begin(), w.end()), 8);
      if (p.error != packet::Error::kNone) finding("classify and packet::parse disagree");
      // A later frame's tile would wait in its slot for a frame this run never starts.
      if (static_cast<int32_t>(p.header.frame - cfg.frame) > 0) continue;
      // A resend of the last packet accepted (source, sequence number, frame, tile): the
      // receiver drops it as a duplicate (and ACKs it) before the aligner sees it.
      if (have_last && p.header.source == last.source && p.header.seq == last.seq &&
          p.header.frame == last.frame && p.header.tile == last.tile) {
        ++dups;
        packets.push_back(std::move(w));
        continue;
      }
      last = p.header;
      have_last = true;
      good.push_back({p.header.frame, p.header.tile, p.payload});
    }
    ++expect[kind];
    packets.push_back(std::move(w));
  }

  // A fresh model for each input, so that a finding replays from its input alone.
  BoardDriver b;
  b.set_tx_auto_credit(true);
  b.configure_frame(cfg);
  for (auto& p : packets) b.push_rx_packet(p);
  for (const auto& t : local)
    b.push_local_tile(t.tile, std::vector<uint32_t>(t.px.begin(), t.px.end()));
  std::vector<BoardTile> out;
  size_t bad_out = 0;
  bool ended = false;
  // Far more than the traffic needs (at most 12 packets of 20 words, 8 local tiles of 8
  // pixels, a few hundred cycles); not quiescent by then is a hang.
  constexpr int kRounds = 64;
  int round = 0;
  for (; round < kRounds; ++round) {
    b.run(256);
    TxPacket p;
    while (b.pop_tx_packet(&p)) {
      const packet::Parsed q =
          packet::parse(std::vector<uint64_t>(p.words.begin(), p.words.end()), 8);
      if (q.error != packet::Error::kNone || q.header.source != cfg.node ||
          q.header.destination != cfg.next_hop || p.destination != cfg.next_hop ||
          q.header.frame != (cfg.frame & packet::kFrameMask) || q.header.length != cfg.tile_words) {
        ++bad_out;
        continue;
      }
      out.push_back({cfg.frame, q.header.tile, q.payload});  // the frame's low 24 bits: checked
    }
    if (!ended && b.rx_pending() == 0) {
      b.run(64);  // the last packet's checks
      b.end_network();
      ended = true;
    }
    if (ended && b.quiescent() && b.tx_packets() == 0) break;
  }
  if (round == kRounds) finding("hang: not quiescent after 64 x 256 cycles");
  const BoardStatus st = b.status();
  if (st.overflows != 0) finding("receive slot overflow");
  if (b.handshake_violations() != 0) finding("handshake violation");
  if (bad_out != 0) finding("a sent packet is malformed");
  if (st.net_in != expect[kGood]) finding("net_in differs from the intact packets");
  if (st.header_errors != expect[kHeader]) finding("header_errors miscounted");
  if (st.length_errors != expect[kLength]) finding("length_errors miscounted");
  if (st.crc_errors != expect[kCrc]) finding("crc_errors miscounted");
  if (st.rx_drops != packets.size() - expect[kGood] - dups) finding("rx_drops miscounted");
  if (st.duplicates != dups) finding("duplicates miscounted");
  // The golden board fed the intact tiles: first with no count (what it takes), then with
  // the count it took, as closing the network side tells the board.
  BoardFrameConfig g = cfg;
  g.net_tiles = 0xffff;
  const auto open = golden::board_frame(g, good, local, 8);
  g.net_tiles = static_cast<uint16_t>(open.counts.blended + open.counts.pass_net);
  const auto want = golden::board_frame(g, good, local, 8);
  if (!want.done) finding("golden board not done (harness)");
  if (!st.frame_done) finding("board frame not done");
  if (out != want.out) finding("tiles sent differ from the golden board's (a bad packet blended?)");
  if (st.blended != want.counts.blended || st.pass_net != want.counts.pass_net ||
      st.pass_local != want.counts.pass_local || st.stale != want.counts.stale ||
      st.net_bad != want.counts.net_bad || st.local_bad != want.counts.local_bad)
    finding("board counters differ from the golden board's");
  return 0;
}
