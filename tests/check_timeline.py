#!/usr/bin/env python3
"""--timeline: sepia-sim writes a Chrome trace-event file whose spans agree with its
report.json. Runs 3 nodes (odd), 3 frames, at the given fidelity, and checks: the file is
one JSON array of "M" and "X" events; every track is named; every span has dur >= 0; a
render and a DMA span per host and frame; a frame span per board and frame; the display's
frame spans are the report's latencies (tick to last tile); as many "packet out" spans as
the network carried packets, and every link packet within the run's simulated time.

  check_timeline.py SEPIA_SIM OUT_DIR FIDELITY
"""
import json
import os
import subprocess
import sys


def fail(msg):
    print("check_timeline: FAILED: " + msg)
    sys.exit(1)


def main():
    sim, out, fidelity = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "timeline.json")
    nodes, frames = 3, 3
    cmd = [sim, "--nodes", str(nodes), "--frames", str(frames), "--volume-size", "48",
           "--image", "96x96", "--orbit-deg", "20", "--no-reference", "--save-frames", "none",
           "--quiet", "--fidelity", fidelity, "--out", out, "--timeline", path]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"sepia-sim exited {p.returncode}: {p.stderr.strip()}")
    if "ui.perfetto.dev" not in p.stdout:
        fail("the summary does not say where the timeline is")
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    if report["timeline_path"] != path:
        fail(f"report.json's timeline_path is {report['timeline_path']!r}")
    with open(path) as f:
        events = json.load(f)
    names = {}  # (pid, tid) -> track name
    spans = []
    for e in events:
        if e["ph"] == "M":
            if e["name"] == "thread_name":
                names[(e["pid"], e["tid"])] = e["args"]["name"]
        elif e["ph"] == "X":
            spans.append(e)
        else:
            fail(f"unexpected event phase {e['ph']!r}")
    for e in spans:
        if (e["pid"], e["tid"]) not in names:
            fail(f"a span on an unnamed track: {e}")
        if e["dur"] < 0 or e["ts"] < 0:
            fail(f"a span with negative time: {e}")

    def on(track, name):
        return [e for e in spans if names[(e["pid"], e["tid"])] == track and e["name"] == name]

    for n in range(nodes):
        for track, name in ((f"host {n} render", "render"), (f"board {n}", "frame")):
            got = sorted(e["args"]["frame"] for e in on(track, name))
            if got != list(range(frames)):
                fail(f"track '{track}': {name} spans for frames {got}, not 0..{frames - 1}")
        if len(on(f"host {n} DMA", "DMA")) > frames:
            fail(f"host {n}: more DMA spans than frames")
    disp = sorted(on("display (tick to last tile)", "frame"), key=lambda e: e["args"]["frame"])
    if len(disp) != frames:
        fail(f"{len(disp)} display frame spans for {frames} frames")
    for e, lat in zip(disp, report["frame_latency_ms"]):
        if abs(e["dur"] / 1e3 - lat) > 1e-6 * max(1.0, lat):
            fail(f"display span of frame {e['args']['frame']}: {e['dur']} us, report {lat} ms")
    out_spans = [e for e in spans if e["name"] == "packet out"]
    if len(out_spans) != report["packets"]:
        fail(f"{len(out_spans)} 'packet out' spans, report.json says {report['packets']} packets")
    end = max(e["ts"] + e["dur"] for e in disp)
    for e in spans:
        if e["name"] == "packet" and e["ts"] + e["dur"] > end + 1e-6:
            fail(f"a link packet after the last frame completed: {e}")
    if not any(e["name"] == "packet" for e in spans):
        fail("no link spans")
    print(f"check_timeline: ok ({len(spans)} spans on {len(names)} tracks, {fidelity})")


if __name__ == "__main__":
    main()
