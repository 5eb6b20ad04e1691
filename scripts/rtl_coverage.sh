#!/usr/bin/env bash
# Line and toggle coverage of the RTL from the default RTL tests (rtl/README.md,
# "Coverage"). Configures build-cov/ with -DSEPIA_RTL_COVERAGE=ON (verilator --coverage-line
# --coverage-toggle; each model writes its counts when destroyed, drivers/rtl_coverage.h),
# builds and runs every test_rtl_* test's default cases (not [slow]) but the blend core's
# three "... + 3.4 M random" cases (10.2 M pixels: over 30 minutes under coverage; the
# core's corners, stall and per-run-operator cases and the board tests still run it),
# merges the counts and prints line and toggle coverage per module and the lines not
# covered.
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
tests=()
for f in "$here"/tests/test_rtl_*.cpp; do
  t=$(basename "$f" .cpp)
  # test_rtl_contract and test_rtl_stream_harness run no Verilated model.
  case $t in test_rtl_contract | test_rtl_stream_harness) continue ;; esac
  tests+=("$t")
done
cmake --build "$build" -j"${JOBS:-2}" --target "${tests[@]}" >/dev/null
rm -rf "$out"
mkdir -p "$out/dat"
# The default run's cases of each RTL test (not [slow]), one executable at a time.
for t in "${tests[@]}"; do
  spec="~[slow]"
  [ "$t" = test_rtl_blend_core ] && spec="~[slow]~*3.4 M random"
  SEPIA_COV_DIR=$out/dat "$build/tests/$t" "$spec" >"$out/$t.log" 2>&1 ||
    { tail -n 30 "$out/$t.log"; echo "rtl_coverage: $t failed" >&2; exit 1; }
  echo "rtl_coverage: $t: $(grep -E '^(All tests passed|test cases)' "$out/$t.log" | tail -n 1)"
done
shopt -s nullglob
dats=("$out"/dat/*.dat)
[ ${#dats[@]} -gt 0 ] || { echo "rtl_coverage: no coverage files written" >&2; exit 1; }
verilator_coverage --write "$out/merged.dat" "${dats[@]}" >/dev/null
# Points by kind: each record names its page, v_line/... (line, branch, block) or
# v_toggle/...; a point is covered when its count is nonzero.
# Per source file too (the record's f field): a module's points summed over every model
# that holds it (the blend core at 8, 12, 16 bits and inside the board top).
python3 - "$out/merged.dat" <<'PY'
import os, re, sys
tot = {}; hit = {}
for line in open(sys.argv[1], encoding="latin-1"):
    m = re.match(r"C '(.*)' (\d+)$", line.strip())
    if not m:
        continue
    fields = dict(kv.split("\x02", 1) for kv in m.group(1).split("\x01") if "\x02" in kv)
    kind = "toggle" if fields.get("page", "").startswith("v_toggle") else "line"
    for key in ((kind, "all"), (kind, os.path.basename(fields.get("f", "?")))):
        tot[key] = tot.get(key, 0) + 1
        hit[key] = hit.get(key, 0) + (int(m.group(2)) > 0)
files = sorted({f for _, f in tot if f != "all"})
for f in ["all"] + files:
    row = []
    for kind in ("line", "toggle"):
        t, h = tot.get((kind, f), 0), hit.get((kind, f), 0)
        row.append(f"{kind} {h}/{t} ({100.0 * h / t if t else 0:.1f}%)")
    print(f"rtl_coverage: {f}: " + ", ".join(row))
PY
verilator_coverage --annotate "$out/annotated" --annotate-min 1 "$out/merged.dat" | tail -n 1
# The lines with a point never reached: verilator_coverage marks them with '%' in column 1.
echo "rtl_coverage: lines with an uncovered point (file:line: count and source):"
for f in "$out"/annotated/*.v; do
  grep -n '^%' "$f" | sed "s|^|$(basename "$f"):|" || true
done
