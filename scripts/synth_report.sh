#!/usr/bin/env bash
# Synthesizes the board top (rtl/sepia_board_top.v) with yosys for a Xilinx 7-series part
# (synth_xilinx -family xc7) at each channel width and prints LUT, FF, DSP and BRAM counts
# as a table; with a path argument it also writes them there as CSV.
#   scripts/synth_report.sh [out.csv] [widths...]     (default widths: 8 12 16)
# LUT counts every LUT a slice spends: logic LUT1..LUT6, shift registers (SRL16E/SRLC32E)
# and distributed RAM (RAM32M/RAM64M: 4, RAM*X1D: 2, RAM*X1S: 1); FF counts FD* cells;
# BRAM counts 18 Kb blocks (RAMB36E1 = 2). Logs go to $SYNTH_DIR (default a temp dir,
# removed after a successful run).
set -euo pipefail
cd "$(dirname "$0")/.."
csv=${1:-}
shift || true
widths=${*:-8 12 16}
if [ -n "${SYNTH_DIR:-}" ]; then
  dir=$SYNTH_DIR
else
  dir=$(mktemp -d)
  trap 'rc=$?; [ "$rc" -eq 0 ] && rm -rf "$dir"; exit "$rc"' EXIT  # kept when yosys fails
fi
mkdir -p "$dir"
# the board's file list (rtl/sepia_board.f: one file a line, relative to rtl/, "//" comments)
sources=$(sed -e 's|//.*||' -e 's/[[:space:]]//g' -e '/^$/d' -e "s|^|$PWD/rtl/|" rtl/sepia_board.f | tr '\n' ' ')
rows=()
for w in $widths; do
  sed -e "s|@WIDTH@|$w|" -e "s|@SOURCES@|$sources|" rtl/synth/synth_board.ys.in > "$dir/board_w$w.ys"
  if ! yosys -q -l "$dir/board_w$w.log" -s "$dir/board_w$w.ys" > /dev/null 2>&1; then
    echo "synth_report: yosys failed for width $w, see $dir/board_w$w.log" >&2
    exit 1
  fi
  # the cell counts of the last statistics block
  row=$(awk -v w="$w" '
    /Printing statistics/ { delete n }
    $1 ~ /^(LUT[1-6]|FD[RSCP]E|DSP48E1|RAMB18E1|RAMB36E1|SRL16E|SRLC32E|RAM(32|64|128|256)(M|X1D|X1S))$/ && $2 ~ /^[0-9]+$/ { n[$1] = $2 }
    END {
      lut = n["LUT1"] + n["LUT2"] + n["LUT3"] + n["LUT4"] + n["LUT5"] + n["LUT6"] + n["SRL16E"] + n["SRLC32E"]
      for (k in n) {
        if (k ~ /^RAM.*M$/) lut += 4 * n[k]
        else if (k ~ /X1D$/) lut += 2 * n[k]
        else if (k ~ /X1S$/) lut += n[k]
      }
      ff = n["FDRE"] + n["FDSE"] + n["FDCE"] + n["FDPE"]
      printf "%s,%d,%d,%d,%d\n", w, lut, ff, n["DSP48E1"], n["RAMB18E1"] + 2 * n["RAMB36E1"]
    }' "$dir/board_w$w.log")
  rows+=("$row")
done
printf '%-6s %8s %8s %5s %6s\n' width LUT FF DSP BRAM18
for r in "${rows[@]}"; do
  IFS=, read -r w lut ff dsp bram <<< "$r"
  printf '%-6s %8s %8s %5s %6s\n' "$w" "$lut" "$ff" "$dsp" "$bram"
done
if [ -n "$csv" ]; then
  { echo "width,lut,ff,dsp,bram18"; printf '%s\n' "${rows[@]}"; } > "$csv"
  echo "wrote $csv"
fi
