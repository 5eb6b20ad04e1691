#!/usr/bin/env python3
"""Frames stream: a run of 10^5 frames peaks at no more than 10% above the resident memory
of a run of 10^3 (model level, a small scene, --save-frames none). Each frame is rendered
in the loop, checked at the display and dropped. The per-frame results (report.json's
arrays: latency, status, active tiles, axis, PSNR) are FrameLogs (systemc/frame_log.h),
which keep a chunk in memory and the rest in a temporary file. Measured 2026-12-22: 14.33
against 13.95 MB, 1.027, 4.0 bytes a frame (held in memory they were 14 bytes a frame,
and the ratio 1.13).

With FRAMES_SHORT and FRAMES_LONG given, the same two runs are held instead to at most
MAX_BYTES_PER_FRAME of growth (default 200) between them: the default test run's quick check
(500 and 5000 frames, seconds) that still catches a leak of a few hundred bytes a frame,
which a ratio over so few frames would not.

usage: check_streaming_memory.py SIM OUT_DIR [FRAMES_SHORT FRAMES_LONG [MAX_BYTES_PER_FRAME]]
"""
import json
import subprocess
import sys

sim, out = sys.argv[1], sys.argv[2]
short, long_ = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (1000, 100000)
max_per_frame = (float(sys.argv[5]) if len(sys.argv) > 5 else 200.0) if len(sys.argv) > 4 else None
rss = {}
for n in (short, long_):
    cmd = [sim, "--fidelity", "model", "--nodes", "2", "--volume-size", "48", "--image", "64x64",
           "--frames", str(n), "--save-frames", "none", "--no-reference", "--quiet",
           "--out", f"{out}/frames_{n}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"the {n}-frame run exited {p.returncode}: {p.stderr}")
    r = json.load(open(f"{out}/frames_{n}/report.json"))
    if not r["bitexact_vs_golden"] or len(r["frame_latency_ms"]) != n:
        sys.exit(f"the {n}-frame run is not bit-exact or lacks frames")
    rss[n] = r["peak_rss_mb"]
    print(f"{n} frames: peak RSS {rss[n]:.2f} MB, wall {r['wall_seconds']:.1f} s")
ratio = rss[long_] / rss[short]
per_frame = (rss[long_] - rss[short]) * 1024 * 1024 / (long_ - short)
if max_per_frame is None:
    print(f"peak RSS {long_} / {short} frames: {ratio:.3f} (must be at most 1.10); "
          f"growth {per_frame:.1f} bytes a frame")
    sys.exit(0 if ratio <= 1.10 else 1)
print(f"peak RSS {long_} / {short} frames: {ratio:.3f}; growth {per_frame:.1f} bytes a frame "
      f"(must be at most {max_per_frame:g})")
sys.exit(0 if per_frame <= max_per_frame else 1)
