// A rising edge without the eval at clk 0 before it. Verilator sees a rising edge of clk_i
// at an eval where clk_i is 1 and was 0 at the eval before, which it remembers in the
// model's root under a name of its own: 5.006 (Debian bookworm's) __Vtrigrprev__TOP__clk_i,
// later 5.x __Vtrigprevexpr___TOP__clk_i__0. An eval at clk 0 does two things: it runs the
// input logic (_ico_) for this cycle's inputs, and sets that memory to 0. The edge's eval
// runs the input logic again, first, before anything is clocked; so where no output is
// read between the two evals, setting the memory stands for the first eval, to the same
// state (tests/test_rtl_board_top.cpp compares every byte of it, cycle by cycle). Used by
// drivers/board_driver.cpp and bench/profile_board.cpp.
#pragma once

#include <type_traits>
#include <utility>

namespace sepia {

template <class R, class = void>
struct ClkMemo5006 : std::false_type {};
template <class R>
struct ClkMemo5006<R, std::void_t<decltype(std::declval<R&>().__Vtrigrprev__TOP__clk_i)>>
    : std::true_type {};
template <class R, class = void>
struct ClkMemo5x : std::false_type {};
template <class R>
struct ClkMemo5x<R, std::void_t<decltype(std::declval<R&>().__Vtrigprevexpr___TOP__clk_i__0)>>
    : std::true_type {};

// The model's root R keeps the clock's memory under a name known here.
template <class R>
constexpr bool kClockMemoryKnown = ClkMemo5006<R>::value || ClkMemo5x<R>::value;

// Verilator's memory of clk_i set to 0, as an eval at clk 0 would leave it: the next eval
// with clk_i 1 clocks the rising edge. Only where kClockMemoryKnown<R>.
template <class R>
void forget_clock_high(R* root) {
  static_assert(kClockMemoryKnown<R>, "this Verilator's clock memory is not known");
  if constexpr (ClkMemo5006<R>::value) {
    root->__Vtrigrprev__TOP__clk_i = 0;
  } else {
    root->__Vtrigprevexpr___TOP__clk_i__0 = 0;
  }
}

}  // namespace sepia
