#!/usr/bin/env python3
"""The speed-up from threads (--threads) on one rtl scene.

  bench/bench_threads.py [--sim build/sepia-sim] [--runs 3] [--threads 1,2] [-- FLAGS...]

Runs sepia-sim on the same scene at each thread count, --runs times, interleaved (1, 2, 1,
2, ...: a load that comes and goes hits every count alike), and prints, per count, the
median wall time per frame of the SystemC run (report.json's sim_wall_seconds: the part
that threads clock; the renderer's and the display's work in the loop are left out) and of
the whole process, the range over the runs, and the speed-up against the first count.
It also checks that every run gave the same pixels and figures (report.json but for its
wall-clock keys and the config) and exits non-zero if one did not.

Default scene: 16 nodes at rtl, 256x256, switched, 6 frames (the phantom, 30 degrees of
orbit a frame), no reference render, no PNGs.
"""
import argparse
import os
import statistics
import sys

from bench_common import run_interleaved

DEFAULT_FLAGS = ["--nodes", "16", "--image", "256x256", "--fidelity", "rtl", "--frames", "6",
                 "--orbit-deg", "30", "--no-reference", "--save-frames", "none"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sim", default="build/sepia-sim")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", default="1,2", help="thread counts, the first the baseline")
    ap.add_argument("flags", nargs="*", help="sepia-sim flags instead of the default scene")
    a = ap.parse_args()
    counts = [int(t) for t in a.threads.split(",")]
    flags = a.flags or DEFAULT_FLAGS
    sim = os.path.abspath(a.sim)
    if not os.access(sim, os.X_OK):
        sys.exit(f"bench_threads: no sepia-sim at {sim} (build it: cmake --build build --target sepia-sim)")
    print(f"bench_threads: {os.path.basename(sim)} {' '.join(flags)}; {a.runs} runs a count, interleaved",
          flush=True)
    # the config holds --threads
    reports = run_interleaved(
        "bench_threads", counts, a.runs,
        lambda t, out: [sim, "--quiet", "--out", out, "--threads", str(t)] + flags,
        ignore={"config"},
        describe=lambda t, r: f"{t} thread(s): SystemC run "
                              f"{r['sim_wall_seconds'] / r['frames'] * 1e3:.0f} ms/frame, "
                              f"process {r['wall_seconds'] / r['frames'] * 1e3:.0f} ms/frame")
    sim_s = {t: [r["sim_wall_seconds"] / r["frames"] for r in reports[t]] for t in counts}
    proc_s = {t: [r["wall_seconds"] / r["frames"] for r in reports[t]] for t in counts}
    figures = reports[counts[0]][0]
    base = counts[0]
    print(f"rtl board cycles {figures.get('rtl_board_cycles')}, same figures and pixels on every run")
    cpu_s = {t: [r["cpu_seconds"] / r["frames"] for r in reports[t]] for t in counts}
    print("threads  SystemC run ms/frame (median, range)  process ms/frame (median)  speed-up (SystemC run)"
          "  CPU ms/frame (median, user+sys)  CPU against the first")
    for t in counts:
        med = statistics.median(sim_s[t])
        print(f"{t:7d}  {med * 1e3:8.0f} ({min(sim_s[t]) * 1e3:.0f}-{max(sim_s[t]) * 1e3:.0f})"
              f"{'':18s}{statistics.median(proc_s[t]) * 1e3:8.0f}"
              f"{'':19s}{statistics.median(sim_s[base]) / med:5.2f}"
              f"{'':19s}{statistics.median(cpu_s[t]) * 1e3:8.0f}"
              f"{'':24s}{statistics.median(cpu_s[t]) / statistics.median(cpu_s[base]):5.2f}")
    # Where the hand-offs' time goes (report.json's batch_pool, systemc/batch_pool.h): the
    # counts a frame are the simulation's, the rest the machine's (medians over the runs).
    # shared: the share of the board cycles in rounds of two or more batches, the only ones a
    # worker can take; batches: the share of the SystemC run spent inside batches.
    print("threads  batches/frame  rounds/frame  hand-offs/frame  shared cycles  worker batches/frame"
          "  cycles/worker batch  idle wakes/frame  kernel waits/frame  kernel wait ms/frame"
          "  in batches")
    for t in counts:
        def med(f):
            return statistics.median(f(r["batch_pool"], r) for r in reports[t])
        print(f"{t:7d}  {med(lambda b, r: b['batches'] / r['frames']):13.0f}"
              f"  {med(lambda b, r: b['rounds'] / r['frames']):12.0f}"
              f"  {med(lambda b, r: b['handoffs'] / r['frames']):15.0f}"
              f"  {med(lambda b, r: b['shared_cycles'] / max(1, b['cycles'])):13.3f}"
              f"  {med(lambda b, r: b['worker_batches'] / r['frames']):20.0f}"
              f"  {med(lambda b, r: b['worker_cycles'] / max(1, b['worker_batches'])):19.0f}"
              f"  {med(lambda b, r: b['idle_wakes'] / r['frames']):16.0f}"
              f"  {med(lambda b, r: b['kernel_waits'] / r['frames']):18.0f}"
              f"  {med(lambda b, r: b['kernel_wait_seconds'] / r['frames']) * 1e3:20.1f}"
              f"  {med(lambda b, r: b['batch_seconds'] / r['sim_wall_seconds']):10.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
