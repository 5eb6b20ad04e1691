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
# Per module (source file): a point is a source point (file, line, column, kind, signal
# bit), covered when any model holding it covered it (the blend core at 8, 12 and 16 bits
# alone and inside the board top; the rx, tx and aligner alone and in the board). The
# toggle bits never toggled are written to uncovered_toggles.txt, per module and signal.
python3 - "$out/merged.dat" "$out/uncovered_toggles.txt" <<'PY'
import os, re, sys
points, paths = {}, {}
for line in open(sys.argv[1], encoding="latin-1"):
    m = re.match(r"C '(.*)' (\d+)$", line.strip())
    if not m:
        continue
    fl = dict(kv.split("\x02", 1) for kv in m.group(1).split("\x01") if "\x02" in kv)
    kind = fl.get("page", "").split("/")[0]  # v_line, v_branch, v_toggle
    key = (os.path.basename(fl.get("f", "?")), fl.get("l"), fl.get("n"), kind, fl.get("o"))
    paths[key[0]] = fl.get("f")
    points[key] = points.get(key, 0) + int(m.group(2))
tot, hit, cold = {}, {}, {}
for (f, l, n, kind, o), count in points.items():
    k = "toggle" if kind == "v_toggle" else "line"
    for key in ((k, "all"), (k, f)):
        tot[key] = tot.get(key, 0) + 1
        hit[key] = hit.get(key, 0) + (count > 0)
    if k == "line" and count == 0:
        cold.setdefault("lines", set()).add((f, int(l), kind[2:], o, paths.get(f)))
    if k == "toggle" and count == 0:
        sig = re.sub(r"\[\d+\]$", "", o or "?")
        cold.setdefault(f, {}).setdefault(sig, []).append(o)
for f in ["all"] + sorted({f for _, f in tot if f != "all"}):
    row = []
    for kind in ("line", "toggle"):
        t, h = tot.get((kind, f), 0), hit.get((kind, f), 0)
        row.append(f"{kind} {h}/{t} ({100.0 * h / t if t else 100:.1f}%)")
    print(f"rtl_coverage: {f}: " + ", ".join(row))
# The source lines holding a line or branch point never reached (every model's count 0).
print("rtl_coverage: line/branch points not covered (file:line: kind: source):")
for f, l, kind, o, path in sorted(cold.pop("lines", ())):
    src = open(path).read().split("\n")[l - 1].strip() if path and os.path.exists(path) else ""
    print(f"  {f}:{l}: {kind} {o}: {src}")
with open(sys.argv[2], "w") as out:
    for f in sorted(cold):
        for sig, bits in sorted(cold[f].items()):
            out.write(f"{f}: {sig}: {len(bits)} bit(s) never toggled\n")
print(f"rtl_coverage: toggle bits never toggled, per signal: {sys.argv[2]}")
PY
# Annotated sources (uncovered points marked '%000000'), to read beside the list above.
verilator_coverage --annotate "$out/annotated" --annotate-min 1 "$out/merged.dat" | tail -n 1
