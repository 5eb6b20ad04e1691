#!/usr/bin/env bash
# The paper's scaling claim, measured: simulated frames/s and frame latency against node
# count, at model level up to 1024 nodes and at rtl level up to 16, for one fixed volume
# (the built-in phantom, 128^3, bricks, switched network, 256x256, 4 frames of an orbit).
# Prints a markdown table; each run's report.json stays under OUT (default
# build/scaling).
#
#   scripts/scaling.sh [BUILD_DIR] [OUT]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-$BUILD/scaling}
SIM=$BUILD/sepia-sim
. "$(dirname "$0")/report_json.sh"
need_built scaling.sh "$SIM"
mkdir -p "$OUT"
mean() { awk '{s += $1; n++} END {if (n) printf "%.2f", s / n}'; }

echo "| nodes | fidelity | network levels | simulated frames/s | mean frame latency (ms) | busiest link | wall (s) |"
echo "| ---: | --- | ---: | ---: | ---: | ---: | ---: |"
run() {
  local n=$1 fid=$2
  local dir="$OUT/${fid}_$1"
  "$SIM" --scene phantom --volume-size 128 --partition bricks --nodes "$n" --frames 4 \
    --orbit-deg 10 --fidelity "$fid" --no-reference --quiet --out "$dir" > "$dir.log" 2>&1 ||
    { echo "scaling.sh: run with $n nodes at $fid failed, see $dir.log" >&2; exit 1; }
  local r="$dir/report.json"
  printf "| %s | %s | %s | %.1f | %s | %.1f%% | %.1f |\n" "$n" "$fid" "$(report_scalar "$r" network_levels)" \
    "$(report_scalar "$r" simulated_fps)" "$(report_array "$r" frame_latency_ms | mean)" \
    "$(awk -v u="$(report_scalar "$r" link_utilization_max)" 'BEGIN{print 100*u}')" "$(report_scalar "$r" wall_seconds)"
}
for n in 1 2 4 8 16; do run "$n" rtl; done
for n in 1 2 4 8 16 32 64 128 256 512 1024; do run "$n" model; done
