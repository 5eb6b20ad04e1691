// Board models by name: a cluster asks for each board's model by its fidelity, and a user
// binds their own by registering a maker under a new name (README: "Binding your own
// board model"). "model" (BoardModel) and "rtl" (BoardRtl) are built in.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "board.h"
#include "board_rtl.h"

namespace sepia {

// What every maker is given.
struct BoardSpec {
  int id = 0;  // the board's network endpoint (and NODE register)
  BoardTiming timing;
  BoardTrace trace;  // rtl: its waveforms, if any (others ignore it)
  // The operators the run's frames use, bit k for golden::BlendOp k (rtl: picks the
  // build; others ignore it).
  uint32_t ops = BoardDriver::build_ops(BoardBuild::kOver);
};
using BoardMaker = std::function<std::unique_ptr<Board>(const char* name, const BoardSpec&)>;

// Adds (or replaces) the maker of `fidelity`. Call before the cluster is built.
void register_board_model(const std::string& fidelity, BoardMaker make);
// The board of `fidelity`; std::invalid_argument naming the known ones if none is registered.
std::unique_ptr<Board> make_board(const std::string& fidelity, const char* name,
                                  const BoardSpec& spec);
std::vector<std::string> board_models();  // the registered names, sorted

}  // namespace sepia
