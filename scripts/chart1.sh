#!/usr/bin/env bash
# Chart 1 alone (the renderer's speed against accuracy, docs/renderer_pareto.png in the
# README) without the rest of scripts/sweep.sh: RUNS runs of build/bench/sweep_renderer
# (each mode's time in a run is the median of its 15 renders), each mode's time over the
# runs their median, or with STAT=min the least (on a shared machine a run's times are
# bimodal, the second core free or not, by a factor 2 to 3, so that the median of a few
# runs can put any mode either way; the least is the undisturbed one, as bench_volpack's
# best round), then chart 1's part of scripts/sweep_charts.gp (everything before chart 2).
# The PSNR figures do not vary. Output: OUT/renderer.csv, OUT/runs/*.csv,
# OUT/renderer_pareto.png.
#
#   [STAT=median|min] scripts/chart1.sh [BUILD_DIR] [OUT] [RUNS]
#   (defaults: median, build, build/chart1, 3)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-$BUILD/chart1}
RUNS=${3:-3}
STAT=${STAT:-median}
[[ "$STAT" == median || "$STAT" == min ]] || { echo "chart1.sh: STAT must be median or min, not '$STAT'" >&2; exit 2; }
. scripts/report_json.sh
need_built chart1.sh "$BUILD/bench/sweep_renderer"
command -v gnuplot > /dev/null || { echo "chart1.sh: gnuplot not found: run scripts/setup.sh" >&2; exit 1; }
[[ "$RUNS" =~ ^[1-9][0-9]*$ ]] || { echo "chart1.sh: RUNS must be a positive whole number, not '$RUNS'" >&2; exit 2; }
mkdir -p "$OUT/runs"
loads=()  # the 1-minute load average before each run, for the chart's title
for r in $(seq 1 "$RUNS"); do
  loads+=("$(cut -d' ' -f1 /proc/loadavg)")
  echo "chart1: run $r of $RUNS (load ${loads[-1]})" >&2
  "$BUILD/bench/sweep_renderer" > "$OUT/runs/renderer_$r.csv"
done
load_range="$(printf '%s\n' "${loads[@]}" | sort -g | sed -n '1p;$p' | paste -sd- -)"
# per (scene, mode): the median (or least) time over the runs, the PSNR of the first (all equal)
python3 - "$OUT" "$RUNS" "$STAT" <<'PY'
import csv, statistics, sys
out, runs, stat = sys.argv[1], int(sys.argv[2]), sys.argv[3]
tables = [list(csv.reader(open(f"{out}/runs/renderer_{r}.csv"))) for r in range(1, runs + 1)]
head, rows = tables[0][0], tables[0][1:]
with open(f"{out}/renderer.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(head)
    for i, row in enumerate(rows):
        times = [float(t[i + 1][2]) for t in tables]
        assert all(t[i + 1][:2] == row[:2] for t in tables), "runs list different modes"
        t = statistics.median(times) if stat == "median" else min(times)
        w.writerow([row[0], row[1], f"{t:.4g}", row[3]])
PY
MACHINE="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores, $(date -u '+%Y-%m-%d %H:%M UTC'), $STAT of $RUNS runs, load $load_range"
# (a file: gnuplot reads a do { } block from a pipe line by line, and stops at its first line)
sed -n '1,/^# 2\. /p' scripts/sweep_charts.gp > "$OUT/chart1.gp"
gnuplot -e "out='$OUT'; machine='$MACHINE'" "$OUT/chart1.gp"
echo "chart1: $OUT/renderer_pareto.png from $RUNS runs" >&2
