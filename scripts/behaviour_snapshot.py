#!/usr/bin/env python3
"""Behaviour snapshots of sepia-sim, to show that a refactor changed nothing.

  scripts/behaviour_snapshot.py run DIR [--sim build/sepia-sim]
      runs the configurations below, each into DIR/<name>/ (PNGs, report.json, traces)
  scripts/behaviour_snapshot.py compare DIR_A DIR_B
      every PNG equal byte for byte, every FST trace the same signal changes, every report.json equal but for the
      wall-clock keys; prints one line a configuration and exits non-zero on a difference

Take a snapshot before the change and one after, with the same build type, then compare.
"""
import argparse
import filecmp
import json
import os
import subprocess
import sys

CONFIGS = {
    "default": [],
    "golden": ["--fidelity", "golden", "--nodes", "7", "--frames", "3", "--orbit-deg", "40"],
    "model": ["--fidelity", "model", "--nodes", "8", "--frames", "3", "--orbit-deg", "30"],
    "mixed_rtl": ["--fidelity", "model", "--nodes", "6", "--rtl-boards", "1,4", "--frames", "2",
                  "--orbit-deg", "50", "--partition", "bricks"],
    "chain": ["--topology", "chain", "--partition", "slabs", "--nodes", "5", "--frames", "2",
              "--orbit-deg", "100", "--scene", "marschner-lobb", "--volume-size", "48"],
    "traced": ["--nodes", "4", "--frames", "3", "--trace", "TRACE", "--trace-boards", "1",
               "--trace-frames", "1:1", "--image", "128x128"],
    "layers": ["--scene", "layers", "--nodes", "5", "--frames", "2", "--fidelity", "rtl"],
}

# Keys that measure the host machine, not the simulated one.
WALL_KEYS = {"wall_seconds", "sim_wall_seconds", "golden_wall_seconds",
             "sim_board_cycles_per_second", "simulation_speed", "render_wait_seconds", "peak_rss_mb",
             "display_wall_seconds",
             "cpu_seconds", "batch_pool"}


def run(args):
    sim = os.path.abspath(args.sim)
    for name, flags in CONFIGS.items():
        out = os.path.join(args.dir, name)
        os.makedirs(out, exist_ok=True)
        flags = [f.replace("TRACE", os.path.join(out, "board.fst")) for f in flags]
        cmd = [sim, "--quiet", "--out", out] + flags
        p = subprocess.run(cmd, capture_output=True, text=True)
        with open(os.path.join(out, "stdout.txt"), "w") as f:
            f.write(p.stdout)
        if p.returncode != 0:
            sys.exit(f"behaviour_snapshot: {name} failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr}")
        print(f"{name}: ok", flush=True)
    return 0


def normalized(report, root):
    r = {k: v for k, v in report.items() if k not in WALL_KEYS}
    # The resolved configuration as option -> value; an option only one side has (added
    # since) is left out of the comparison.
    if "config" in r:
        r["config"] = dict(l.split("=", 1) for l in r["config"].splitlines() if "=" in l)

    def rel(v):
        if isinstance(v, str) and root in v:
            return v.replace(root, "OUT")
        if isinstance(v, list):
            return [rel(x) for x in v]
        if isinstance(v, dict):
            return {k: rel(x) for k, x in v.items()}
        return v

    return {k: rel(v) for k, v in r.items()}


def same_file(a, b):
    if not a.endswith(".fst"):
        return filecmp.cmp(a, b, shallow=False)

    # An FST file records when it was written: compare the signal changes, not the date.
    def vcd(path):
        text = subprocess.run(["fst2vcd", path], capture_output=True, text=True, check=True).stdout
        head, _, rest = text.partition("$date")
        return head + rest.partition("$end")[2]

    return vcd(a) == vcd(b)


def compare(args):
    bad = 0
    for name in CONFIGS:
        a, b = os.path.join(args.a, name), os.path.join(args.b, name)
        problems = []
        files = sorted(f for f in os.listdir(a) if f.endswith((".png", ".fst")))
        if files != sorted(f for f in os.listdir(b) if f.endswith((".png", ".fst"))):
            problems.append("different sets of PNG/FST files")
        for f in files:
            if os.path.exists(os.path.join(b, f)) and not same_file(
                    os.path.join(a, f), os.path.join(b, f)):
                problems.append(f"{f} differs")
        ra = normalized(json.load(open(os.path.join(a, "report.json"))), os.path.abspath(a))
        rb = normalized(json.load(open(os.path.join(b, "report.json"))), os.path.abspath(b))
        if isinstance(ra.get("config"), dict) and isinstance(rb.get("config"), dict):
            both = set(ra["config"]) & set(rb["config"])
            ra["config"] = {k: ra["config"][k] for k in both}
            rb["config"] = {k: rb["config"][k] for k in both}
        for k in sorted(set(ra) | set(rb)):
            if ra.get(k, "<missing>") != rb.get(k, "<missing>"):
                problems.append(f"report.json '{k}': {ra.get(k, '<missing>')} -> {rb.get(k, '<missing>')}")
        print(f"{name}: {'same' if not problems else 'DIFFERS'} ({len(files)} PNG/FST files)")
        for p in problems:
            print(f"    {p}")
        bad += bool(problems)
    return 1 if bad else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("dir")
    r.add_argument("--sim", default="build/sepia-sim")
    c = sub.add_parser("compare")
    c.add_argument("a")
    c.add_argument("b")
    args = ap.parse_args()
    return run(args) if args.cmd == "run" else compare(args)


if __name__ == "__main__":
    sys.exit(main())
