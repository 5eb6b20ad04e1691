#!/usr/bin/env bash
# Speed against accuracy, from scratch, in one run on one machine: four CSV files and
# four PNG charts under OUT (default build/sweep):
#   1. renderer.csv / renderer_pareto.png: time per frame against PSNR vs the float64
#      reference, per renderer mode, on the phantom and the MRI head;
#   2. blend_depth.csv / blend_depth.png: PSNR of an N-stage blend against the one-volume
#      image for N = 1..1024 and channel widths 8, 12, 16, from sepia-sim runs of the
#      cluster (scripts/sweep_blend_depth.sh: model level, and rtl up to 64 stages), with
#      the board's yosys resources per width (synth.csv) beside it;
#   3. simulation.csv / simulation.png: wall time per frame against timing error (frame
#      latency against rtl at quantum 1) per fidelity level and quantum, and what the
#      automatic fidelity and the touched SBP region save;
#   4. orbit.csv / orbit.png: PSNR across a full orbit, principal-axis switches marked;
#   5. faults.csv / faults.png: link BER 1e-9..1e-3 against delivered frames/s, frame
#      latency and frames recovered, degraded and lost, 8 nodes, model level with rtl spot
#      points (FAULTS_ONLY=1 scripts/sweep.sh runs this one alone).
# It prints its own run time at the end (3 min 46 s to 5 min on 2 cores on 2026-12-13, before
# chart 2 came from sepia-sim runs and chart 5 was added: not measured since).
#
#   scripts/sweep.sh [BUILD_DIR] [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-$BUILD/sweep}
SIM=$BUILD/sepia-sim
. scripts/report_json.sh
need_built sweep.sh "$SIM" "$BUILD/bench/sweep_renderer" "$BUILD/bench/sweep_blend_depth"
command -v gnuplot > /dev/null || { echo "sweep.sh: gnuplot not found: run scripts/setup.sh" >&2; exit 1; }
[ -n "${FAULTS_ONLY:-}" ] || rm -rf "$OUT"
mkdir -p "$OUT/runs"
log() { echo "sweep: $*" >&2; }

if [ -z "${FAULTS_ONLY:-}" ]; then
log "1/4 renderer modes (phantom and brainsmall, 256x256, 5 views)"
"$BUILD/bench/sweep_renderer" > "$OUT/renderer.csv"

log "2/4 blending depth: sepia-sim --scene fog-column, N = 1..1024 slabs, widths 8/12/16"
scripts/sweep_blend_depth.sh "$BUILD" "$OUT"
if scripts/synth_report.sh "$OUT/synth.csv" > "$OUT/synth.txt" 2>&1; then
  log "    yosys resources per width: $(tail -n +2 "$OUT/synth.csv" | tr '\n' ' ')"
else
  log "    yosys synthesis failed (see $OUT/synth.txt): chart 2 without resources"
  echo "width,lut,ff,dsp,bram18" > "$OUT/synth.csv"
fi

log "3/4 simulation: fidelity levels and quanta (phantom, 8 nodes, 4 frames)"
SCENE=(--nodes 8 --frames 4 --orbit-deg 20 --image 256x256 --no-reference --quiet)
run() {  # run LABEL ARGS...: one sepia-sim run, its report in runs/LABEL
  local label=$1; shift
  "$SIM" "${SCENE[@]}" --out "$OUT/runs/$label" "$@" > "$OUT/runs/$label.log" 2>&1 ||
    { echo "sweep.sh: sepia-sim $* failed, see $OUT/runs/$label.log" >&2; exit 1; }
}
run rtl_q1 --fidelity rtl --quantum 1
for q in 16 256 4096 65536; do run "rtl_q$q" --fidelity rtl --quantum "$q"; done
run model --fidelity model
run auto --fidelity auto
run golden --fidelity golden
run rtl_q256_full_sbp --fidelity rtl --quantum 256 --full-sbp
run model_full_sbp --fidelity model --full-sbp
report_array "$OUT/runs/rtl_q1/report.json" frame_latency_ms > "$OUT/runs/reference_latency.txt"
echo "config,wall_ms_per_frame,timing_error_us,bitexact,board_cycles,rtl_board_cycles,same_pixels_as_rtl_q1" > "$OUT/simulation.csv"
for label in rtl_q1 rtl_q16 rtl_q256 rtl_q4096 rtl_q65536 model auto golden rtl_q256_full_sbp model_full_sbp; do
  r="$OUT/runs/$label/report.json"
  frames=$(report_scalar "$r" frames)
  wall=$(report_scalar "$r" sim_wall_seconds)  # golden: the boards' path with no time
  if [ "$label" = golden ]; then
    err=nan
  else
    err=$(report_array "$r" frame_latency_ms | paste - "$OUT/runs/reference_latency.txt" |
          awk '{d = $1 - $2; s += (d < 0 ? -d : d); n++} END {printf "%.3f", 1000 * s / n}')
  fi
  same=yes
  for f in "$OUT/runs/rtl_q1"/frame_*.png; do
    cmp -s "$f" "$OUT/runs/$label/$(basename "$f")" || same=no
  done
  printf "%s,%.4f,%s,%s,%s,%s,%s\n" "$label" "$(awk -v w="$wall" -v f="$frames" 'BEGIN{print 1000 * w / f}')" \
    "$err" "$(report_scalar "$r" bitexact_vs_golden)" "$(report_scalar "$r" board_cycles)" \
    "$(report_scalar "$r" rtl_board_cycles)" "$same" >> "$OUT/simulation.csv"
done

log "4/4 orbit: 72 views, 5 degrees apart, against the float64 reference"
"$SIM" --nodes 8 --frames 72 --orbit-deg 5 --yaw 0 --pitch 20 --fidelity golden --image 128x128 \
  --quiet --out "$OUT/runs/orbit" > "$OUT/runs/orbit.log" 2>&1 ||
  { echo "sweep.sh: the orbit run failed, see $OUT/runs/orbit.log" >&2; exit 1; }
paste -d, <(report_array "$OUT/runs/orbit/report.json" yaw_deg_per_frame) \
          <(report_array "$OUT/runs/orbit/report.json" psnr_vs_reference_db_per_frame) \
          <(report_array "$OUT/runs/orbit/report.json" principal_axis_per_frame) |
  { echo "yaw_deg,psnr_db,principal_axis"; cat; } > "$OUT/orbit.csv"
fi

log "5/5 faults: link BER 1e-9..1e-3, phantom, 8 bricks, 8 frames, model (rtl spot points: 1e-7 to 1e-3)"
echo "ber,fidelity,delivered_fps,latency_ms,ok,recovered,degraded,lost,retries,crc_errors,timeouts,bitexact" > "$OUT/faults.csv"
fault_run() {  # fault_run FIDELITY BER: one run, a line of faults.csv
  local label="faults_$1_$2" r
  "$SIM" --nodes 8 --frames 8 --orbit-deg 10 --image 128x128 --no-reference --quiet \
    --save-frames none --fidelity "$1" --link-ber "$2" --seed 1 --out "$OUT/runs/$label" \
    > "$OUT/runs/$label.log" 2>&1 ||
    { echo "sweep.sh: sepia-sim --link-ber $2 failed, see $OUT/runs/$label.log" >&2; exit 1; }
  r="$OUT/runs/$label/report.json"
  # Delivered: the frames not lost, at the rate frames completed; latency over those.
  local lat
  lat=$(paste <(report_array "$r" frame_latency_ms) <(report_array "$r" frame_status_per_frame) |
        awk '$2 != "lost" {s += $1; n++} END {if (n) printf "%.4f", s / n; else print "nan"}')
  printf "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n" "$2" "$1" \
    "$(awk -v f="$(report_scalar "$r" simulated_fps)" -v l="$(report_scalar "$r" frames_lost)" \
         -v n="$(report_scalar "$r" frames)" 'BEGIN {printf "%.3f", f * (n - l) / n}')" "$lat" \
    "$(report_scalar "$r" frames_ok)" "$(report_scalar "$r" frames_recovered)" \
    "$(report_scalar "$r" frames_degraded)" "$(report_scalar "$r" frames_lost)" \
    "$(report_scalar "$r" retries)" "$(report_scalar "$r" crc_errors)" \
    "$(report_scalar "$r" timeouts)" "$(report_scalar "$r" bitexact_vs_golden)" >> "$OUT/faults.csv"
}
for ber in 1e-9 1e-8 1e-7 1e-6 3e-6 1e-5 3e-5 1e-4 3e-4 1e-3; do fault_run model "$ber"; done
for ber in 1e-7 1e-6 3e-6 1e-5 3e-5 1e-4 3e-4 1e-3; do fault_run rtl "$ber"; done

log "charts"
MACHINE="$(date -u +%Y-%m-%d), $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
[ -n "${FAULTS_ONLY:-}" ] || gnuplot -e "out='$OUT'; machine='$MACHINE'" scripts/sweep_charts.gp
gnuplot -e "out='$OUT'; machine='$MACHINE'" scripts/sweep_faults.gp
log "done in $((SECONDS / 60)) min $((SECONDS % 60)) s: $OUT/{renderer,blend_depth,simulation,orbit,faults}.{csv,png}"
