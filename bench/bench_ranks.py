#!/usr/bin/env python3
"""The speed-up from MPI ranks (mpirun -np K) on one scene.

  bench/bench_ranks.py [--sim build/sepia-sim] [--mpirun mpirun] [--runs 3] [--ranks 1,2] [-- FLAGS...]

Runs sepia-sim on the same scene in one process (1) and under `mpirun -np K
--oversubscribe` (K > 1), --runs times, interleaved (1, 2, 1, 2, ...: a load that comes and
goes hits every count alike), and prints, per count, the median wall time of the whole
process and of the SystemC run (rank 0's sim_wall_seconds), the range, the speed-up
against the first count, and the synchronisation windows a frame. Every run must give the
same figures (report.json less its wall-clock keys and the `ranks` block): it exits
non-zero if one did not.

Default scene: 64 nodes at model level, 128x128, switched, 4 frames of the phantom's orbit,
no reference render, no PNGs.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

DEFAULT_FLAGS = ["--nodes", "64", "--image", "128x128", "--fidelity", "model", "--frames", "4",
                 "--orbit-deg", "30", "--no-reference", "--save-frames", "none"]
WALL_KEYS = {"wall_seconds", "sim_wall_seconds", "golden_wall_seconds", "worker_batches",
             "sim_board_cycles_per_second", "simulation_speed", "render_wait_seconds",
             "peak_rss_mb", "display_wall_seconds", "ranks", "config", "image_paths",
             "reference_paths"}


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
    proc_s = {k: [] for k in counts}
    sim_s = {k: [] for k in counts}
    windows = {}
    figures = None
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(a.runs):
            for k in counts:
                out = os.path.join(tmp, f"k{k}_r{run}")
                cmd = [sim, "--quiet", "--out", out] + flags
                if k > 1:
                    cmd = [a.mpirun, "-np", str(k)] + mpi_extra + cmd
                p = subprocess.run(cmd, capture_output=True, text=True)
                if p.returncode != 0:
                    sys.exit(f"bench_ranks: exit {p.returncode}: {' '.join(cmd)}\n{p.stderr}")
                with open(os.path.join(out, "report.json")) as f:
                    r = json.load(f)
                proc_s[k].append(r["wall_seconds"])
                sim_s[k].append(r["sim_wall_seconds"])
                if k > 1:
                    windows[k] = r["ranks"]["sync_windows_per_frame"]
                same = {key: v for key, v in r.items() if key not in WALL_KEYS}
                if figures is None:
                    figures = same
                elif same != figures:
                    diff = sorted(x for x in set(same) | set(figures) if same.get(x) != figures.get(x))
                    sys.exit(f"bench_ranks: {k} rank(s) run {run} differs in {', '.join(diff)}")
                print(f"  run {run + 1}, {k} rank(s): process {proc_s[k][-1]:.2f} s, "
                      f"SystemC run {sim_s[k][-1]:.2f} s", flush=True)
    base = counts[0]
    print("same figures and pixels on every run")
    print("ranks  process s (median, range)  SystemC run s (median)  speed-up (process)  windows/frame")
    for k in counts:
        med = statistics.median(proc_s[k])
        print(f"{k:5d}  {med:8.2f} ({min(proc_s[k]):.2f}-{max(proc_s[k]):.2f})"
              f"{statistics.median(sim_s[k]):18.2f}{statistics.median(proc_s[base]) / med:22.2f}"
              f"{windows.get(k, 0):15.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
