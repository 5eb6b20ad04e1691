#!/usr/bin/env python3
"""bench_realtime: is the co-simulation real time? sepia-sim on 4 nodes at 256x256, every
board at rtl, 300 frames at the paper's 30 Hz, the renderer in the loop and the float64
reference off (--no-reference), timed over the whole process (start to exit). Prints the
simulated frames per wall-second of each run and its ratio to real time (1 = 30 simulated
frames a wall-second), the median and range of --runs runs, and the aim line of issue 14:
at least 30 simulated frames per wall-second, sustained over 300 frames.

  bench/bench_realtime.py [--build build] [--frames 300] [--runs 3] [-- extra sepia-sim flags]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build", help="build directory with sepia-sim")
    ap.add_argument("--frames", type=int, default=300, help="frames a run (default 300)")
    ap.add_argument("--runs", type=int, default=3, help="runs (default 3)")
    ap.add_argument("extra", nargs="*", help="more sepia-sim flags, after --")
    a = ap.parse_args()
    if a.frames < 2 or a.runs < 1:
        sys.exit("bench_realtime: --frames must be at least 2 and --runs at least 1")
    sim = os.path.join(a.build, "sepia-sim")
    if not os.access(sim, os.X_OK):
        sys.exit(f"bench_realtime: {sim} not found (build first)")
    rates = []
    with tempfile.TemporaryDirectory() as out:
        cmd = [sim, "--nodes", "4", "--image", "256x256", "--fidelity", "rtl", "--frames",
               str(a.frames), "--frame-hz", "30", "--no-reference", "--save-frames", "none",
               "--quiet", "--out", out] + a.extra
        print("bench_realtime:", " ".join(cmd[1:]))
        for run in range(a.runs):
            t0 = time.monotonic()
            p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            wall = time.monotonic() - t0
            if p.returncode != 0:
                sys.exit(f"bench_realtime: sepia-sim failed ({p.returncode}): {p.stderr.strip()}")
            with open(os.path.join(out, "report.json")) as f:
                r = json.load(f)
            if not r["bitexact_vs_golden"]:
                sys.exit("bench_realtime: a frame differs from golden")
            rate = a.frames / wall
            rates.append(rate)
            print(f"  run {run + 1}: {wall:.2f} s for {a.frames} frames: {rate:.1f} simulated "
                  f"frames per wall-second, {rate / 30:.2f} x real time "
                  f"(simulated {r['simulated_fps']:.1f} frames/s)")
    med = statistics.median(rates)
    print(f"median {med:.1f} frames per wall-second ({min(rates):.1f} to {max(rates):.1f}), "
          f"{med / 30:.2f} x real time")
    print(f"aim: >= 30 simulated frames per wall-second (4 nodes, rtl, 256x256): "
          f"{'met' if med >= 30 else 'NOT met'}")


if __name__ == "__main__":
    main()
