#!/usr/bin/env bash
# Chart 2's data from the cluster itself (scripts/sweep.sh step 2): chart 2's fog column
# (sepia-sim --scene fog-column) through sepia-sim --partition slabs on N = 1, 2, 4 .. 1024
# nodes at 8, 12 and 16-bit channels, at model level, and at rtl for N <= 64 (which must
# give the same figures: the run fails if not), each run's report.json holding chart 2's
# measure (sbp_psnr_vs_float_db, sbp_max_abs_err; inf: no error at all). Each run must also
# be bit-exact with golden. bench/sweep_blend_depth's in-process composition (no cluster)
# must agree as well.
#   scripts/sweep_blend_depth.sh [BUILD_DIR] [OUT]  ->  OUT/blend_depth.csv (+ runs/)
# CSV: nodes,width,psnr_db,max_abs_err. scripts/channel_bits_table.sh turns it into
# --channel-bits auto's table.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-$BUILD/sweep}
SIM=$BUILD/sepia-sim
. scripts/report_json.sh
need_built sweep_blend_depth.sh "$SIM" "$BUILD/bench/sweep_blend_depth"
mkdir -p "$OUT/runs"
FOG=(--scene fog-column --partition slabs --yaw 0 --pitch 0 --image 96x96
     --early-termination 1 --shading off --no-reference --save-frames none --quiet)
measure() {  # measure NODES BITS FIDELITY: "psnr,max_abs_err" of one sepia-sim run
  local dir="$OUT/runs/fog_n$1_w$2_$3"
  "$SIM" "${FOG[@]}" --nodes "$1" --channel-bits "$2" --fidelity "$3" --out "$dir" \
    > "$dir.log" 2>&1 || { echo "sweep_blend_depth.sh: sepia-sim failed, see $dir.log" >&2; exit 1; }
  [ "$(report_scalar "$dir/report.json" bitexact_vs_golden)" = true ] ||
    { echo "sweep_blend_depth.sh: $dir differs from golden" >&2; exit 1; }
  local db
  db=$(report_scalar "$dir/report.json" sbp_psnr_vs_float_db)
  [ "$db" = null ] && db=inf
  printf "%s,%s" "$db" "$(report_scalar "$dir/report.json" sbp_max_abs_err)"
}
echo "nodes,width,psnr_db,max_abs_err" > "$OUT/blend_depth.csv"
for nodes in 1 2 4 8 16 32 64 128 256 512 1024; do
  for w in 8 12 16; do
    m=$(measure "$nodes" "$w" model)
    if [ "$nodes" -le 64 ]; then
      r=$(measure "$nodes" "$w" rtl)
      [ "$r" = "$m" ] ||
        { echo "sweep_blend_depth.sh: $nodes nodes, $w bits: rtl $r, model $m" >&2; exit 1; }
    fi
    echo "$nodes,$w,$m" >> "$OUT/blend_depth.csv"
  done
done
# The same composition in one process, no cluster: the figures must be the same (PSNR to
# the bench's 3 decimals, the largest error exactly).
"$BUILD/bench/sweep_blend_depth" > "$OUT/blend_depth_bench.csv"
paste -d, "$OUT/blend_depth.csv" "$OUT/blend_depth_bench.csv" | awk -F, '
  NR > 1 {
    same = $1 == $5 && $2 == $6 && $4 == $8 &&
           ($3 == "inf" ? $7 == "inf" : $7 != "inf" && ($3 - $7) ^ 2 < 1e-6)
    if (!same) { print "sweep_blend_depth.sh: sepia-sim and bench/sweep_blend_depth differ: " $0 > "/dev/stderr"; bad = 1 }
  }
  END { exit bad }'
echo "sweep_blend_depth.sh: $OUT/blend_depth.csv" >&2
