#!/usr/bin/env python3
"""The speed-up from MPI ranks (mpirun -np K) on one scene.

  bench/bench_ranks.py [--sim build/sepia-sim] [--mpirun mpirun] [--runs 3] [--ranks 1,2] [-- FLAGS...]

Runs sepia-sim on the same scene in one process (1) and under `mpirun -np K
--oversubscribe` (K > 1), --runs times, interleaved (bench_common.py), and prints, per
count, the median wall time of the whole process and of the SystemC run (rank 0's
sim_wall_seconds), the range, the speed-up against the first count, and the
synchronisation windows a frame. Every run must give the same figures (report.json less its
wall-clock keys and the `ranks` block): it exits non-zero if one did not.

Default scene: 64 nodes at model level, 128x128, switched, 4 frames of the phantom's orbit,
no reference render, no PNGs.
"""
import argparse
import os
import statistics
import sys

from bench_common import run_interleaved

DEFAULT_FLAGS = ["--nodes", "64", "--image", "128x128", "--fidelity", "model", "--frames", "4",
                 "--orbit-deg", "30", "--no-reference", "--save-frames", "none"]


def a_frames(reports):
    return reports[-1]["frames"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sim", default="build/sepia-sim")
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--ranks", default="1,2", help="rank counts, the first the baseline")
    ap.add_argument("flags", nargs="*", help="sepia-sim flags instead of the default scene")
    a = ap.parse_args()
    counts = [int(k) for k in a.ranks.split(",")]
    flags = a.flags or DEFAULT_FLAGS
    sim = os.path.abspath(a.sim)
    mpi_extra = ["--oversubscribe"] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    print(f"bench_ranks: {os.path.basename(sim)} {' '.join(flags)}; {a.runs} runs a count, interleaved",
          flush=True)

    def cmd(k, out):
        c = [sim, "--quiet", "--out", out] + flags
        return [a.mpirun, "-np", str(k)] + mpi_extra + c if k > 1 else c

    reports = run_interleaved(
        "bench_ranks", counts, a.runs, cmd, ignore={"ranks", "config"},
        describe=lambda k, r: f"{k} rank(s): process {r['wall_seconds']:.2f} s, "
                              f"SystemC run {r['sim_wall_seconds']:.2f} s")
    proc_s = {k: [r["wall_seconds"] for r in reports[k]] for k in counts}
    sim_s = {k: [r["sim_wall_seconds"] for r in reports[k]] for k in counts}
    windows = {k: reports[k][-1]["ranks"]["sync_windows_per_frame"] for k in counts if k > 1}
    # The windows' exchanges (the same on every run but the seconds): collectives and bytes a
    # frame by rank, and the median over the runs of the seconds rank 0 spent in them.
    cost = {k: (reports[k][-1]["ranks"]["window_collectives_per_frame"][0],
                sum(reports[k][-1]["ranks"]["window_bytes_sent_per_frame"]),
                statistics.median(r["ranks"]["window_collective_seconds"][0] for r in reports[k]))
            for k in counts if k > 1 and "window_collectives_per_frame" in reports[k][-1]["ranks"]}
    base = counts[0]
    print("same figures and pixels on every run")
    print("ranks  process s (median, range)  SystemC run s (median)  speed-up (process)  windows/frame")
    for k in counts:
        med = statistics.median(proc_s[k])
        print(f"{k:5d}  {med:8.2f} ({min(proc_s[k]):.2f}-{max(proc_s[k]):.2f})"
              f"{statistics.median(sim_s[k]):18.2f}{statistics.median(proc_s[base]) / med:22.2f}"
              f"{windows.get(k, 0):15.0f}")
    for k, (coll, sent, secs) in cost.items():
        print(f"{k} ranks: {coll:.1f} collectives a frame, {sent / 1e3:.1f} KB a frame sent by all "
              f"ranks, rank 0 {secs:.2f} s in them ({secs / (coll * a_frames(reports[k])) * 1e3:.3f} ms "
              f"a collective, waits included)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
