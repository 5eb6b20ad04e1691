#!/usr/bin/env bash
# The cost of waveform tracing, measured in one go on one scene (the layers scene, 8
# nodes at rtl, 8 frames of 512x512): no trace; board 1 on the traced model with nothing dumped (a window
# past the last frame); board 1 dumped for every frame. Prints the SystemC run's wall time
# of each, the median of 3 runs, and its ratio to the untraced run.
#
#   scripts/trace_cost.sh [BUILD_DIR] [OUT]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-$BUILD/trace_cost}
SIM=$BUILD/sepia-sim
. "$(dirname "$0")/report_json.sh"
need_built trace_cost.sh "$SIM"
mkdir -p "$OUT"
ARGS=(--scene layers --nodes 8 --frames 8 --image 512x512 --fidelity rtl --quiet)

median_wall() {  # median over 3 runs of sim_wall_seconds, args: label extra-args...
  local label=$1; shift
  local walls=()
  for i in 1 2 3; do
    "$SIM" "${ARGS[@]}" --out "$OUT/$label" "$@" > "$OUT/$label.log" 2>&1 ||
      { echo "trace_cost.sh: $label run failed, see $OUT/$label.log" >&2; exit 1; }
    walls+=("$(report_scalar "$OUT/$label/report.json" sim_wall_seconds)")
  done
  printf "%s\n" "${walls[@]}" | sort -g | sed -n 2p
}

base=$(median_wall untraced)
idle=$(median_wall traced_model_idle --trace "$OUT/idle.fst" --trace-boards 1 --trace-frames 1000:1000)
full=$(median_wall traced_all_frames --trace "$OUT/full.fst" --trace-boards 1)
size=$(du -k "$OUT/full.fst" | cut -f1)
echo "| run | SystemC wall (s, median of 3) | vs untraced |"
echo "| --- | ---: | ---: |"
awk -v b="$base" -v i="$idle" -v f="$full" 'BEGIN {
  printf "| no trace | %.3f | 1.00 |\n", b
  printf "| board 1 on the traced model, nothing dumped | %.3f | %.2f |\n", i, i / b
  printf "| board 1 dumped, every frame | %.3f | %.2f |\n", f, f / b }'
echo "(trace of board 1, 8 frames: ${size} KiB)"
