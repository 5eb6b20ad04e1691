#!/usr/bin/env bash
# Issue 14's scaling chart: wall time per frame against node count, 1 to 1024 nodes, at
# model and rtl fidelity, for 1 and 2 threads (--threads) and 1 and 2 MPI ranks (mpirun -np;
# the 2-rank runs only where sepia-sim was built with MPI and mpirun is found). One scene:
# the built-in phantom (128^3), bricks, switched network, 256x256, 3 frames, no float64
# reference. Wall time per frame is the whole process's wall time (report.json's
# wall_seconds, rank 0's) over the frames, startup included: what a user waits.
# Writes OUT/scaling_wall.csv and OUT/scaling_wall.png (gnuplot), prints a markdown table.
#
#   scripts/scaling_wall.sh [BUILD_DIR] [OUT]        NODES="1 4 16" to run fewer
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-$BUILD/scaling_wall}
SIM=$BUILD/sepia-sim
HERE=$(dirname "$0")
. "$HERE/report_json.sh"
need_built scaling_wall.sh "$SIM"
NODES=${NODES:-"1 4 16 64 256 1024"}
FRAMES=3
mkdir -p "$OUT"
MPIRUN=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && MPIRUN+=(--allow-run-as-root)
# 2 ranks where a small spread run works (a build without MPI refuses it in one line)
RANKS="1"
if command -v mpirun > /dev/null &&
   "${MPIRUN[@]}" -np 2 "$SIM" --nodes 2 --frames 1 --image 32x32 --fidelity model \
     --no-reference --quiet --save-frames none --out "$OUT/mpi_probe" > /dev/null 2>&1; then
  RANKS="1 2"
else
  echo "scaling_wall.sh: no MPI runs (mpirun missing or sepia-sim built without MPI): 1 rank only" >&2
fi

csv=$OUT/scaling_wall.csv
echo "nodes,fidelity,threads,ranks,wall_s_per_frame,simulated_fps,board_cycles_per_frame" > "$csv"
echo "| nodes | fidelity | threads | ranks | wall s / frame | simulated frames/s |"
echo "| ---: | --- | ---: | ---: | ---: | ---: |"
start=$SECONDS
# node count innermost: each line of the chart is a run of consecutive rows
for fid in model rtl; do
  for t in 1 2; do
    for k in $RANKS; do
      for n in $NODES; do
        [ "$k" -gt "$n" ] && continue  # a rank needs a board
        dir=$OUT/${fid}_${n}_t${t}_r${k}
        cmd=("$SIM" --scene phantom --volume-size 128 --partition bricks --nodes "$n"
             --frames "$FRAMES" --image 256x256 --fidelity "$fid" --threads "$t"
             --no-reference --save-frames none --quiet --out "$dir")
        [ "$k" -gt 1 ] && cmd=("${MPIRUN[@]}" -np "$k" "${cmd[@]}")
        echo "scaling_wall.sh: $fid, $n nodes, $t threads, $k ranks ($((SECONDS - start)) s so far)" >&2
        "${cmd[@]}" > "$dir.log" 2>&1 ||
          { echo "scaling_wall.sh: the run failed, see $dir.log: ${cmd[*]}" >&2; exit 1; }
        r=$dir/report.json
        wall=$(report_scalar "$r" wall_seconds)
        fps=$(report_scalar "$r" simulated_fps)
        cyc=$(report_scalar "$r" board_cycles)
        per=$(awk -v w="$wall" -v f="$FRAMES" 'BEGIN{printf "%.3f", w / f}')
        echo "$n,$fid,$t,$k,$per,$fps,$(awk -v c="$cyc" -v f="$FRAMES" 'BEGIN{printf "%.0f", c / f}')" >> "$csv"
        printf "| %s | %s | %s | %s | %s | %.1f |\n" "$n" "$fid" "$t" "$k" "$per" "$fps"
      done
    done
  done
done
machine="$(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
gnuplot -e "out='$OUT'; machine='$machine'" "$HERE/scaling_wall.gp"
echo "scaling_wall.sh: $csv and $OUT/scaling_wall.png in $((SECONDS - start)) s ($machine)" >&2
