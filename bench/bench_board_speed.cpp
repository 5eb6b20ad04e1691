// bench_board_speed: how fast the Verilated board top simulates, with nothing else in the
// loop, for each build of it (drivers/board_driver.h BoardBuild): the bare model (inputs
// idle, clock toggled) and the plain C++ loop streaming tiles through BoardDriver
// (drivers/speed_anchor.h), --repeats rounds of samples of --cycles each, all in one
// process, interleaved, so that the ratios hold under the machine's load. Prints the two
// aims: the plain loop within 1.25x of the bare model, and at least 10 M cycles/s for one board
// running over. (co-sim cycles/s come from sepia-sim's own report, which times the same two
// anchors after its run.) --build full|over samples one build only, for callgrind
// (bench/profile_loop.sh), which also reads the cycles a plain-loop sample clocked.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "board_driver.h"
#include "speed_anchor.h"

int main(int argc, char** argv) {
  CLI::App app{"bench_board_speed: cycles/s of the Verilated board top, bare and in a plain loop"};
  uint64_t cycles = uint64_t{1} << 20;
  int repeats = 7;
  unsigned tile = 16;
  std::string only = "both";
  app.add_option("--cycles", cycles, "Cycles a sample")
      ->check(CLI::Range(uint64_t{1024}, uint64_t{1} << 32));
  app.add_option("--repeats", repeats, "Rounds (medians are printed)")->check(CLI::Range(1, 101));
  app.add_option("--tile", tile, "Tile edge of the plain loop's tiles")->check(CLI::Range(1u, 16u));
  app.add_option("--build", only,
                 "Builds to sample: both (the default, for the aims), or only full or over "
                 "(for callgrind: bench/README.md, \"Profile of the board top\")")
      ->check(CLI::IsMember({"both", "full", "over"}));
  CLI11_PARSE(app, argc, argv);
  using sepia::BoardBuild;
  // Interleaved: every round samples both builds, bare and in the loop, back to back, so
  // that a change in the machine's load hits both sides of each ratio alike; the ratios are
  // the medians of the rounds' ratios.
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::vector<double> bare[2], loop[2], over_vs_full, loop_vs_bare[2];
  uint64_t clocked = 0;
  const BoardBuild builds[2] = {BoardBuild::kFull, BoardBuild::kOver};
  for (int r = 0; r < repeats; ++r) {
    for (int b = 0; b < 2; ++b) {
      if (only != "both" && only != sepia::to_string(builds[b])) continue;
      bare[b].push_back(sepia::bare_cycles_per_second(cycles, 1, builds[b]));
      loop[b].push_back(sepia::plain_loop_cycles_per_second(cycles, tile * tile, 1, builds[b], &clocked));
      loop_vs_bare[b].push_back(loop[b].back() / bare[b].back());
    }
    if (only == "both") over_vs_full.push_back(loop[1].back() / loop[0].back());
  }
  std::printf(
      "bench_board_speed: %d interleaved rounds of %llu cycles a sample, %ux%u tiles; "
      "medians (a plain-loop sample clocks %llu: whole frames)\n",
      repeats, static_cast<unsigned long long>(cycles), tile, tile,
      static_cast<unsigned long long>(clocked));
  std::printf("%-6s %14s %14s %10s\n", "build", "bare M/s", "plain loop M/s", "loop/bare");
  for (int b = 0; b < 2; ++b) {
    if (bare[b].empty()) continue;
    std::printf("%-6s %14.2f %14.2f %10.2f\n", sepia::to_string(builds[b]), median(bare[b]) / 1e6,
                median(loop[b]) / 1e6, median(loop_vs_bare[b]));
  }
  if (bare[1].empty()) return 0;
  const double slow = 1 / median(loop_vs_bare[1]), over_loop = median(loop[1]);
  if (!over_vs_full.empty())
    std::printf("over build vs full, plain loop: %.2fx\n", median(over_vs_full));
  std::printf("aim: plain loop within 1.25x of bare (over build): %.2fx, %s\n", slow,
              slow <= 1.25 ? "met" : "NOT met");
  std::printf("aim: >= 10 M cycles/s for one board running over (plain loop): %.2f M/s, %s\n",
              over_loop / 1e6, over_loop >= 10e6 ? "met" : "NOT met");
  return 0;
}
