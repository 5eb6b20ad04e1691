#!/usr/bin/env python3
"""A run spread over MPI ranks equals the one-process run: report.json (less its wall-clock
keys and the `ranks` block only a spread run has) and every PNG frame, byte for byte.

check_mpi_ranks.py --sim build/sepia-sim --mpirun mpirun --ranks 2 --out DIR -- ARGS...
runs `sepia-sim ARGS --out DIR/one` (plain, no mpirun) and
`mpirun -np 2 --oversubscribe sepia-sim ARGS --out DIR/ranks` and compares them.
With --expect-error REGEX it runs only the spread run, which must exit non-zero with
"sepia-sim: error:" and REGEX in its stderr (what no rank can run).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

# Keys measured in wall-clock time (or memory) of the process: they differ from run to run.
WALL_KEYS = {"wall_seconds", "sim_wall_seconds", "sim_board_cycles_per_second", "peak_rss_mb",
             "render_wait_seconds", "display_wall_seconds", "simulation_speed",
             "golden_wall_seconds", "worker_batches",
             "cpu_seconds", "batch_pool"}


def comparable(report, out_dir):
    r = {k: v for k, v in report.items() if k not in WALL_KEYS and k != "ranks"}
    # Paths name the run's own output folder.
    return json.loads(json.dumps(r).replace(os.path.abspath(out_dir), "OUT").replace(out_dir, "OUT"))


def run(cmd, out_dir):
    shutil.rmtree(out_dir, ignore_errors=True)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr))
    with open(os.path.join(out_dir, "report.json")) as f:
        return json.load(f), p.stdout, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--mpirun", required=True)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--out", required=True)
    ap.add_argument("--expect-error", metavar="REGEX")
    ap.add_argument("args", nargs=argparse.REMAINDER)
    ap.add_argument("--expect-long-records", action="store_true",
                    help="assert some window's records did not fit the slot (more collectives "
                         "than windows)")
    a = ap.parse_args()
    args = [x for x in a.args if x != "--"]
    one_dir, ranks_dir = os.path.join(a.out, "one"), os.path.join(a.out, "ranks")
    mpi = [a.mpirun, "-np", str(a.ranks), "--oversubscribe"]
    if os.geteuid() == 0:
        mpi.append("--allow-run-as-root")  # CI runs as root
    if a.expect_error:
        p = subprocess.run(mpi + [a.sim] + args + ["--out", ranks_dir], capture_output=True,
                           text=True, timeout=120)
        errors = [l for l in p.stderr.splitlines() if l.startswith("sepia-sim: error:")]
        if p.returncode == 0 or len(errors) != 1 or not re.search(a.expect_error, errors[0]):
            print("FAIL: expected a non-zero exit and one 'sepia-sim: error:' line matching %r; "
                  "exit %d, stderr:\n%s" % (a.expect_error, p.returncode, p.stderr))
            return 1
        print("refused as expected: " + errors[0])
        return 0
    one, _, wall_one = run([a.sim] + args + ["--out", one_dir], one_dir)
    spread, stdout, wall_ranks = run(mpi + [a.sim] + args + ["--out", ranks_dir], ranks_dir)

    failures = []
    info = spread.get("ranks")
    if not info or info.get("count") != a.ranks or not info.get("sync_windows", 0) > 0:
        failures.append("the spread run's report has no ranks block of %d ranks with windows: %r"
                        % (a.ranks, info))
    # The windows' exchanges (rank_exchange.h): collectives are collective, so every rank
    # took as many; a window takes one (sizes) or two (sizes, then records).
    if info:
        per_frame = info.get("window_collectives_per_frame") or []
        windows = info.get("sync_windows_per_frame", 0)
        if (len(per_frame) != a.ranks or len(set(per_frame)) != 1
                or not windows <= per_frame[0] <= 2 * windows):
            failures.append("window collectives a frame by rank %r: expected the same on every "
                            "rank, from %s to twice that" % (per_frame, windows))
        elif a.expect_long_records and not per_frame[0] > windows:
            failures.append("expected some window's records past the slot (more collectives "
                            "than windows), got %s collectives for %s windows a frame"
                            % (per_frame[0], windows))
    # Every brick rendered once over the ranks, each on its owner's (volume scenes;
    # 'layers' frames are drawn whole on every rank): none rendered twice, each rank some.
    rendered = (info or {}).get("base_planes_rendered")
    if one.get("scene") != "layers":
        expect = one["nodes"] * one["frames"]
        if (not isinstance(rendered, list) or len(rendered) != a.ranks or sum(rendered) != expect
                or min(rendered) == 0):
            failures.append("base planes rendered by rank %r: expected %d in all (nodes x frames), "
                            "some on every rank" % (rendered, expect))
    if stdout.count("bit-exact vs golden") != 1:
        failures.append("expected one summary (rank 0's), got %d" % stdout.count("bit-exact vs golden"))
    c1, c2 = comparable(one, one_dir), comparable(spread, ranks_dir)
    for k in sorted(set(c1) | set(c2)):
        if c1.get(k) != c2.get(k):
            failures.append("report key %s: one process %s, %d ranks %s"
                            % (k, json.dumps(c1.get(k))[:200], a.ranks, json.dumps(c2.get(k))[:200]))
    pngs1 = sorted(f for f in os.listdir(one_dir) if f.endswith(".png"))
    pngs2 = sorted(f for f in os.listdir(ranks_dir) if f.endswith(".png"))
    if not pngs1:
        failures.append("the one-process run wrote no PNG")
    if pngs1 != pngs2:
        failures.append("PNG files differ: %s vs %s" % (pngs1, pngs2))
    for name in set(pngs1) & set(pngs2):
        with open(os.path.join(one_dir, name), "rb") as f1, open(os.path.join(ranks_dir, name), "rb") as f2:
            if f1.read() != f2.read():
                failures.append("frame %s differs" % name)
    print("one process %.2f s wall, %d ranks %.2f s wall; %s sync windows (%.1f a frame), "
          "lookahead %s ns; base planes rendered by rank %s; %d report keys and %d PNGs compared"
          % (wall_one, a.ranks, wall_ranks, info and info.get("sync_windows"),
             info and info.get("sync_windows_per_frame") or 0, info and info.get("lookahead_ns"),
             rendered, len(c1), len(pngs1)))
    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        return 1
    print("identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
