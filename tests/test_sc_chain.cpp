// The SystemC daisy chain of Verilated boards: every frame equals the golden composition,
// whatever the quantum. One SystemC simulation per test case (ctest runs each case in its
// own process).
#include <catch2/catch.hpp>

#include "chain_top.h"
#include "golden_compose.h"
#include "layer_scene.h"

using namespace sepia;

namespace {

void run_chain(int nodes, int frames, uint64_t quantum) {
  const int w = 67, h = 45;  // not multiples of the tile: edge tiles are clipped
  const auto layers = make_layer_scene(nodes, w, h);
  std::vector<std::vector<ImageRgba8>> node_frames;
  for (const auto& l : layers) node_frames.emplace_back(static_cast<size_t>(frames), l);
  ChainConfig cfg;
  cfg.frames = frames;
  cfg.grid = TileGrid{w, h, 16};
  cfg.board.quantum_cycles = quantum;
  ChainTop top("top", node_frames, cfg);
  sc_core::sc_start(sc_core::sc_time(10, sc_core::SC_SEC));
  REQUIRE(top.display().complete());
  const ImageRgba8 golden = compose_front_to_back(layers);
  for (const auto& img : top.display().frames()) CHECK(img.px == golden.px);
  uint64_t cycles = 0;
  for (const auto& b : top.boards()) {
    cycles += b->cycles();
    CHECK(b->handshake_violations() == 0);
  }
  // Each board streams each tile: pixels plus 2 cycles of pipeline latency a tile.
  const uint64_t per_board = static_cast<uint64_t>(frames) * (w * h + 2 * cfg.grid.count());
  CHECK(cycles == per_board * nodes);
  CHECK(top.display().bad_tiles() == 0);
}

}  // namespace

TEST_CASE("chain of 5 boards, quantum 1: frames equal golden", "[sc]") { run_chain(5, 3, 1); }
TEST_CASE("chain of 5 boards, quantum 4096: frames equal golden", "[sc]") { run_chain(5, 3, 4096); }
TEST_CASE("chain of 1 board: frames equal golden", "[sc]") { run_chain(1, 2, 256); }
