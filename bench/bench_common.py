"""What bench_threads.py and bench_ranks.py share: sepia-sim run on one scene at several
counts (threads, ranks), --runs times, interleaved (1, 2, 1, 2, ...: a load that comes and
goes hits every count alike), each run's report.json read back, and every run held to the
same figures (report.json but for the keys that measure the machine)."""
import json
import os
import subprocess
import sys
import tempfile

# report.json keys that measure the host machine (scripts/behaviour_snapshot.py's list),
# and the paths, which name each run's own folder.
WALL_KEYS = {"wall_seconds", "sim_wall_seconds", "golden_wall_seconds", "worker_batches",
             "sim_board_cycles_per_second", "simulation_speed", "render_wait_seconds",
             "peak_rss_mb", "display_wall_seconds", "image_paths", "reference_paths",
             "cpu_seconds", "batch_pool"}


def run_interleaved(name, counts, runs, make_cmd, ignore=(), describe=None):
    """make_cmd(count, out_dir) -> the command of one run. Returns {count: [report, ...]}.
    Exits non-zero, naming the keys, if a run's figures differ from the first run's;
    describe(count, report), given, returns a line printed after each run."""
    skip = WALL_KEYS | set(ignore)
    reports = {k: [] for k in counts}
    figures = None
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(runs):
            for k in counts:
                out = os.path.join(tmp, f"c{k}_r{run}")
                cmd = make_cmd(k, out)
                p = subprocess.run(cmd, capture_output=True, text=True)
                if p.returncode != 0:
                    sys.exit(f"{name}: exit {p.returncode}: {' '.join(cmd)}\n{p.stderr}")
                with open(os.path.join(out, "report.json")) as f:
                    r = json.load(f)
                reports[k].append(r)
                same = {key: v for key, v in r.items() if key not in skip}
                if figures is None:
                    figures = same
                elif same != figures:
                    diff = sorted(x for x in set(same) | set(figures) if same.get(x) != figures.get(x))
                    sys.exit(f"{name}: count {k} run {run + 1} differs in {', '.join(diff)}")
                if describe:
                    print(f"  run {run + 1}, {describe(k, r)}", flush=True)
    return reports
