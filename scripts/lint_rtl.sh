#!/usr/bin/env bash
# Lints every module in rtl/ with verilator -Wall, each as its own top, twice: as
# synthesized and with the assertions on (-DSEPIA_ASSERT --assert, as every Verilated model
# is built: rtl/sepia_assert.vh). Then yosys reads the board top both ways (read_verilog,
# and read_verilog -sv -DSEPIA_ASSERT, the assertions as $assert cells). Exit non-zero on
# any warning or error.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
for f in rtl/*.v; do
  top=$(basename "$f" .v)
  for defs in "" "-DSEPIA_ASSERT --assert"; do
    # shellcheck disable=SC2086  # defs is a list of flags
    if verilator --lint-only -Wall -Irtl $defs --top-module "$top" rtl/*.v; then
      echo "lint ok: $top${defs:+ ($defs)}"
    else
      echo "lint FAILED: $top${defs:+ ($defs)}" >&2
      status=1
    fi
  done
done
if command -v yosys > /dev/null; then
  for defs in "" "-sv -DSEPIA_ASSERT"; do
    # shellcheck disable=SC2086
    if log=$(yosys -q -p "read_verilog $defs rtl/*.v; hierarchy -check -top sepia_board_top" 2>&1); then
      echo "yosys reads rtl/${defs:+ ($defs)}"
    else
      echo "yosys FAILED on rtl/${defs:+ ($defs)}: $log" >&2
      status=1
    fi
  done
fi
exit $status
