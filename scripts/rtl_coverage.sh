#!/usr/bin/env bash
# Line and toggle coverage of the RTL from the default RTL tests (rtl/README.md,
# "Coverage"). Configures build-cov/ with -DSEPIA_RTL_COVERAGE=ON (verilator --coverage-line
# --coverage-toggle; each model writes its counts when destroyed, drivers/rtl_coverage.h),
# builds and runs the test_rtl_* tests' default cases (not [slow]), merges the
# counts and prints line and toggle coverage and the lines not covered.
#   scripts/rtl_coverage.sh [BUILD_DIR]      (default build-cov)
# Writes BUILD_DIR/rtl_coverage/{merged.dat,annotated/}. Exit 1 if a test fails.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-cov}
out=$build/rtl_coverage
[ -f /work/ccache.env ] && . /work/ccache.env
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSEPIA_RTL_COVERAGE=ON "${launcher[@]}" >/dev/null
tests=(test_rtl_blend_core test_rtl_board_top test_rtl_net)
cmake --build "$build" -j"${JOBS:-2}" --target "${tests[@]}" >/dev/null
rm -rf "$out"
mkdir -p "$out/dat"
# The default run's cases of each RTL test (not [slow]), one executable at a time.
for t in "${tests[@]}"; do
  SEPIA_COV_DIR=$out/dat "$build/tests/$t" "~[slow]" >"$out/$t.log" 2>&1 ||
    { tail -n 30 "$out/$t.log"; echo "rtl_coverage: $t failed" >&2; exit 1; }
  echo "rtl_coverage: $t: $(grep -E '^(All tests passed|test cases)' "$out/$t.log" | tail -n 1)"
done
shopt -s nullglob
dats=("$out"/dat/*.dat)
[ ${#dats[@]} -gt 0 ] || { echo "rtl_coverage: no coverage files written" >&2; exit 1; }
verilator_coverage --write "$out/merged.dat" "${dats[@]}" >/dev/null
# Points by kind: each record names its page, v_line/... (line, branch, block) or
# v_toggle/...; a point is covered when its count is nonzero.
python3 - "$out/merged.dat" <<'PY'
import re, sys
tot = {}; hit = {}
for line in open(sys.argv[1], encoding="latin-1"):
    m = re.match(r"C '(.*)' (\d+)$", line.strip())
    if not m:
        continue
    kind = "toggle" if "\x01page\x02v_toggle" in m.group(1) else "line"
    tot[kind] = tot.get(kind, 0) + 1
    hit[kind] = hit.get(kind, 0) + (int(m.group(2)) > 0)
for kind in ("line", "toggle"):
    t = tot.get(kind, 0)
    print(f"rtl_coverage: {kind}: {hit.get(kind, 0)}/{t} points covered "
          f"({100.0 * hit.get(kind, 0) / t if t else 0:.1f}%)")
PY
verilator_coverage --annotate "$out/annotated" --annotate-min 1 "$out/merged.dat" | tail -n 1
# The lines with a point never reached: verilator_coverage marks them with '%' in column 1.
echo "rtl_coverage: lines with an uncovered point (file:line: count and source):"
for f in "$out"/annotated/*.v; do
  grep -n '^%' "$f" | sed "s|^|$(basename "$f"):|" || true
done
