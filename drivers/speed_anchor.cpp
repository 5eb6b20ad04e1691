#include "speed_anchor.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <utility>
#include <vector>

#include "sepia_packet.h"

namespace sepia {

namespace {

// One frame's packets and DMA tiles, untimed. Not inlined: bench/profile_loop.sh leaves
// its instructions out of the loop's by this name.
[[gnu::noinline]] void frame_inputs(uint32_t frame, unsigned tile_words,
                                    const std::vector<std::vector<uint64_t>>& net,
                                    const std::vector<std::vector<uint64_t>>& local,
                                    std::vector<std::vector<uint64_t>>* pkts,
                                    std::vector<std::vector<uint64_t>>* tiles) {
  for (size_t t = 0; t < net.size(); ++t) {
    packet::Header h;
    h.destination = 1;
    h.frame = frame;
    h.tile = static_cast<uint16_t>(t);
    h.length = static_cast<uint16_t>(tile_words);
    (*pkts)[t] = packet::build(h, net[t], BoardDriver::kWidth);
    (*tiles)[t] = local[t];
  }
}

}  // namespace

double plain_loop_cycles_per_second(uint64_t cycles, unsigned tile_words, int repeats,
                                    BoardBuild build, uint64_t* clocked) {
  constexpr unsigned kTiles = 16;
  std::mt19937_64 rng(42);
  std::vector<std::vector<uint64_t>> net(kTiles), local(kTiles);
  for (unsigned t = 0; t < kTiles; ++t) {
    for (unsigned i = 0; i < tile_words; ++i) {
      net[t].push_back(rng() & 0xffffffffu);
      local[t].push_back(static_cast<uint32_t>(rng()));
    }
  }
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    BoardDriver board(false, build);
    board.set_tx_auto_credit(true);
    // Only the board's part is timed: the packets (header, payload and zlib's CRC) are the
    // upstream board's or the network model's work, and the DMA tiles the host's, built
    // between the timed spans, in the driver's word type and handed over (moved), as the
    // co-simulation hands them (systemc/board_rtl.cpp).
    using clock = std::chrono::steady_clock;
    clock::duration timed{};
    std::vector<std::vector<uint64_t>> pkts(kTiles), tiles(kTiles);
    const uint64_t c0 = board.cycles();
    for (uint32_t frame = 0; board.cycles() - c0 < cycles; ++frame) {
      frame_inputs(frame, tile_words, net, local, &pkts, &tiles);
      const auto t0 = clock::now();
      golden::BoardFrameConfig cfg;
      cfg.node = 1;
      cfg.next_hop = 2;
      cfg.frame = frame;
      cfg.tile_words = static_cast<uint16_t>(tile_words);
      cfg.tile_ids = kTiles;
      cfg.net_tiles = cfg.local_tiles = kTiles;
      board.configure_frame(cfg);
      for (unsigned t = 0; t < kTiles; ++t) {
        board.push_rx_packet(std::move(pkts[t]));
        board.push_local_tile(static_cast<uint16_t>(t), std::move(tiles[t]));
      }
      while (!board.quiescent()) board.run(1u << 20);
      TxPacket p;
      while (board.pop_tx_packet(&p)) {
      }
      timed += clock::now() - t0;
    }
    const double s = std::chrono::duration<double>(timed).count();
    rates.push_back(s > 0 ? (board.cycles() - c0) / s : 0);
    if (clocked) *clocked = board.cycles() - c0;
  }
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

double bare_cycles_per_second(uint64_t cycles, int repeats, BoardBuild build) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r)
    rates.push_back(BoardDriver::bare_cycles_per_second(build, cycles));
  std::sort(rates.begin(), rates.end());
  return rates[rates.size() / 2];
}

}  // namespace sepia
