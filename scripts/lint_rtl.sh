#!/usr/bin/env bash
# Lints every module of rtl/sepia_board.f (the board's one file list, which must name
# every rtl/*.v) with verilator -Wall, each as its own top, twice: as
# synthesized and with the assertions on (-DSEPIA_ASSERT --assert, as every Verilated model
# is built: rtl/sepia_assert.vh). Then yosys reads the board top both ways (read_verilog,
# and read_verilog -sv -DSEPIA_ASSERT, the assertions as $assert cells). Exit non-zero on
# any warning or error.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
# the file list: one file a line, relative to rtl/, "//" comments
mapfile -t sources < <(sed -e 's|//.*||' -e 's/[[:space:]]//g' -e '/^$/d' -e 's|^|rtl/|' rtl/sepia_board.f)
for f in rtl/*.v; do
  if [[ " ${sources[*]} " != *" $f "* ]]; then
    echo "lint FAILED: $f is not in rtl/sepia_board.f" >&2
    status=1
  fi
done
for f in "${sources[@]}"; do
  top=$(basename "$f" .v)
  for defs in "" "-DSEPIA_ASSERT --assert"; do
    # shellcheck disable=SC2086  # defs is a list of flags
    if verilator --lint-only -Wall -Irtl $defs --top-module "$top" "${sources[@]}"; then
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
    if log=$(yosys -q -p "read_verilog $defs ${sources[*]}; hierarchy -check -top sepia_board_top" 2>&1); then
      echo "yosys reads rtl/${defs:+ ($defs)}"
    else
      echo "yosys FAILED on rtl/${defs:+ ($defs)}: $log" >&2
      status=1
    fi
  done
fi
exit $status
