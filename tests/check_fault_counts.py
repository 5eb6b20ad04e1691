#!/usr/bin/env python3
"""For the same seed, rtl and model agree on every fault count and every frame status.

check_fault_counts.py --sim build/sepia-sim --out DIR -- ARGS...
runs `sepia-sim ARGS --fidelity model` and `--fidelity rtl` (each --out DIR/<level>) and
compares the delivery counts (totals and per frame), the frame statuses, their reasons and
missing bricks, and the summary's counts by status. Any key missing from either report, or
differing, fails with both values named. Timing keys are not compared: rtl and model
differ by design in when things happen, not in what happens.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

COUNTS = ["retries", "crc_errors", "timeouts", "failovers", "nacks", "duplicates",
          "acks_lost", "nacks_lost"]
KEYS = (COUNTS + [k + "_per_frame" for k in COUNTS] +
        ["acks", "lost_tiles", "frame_status_per_frame", "missing_bricks_per_frame",
         "lost_reason_per_frame", "frames_ok", "frames_recovered", "frames_degraded",
         "frames_lost"])


def run(sim, args, level, out):
    shutil.rmtree(out, ignore_errors=True)
    cmd = [sim] + args + ["--fidelity", level, "--out", out]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout, p.stderr))
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("args", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    args = [x for x in a.args if x != "--"]
    r = {lv: run(a.sim, args, lv, os.path.join(a.out, lv)) for lv in ("model", "rtl")}
    bad = []
    for k in KEYS:
        if k not in r["model"] or k not in r["rtl"]:
            bad.append("%s: missing (model %s, rtl %s)" % (k, k in r["model"], k in r["rtl"]))
        elif r["model"][k] != r["rtl"][k]:
            bad.append("%s: model %s, rtl %s" % (k, r["model"][k], r["rtl"][k]))
    if r["rtl"].get("answer_mismatches", 1) != 0:
        bad.append("answer_mismatches: rtl %s" % r["rtl"].get("answer_mismatches"))
    if bad:
        sys.exit("FAIL: rtl and model differ\n  " + "\n  ".join(bad))
    print("rtl = model in %d keys: frames ok/recovered/degraded/lost %s, retries %s, timeouts %s"
          % (len(KEYS), [r["rtl"][k] for k in ("frames_ok", "frames_recovered",
                                                  "frames_degraded", "frames_lost")],
             r["rtl"]["retries"], r["rtl"]["timeouts"]))


if __name__ == "__main__":
    main()
