#!/usr/bin/env python3
"""Mutation check: shows that the tests can fail.

Each mutation in tests/mutations.json is one small textual change to one source file
(an operator flipped, a stage dropped, a check ignored: the defects the tests are meant
to catch). The script copies the tree to a scratch folder, builds the targets the
mutations need, runs every named test once unmutated (it must pass), then for each
mutation: applies it, rebuilds, runs the test (it must now fail: the mutant is "killed"),
and restores the file. It prints one line a mutant and `killed K/N`, and exits non-zero
if any mutant survives, does not build, or no longer applies to the code.

usage: scripts/mutation_check.py [--scratch DIR] [--only NAME[,NAME...]] [--list] [--validate] [-j N]

--validate only checks the list against the tree (every name once, every mutation's text
in its file exactly once), with no build: the default test run does that, so a refactor
that leaves a mutation behind fails at once rather than in the slow run.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_mutations(path):
    with open(path) as f:
        muts = json.load(f)
    names = set()
    for m in muts:
        for key in ("name", "file", "old", "new", "targets", "test"):
            if key not in m:
                sys.exit(f"mutation_check: {path}: a mutation has no '{key}': {m}")
        if m["name"] in names:
            sys.exit(f"mutation_check: {path}: mutation '{m['name']}' is listed twice")
        names.add(m["name"])
    return muts


def copy_tree(dst):
    """The tracked files (and uncommitted edits to them) into dst/src."""
    src = os.path.join(dst, "src")
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=ROOT, check=True, capture_output=True).stdout.split(b"\0")
    tracked = {f.decode() for f in files if f}
    # Files the tree no longer has go, so the scratch copy is the tree and nothing else.
    for dirpath, _, names in os.walk(src):
        for n in names:
            rel = os.path.relpath(os.path.join(dirpath, n), src)
            if rel not in tracked:
                os.remove(os.path.join(dirpath, n))
    for rel in tracked:
        a, b = os.path.join(ROOT, rel), os.path.join(src, rel)
        if not os.path.isfile(a):
            continue
        os.makedirs(os.path.dirname(b), exist_ok=True)
        # Copy only what changed, so a second run rebuilds little.
        if not os.path.exists(b) or open(a, "rb").read() != open(b, "rb").read():
            shutil.copy(a, b)  # a fresh mtime, so make rebuilds what it changed
    return src


def check_applies(muts, tree, listing):
    """Every mutation's text is in its file exactly once."""
    for m in muts:
        path = os.path.join(tree, m["file"])
        if not os.path.isfile(path):
            sys.exit(f"mutation_check: '{m['name']}': no file {m['file']}: "
                     f"update {os.path.relpath(listing, ROOT)}")
        n = open(path).read().count(m["old"])
        if n != 1:
            sys.exit(f"mutation_check: '{m['name']}': {m['file']} holds its text {n} times "
                     f"(must be once): update {os.path.relpath(listing, ROOT)}")


def run(cmd, cwd, timeout=None, quiet=True):
    try:
        p = subprocess.run(cmd, cwd=cwd, timeout=timeout, capture_output=quiet, text=True)
        return p.returncode, (p.stdout or "") + (p.stderr or "")
    except subprocess.TimeoutExpired:
        return "timeout", ""


def build(build_dir, targets, jobs):
    if not targets:  # a test that builds nothing (a formal proof reads the RTL itself)
        return True, ""
    rc, out = run(["cmake", "--build", build_dir, "-j", str(jobs), "--target", *targets], ROOT)
    return rc == 0, out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scratch", default=os.path.join(ROOT, "build", "mutation"),
                    help="scratch folder (default build/mutation)")
    ap.add_argument("--mutations", default=os.path.join(ROOT, "tests", "mutations.json"))
    ap.add_argument("--only", default="", help="comma-separated mutation names")
    ap.add_argument("--list", action="store_true", help="list the mutations and exit")
    ap.add_argument("--validate", action="store_true",
                    help="check that every mutation applies to the tree once, build nothing")
    ap.add_argument("-j", type=int, default=os.cpu_count() or 2, help="build jobs")
    ap.add_argument("--timeout", type=int, default=600, help="seconds a test may run")
    a = ap.parse_args()

    muts = load_mutations(a.mutations)
    if a.only:
        wanted = set(a.only.split(","))
        unknown = wanted - {m["name"] for m in muts}
        if unknown:
            sys.exit(f"mutation_check: --only names unknown mutations: {', '.join(sorted(unknown))}")
        muts = [m for m in muts if m["name"] in wanted]
    if a.list:
        for m in muts:
            print(f"{m['name']}: {m['file']}: {m.get('why', '')}")
        return 0

    if a.validate:
        check_applies(muts, ROOT, a.mutations)
        print(f"mutation_check: {len(muts)} mutations, each applies once")
        return 0

    t0 = time.time()
    os.makedirs(a.scratch, exist_ok=True)
    src = copy_tree(a.scratch)
    bdir = os.path.join(a.scratch, "build")
    configure = ["cmake", "-S", src, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release"]
    # The scratch copy is a full build; with ccache (when installed and not already chosen
    # through the environment) a rerun, or a tree like one built before, takes minutes, not
    # the 20 of a cold -j1 build.
    if shutil.which("ccache") and "CMAKE_CXX_COMPILER_LAUNCHER" not in os.environ:
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    rc, out = run(configure, ROOT)
    if rc != 0:
        sys.exit(f"mutation_check: configuring the scratch copy failed:\n{out}")

    check_applies(muts, src, a.mutations)

    targets = sorted({t for m in muts for t in m["targets"]})
    print(f"mutation_check: building {len(targets)} targets in {bdir}", flush=True)
    ok, out = build(bdir, targets, a.j)
    if not ok:
        sys.exit(f"mutation_check: the unmutated scratch build failed:\n{out[-4000:]}")
    tests = []
    for m in muts:
        if m["test"] not in tests:
            tests.append(m["test"])
    for t in tests:
        # A Catch2 filter that matches nothing passes: make that a failure.
        rc, out = run(t + (["-w", "NoTests"] if t[0].startswith("tests/") else []), bdir, a.timeout)
        if rc != 0:
            sys.exit(f"mutation_check: unmutated, the test fails ({rc}): {' '.join(t)}\n{out[-4000:]}")
    print(f"mutation_check: {len(tests)} tests pass unmutated", flush=True)

    killed, bad = 0, []
    for i, m in enumerate(muts, 1):
        path = os.path.join(src, m["file"])
        original = open(path).read()
        t1 = time.time()
        try:
            with open(path, "w") as f:
                f.write(original.replace(m["old"], m["new"], 1))
            ok, out = build(bdir, m["targets"], a.j)
            if not ok:
                verdict = "DOES NOT BUILD"
                bad.append(m["name"])
            else:
                rc, _ = run(m["test"], bdir, a.timeout)
                if rc == 0:
                    verdict = "SURVIVED"
                    bad.append(m["name"])
                else:
                    verdict = "killed" + (" (timeout)" if rc == "timeout" else "")
                    killed += 1
        finally:
            with open(path, "w") as f:
                f.write(original)
        print(f"[{i}/{len(muts)}] {verdict:14s} {m['name']} ({m['file']}; "
              f"{' '.join(m['test'])}) {time.time() - t1:.0f} s", flush=True)
    build(bdir, targets, a.j)  # leave the scratch build unmutated
    print(f"mutation_check: killed {killed}/{len(muts)} in {time.time() - t0:.0f} s")
    if bad:
        print(f"mutation_check: not killed: {', '.join(bad)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
