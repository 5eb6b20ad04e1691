#!/usr/bin/env python3
"""RTL mutation score: how many generated mutants of rtl/*.v the RTL tests kill.

Unlike scripts/mutation_check.py (hand-written mutations of the C++, each must be
killed), this script *generates* mutants of the board's Verilog (rtl/sepia_board.f), by
family:
  op        a flipped operator: + -, & |, && ||, == !=, < <=, > >=, << >>, ^ |
  const     an off-by-one constant: a literal N becomes N+1 or N-1 (a 1-bit one flips)
  stuck     a stuck bit: an assignment's bit 0 tied to 1 (`| 1'b1`) or 0 (`& ~1'b1`)
  round     a swapped rounding in the blend core: `+ Half` dropped or made `+ (Half - 1)`,
            round_shift's carry correction dropped
  handshake a dropped handshake term: a valid/ready operand of &&, &, || removed
Not mutated: comments, preprocessor lines, declarations (ports, wires without an
initialiser, parameters), for-loop headers, parameter checks ($error), the assertion
macros and sepia_stream_check.v (assertions only: the tests' checker, not the design).

Each mutant is verilated and tested in a scratch copy of the tree (BUILD/src, its build in
BUILD/src/build, configured once, ccache when installed). Only the Verilated models whose
sources hold the mutated file are rebuilt, object by object through CMake's own
build.make (make stays the judge of what is stale), the model library re-archived and
only the test executables that use those models relinked (their link.txt). Tests run in
stages, cheapest first, and a mutant is killed by the first failing stage:
  1. the unit tests of the mutated file's own models (test_rtl_blend_core, _net, _crc32,
     _csr, _tile_align, _mutants: the one whose models hold the file),
  2. the board: test_rtl_board_top and test_sc_board_conformance (rtl vs golden), on
     Vsepia_board_top and Vsepia_board_top_over rebuilt (the co-simulation's rtl boards
     are the over build; the FST-traced copy stays unmutated: only the tracing case uses
     it).
Every test runs its default cases (`~[slow]`), as ctest's default run does. A test that
runs past --timeout seconds kills the mutant ("killed (timeout)"). A mutant that verilator
or the C++ compiler rejects is counted apart ("rejected"), as are mutants whose text is
identical to the original after normalisation (none are generated). Survivors are listed
with file:line and the change.

usage: scripts/rtl_mutation.py [--build DIR] [--max N] [--seed S] [--files a.v,b.v]
                               [--families op,const,...] [--list] [--timeout S] [-j N]
Exit 0 when the score is at least --goal percent (default 95), 1 otherwise, 2 on a setup
error (the unmutated tests must pass).
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FAMILIES = ("op", "const", "stuck", "round", "handshake")
# Lint warnings a mutant may raise without being wrong Verilog: turned off on the mutated
# file's first line (same line, so line numbers hold). -Wall makes any warning fatal.
LINT_OFF = "".join(f"/*verilator lint_off {w}*/" for w in
                   ("UNUSED", "UNDRIVEN", "WIDTH", "CMPCONST", "UNSIGNED", "UNOPTFLAT"))
# Models each test uses (stage 1 = unit, 2 = board). A test whose models hold the mutated
# file runs; test_rtl_board_top also holds Vsepia_board_top_traced, left unmutated (its
# over-build cases use Vsepia_board_top_over).
TESTS = [
    (1, "test_rtl_blend_core", ["Vsepia_blend_core8", "Vsepia_blend_core12", "Vsepia_blend_core16"]),
    (1, "test_rtl_crc32", [f"Vsepia_crc32_w{b}" for b in range(8, 65, 8)]),
    (1, "test_rtl_net", ["Vsepia_net_tx8", "Vsepia_net_rx8"]),
    (1, "test_rtl_csr", ["Vsepia_csr"]),
    (1, "test_rtl_tile_align", ["Vsepia_tile_align8"]),
    (1, "test_rtl_mutants", ["Vsepia_net_tx8", "Vsepia_net_rx8"]),
    (2, "test_rtl_board_top", ["Vsepia_board_top", "Vsepia_board_top_over"]),
    # The co-simulation's untraced rtl boards are the over build (BoardRtl::kUntracedBuild).
    (2, "test_sc_board_conformance", ["Vsepia_board_top_over"]),
]
# A test's cheap first try on a mutant: only some of its models rebuilt and the cases that
# use only those run. Most mutants die there; the rest get every model and every case.
# (The blend core's three widths take three compiles; its 8-bit cases kill most mutants.)
QUICK = {"test_rtl_blend_core": (["Vsepia_blend_core8"], "blend core, 8 bit*")}
SKIP_FILES = {"sepia_stream_check.v"}
# Mutants shown equivalent (no input can tell them from the original; the reason is in
# rtl/README.md, "Mutation score"): (file, text of the source line stripped, old, new).
# They are counted apart and not built.
ZERO = r"\{\s*[\w()+\-*\s]+\{1'b0\}\s*\}|\d*'[bdh]0+|0|Zero"
ONE = r"\{\s*[\w()+\-*\s]+\{1'b1\}\s*\}|1'b1|MaxVal"
EQUIVALENT = [
    # The saturate divider's last quotient bit: t == d there means num * 2^W = q * M * sa
    # with q odd (M = 2^W - 1), so 2^W would divide sa < 2^W: never; `>` = `>=`.
    ("sepia_blend_core.v", "div_last = p[Width-1:0] | {{(Width - 1){1'b0}}, t >= d};", ">=", ">"),
    # Likewise d | 1 there: t is even, so t >= (d | 1) is t > d when d is even (and no
    # change when d is odd), the `>` just shown equivalent.
    ("sepia_blend_core.v", "d = {1'b0, sa, Zero} - {{(Width + 1){1'b0}}, sa};",
     "{1'b0, sa, Zero} - {{(Width + 1){1'b0}}, sa}",
     "({1'b0, sa, Zero} - {{(Width + 1){1'b0}}, sa}) | 1'b1"),
    # What the divider is loaded with when it is not needed: its quotient is read only for
    # a saturating pixel below the cap (r_sat && !res), the load condition itself.
    ("sepia_blend_core.v", ": {DivW{1'b0}}, r_sa, 1);", "1'b0", "1'b1"),
    # big = N >= M*sa caps the pixel at M. At N == M*sa exactly, `>` leaves it to the
    # divider, whose every step then finds 2N >= N: the quotient is all ones, M as well.
    ("sepia_blend_core.v", "res_d[PixW+k] = num >= {1'b0, r_div};", ">=", ">"),
    # A divider step sets quotient bit Width - st for st in 1..Width-1, never bit 0 (only
    # div_last does), and the load has it clear: bit 0 of a step's output is always 0.
    ("sepia_blend_core.v", "div_step = {t >= d ? r : t[ProdW-1:0], p[Width-1:0] | qb};",
     "{t >= d ? r : t[ProdW-1:0], p[Width-1:0] | qb}",
     "({t >= d ? r : t[ProdW-1:0], p[Width-1:0] | qb}) & ~1'b1"),
    # The aligner's default dst reaches the core only with op src (every state that blends
    # sets bl_dst_o): src multiplies dst by 0, so its value never shows.
    ("sepia_tile_align.v", "bl_dst_o        = {PixW{1'b0}};", "1'b0", "1'b1"),
    # Undetectable at the width the board is verilated (8 bits, PixW = 32): the header
    # word's bits above 32 are zero by construction there; at 12 and 16 bits this check
    # matters and a 12/16-bit receiver model would kill the mutant (not built yet).
    ("sepia_net_rx.v", "wire             w_hi_zero = (rx_tdata_i >> 32) == {PixW{1'b0}};",
     "(rx_tdata_i >> 32) == {PixW{1'b0}}", "((rx_tdata_i >> 32) == {PixW{1'b0}}) | 1'b1"),
]
RTL_LIB = "rtl/CMakeFiles/sepia_rtl.dir"


# ---------------------------------------------------------------- mutant generation

TOKEN = re.compile(r"""
    (?P<num>(?:\d+)?'[sS]?[bBdDhH][0-9a-fA-F_xXzZ]+|\d+)
  | (?P<id>[A-Za-z_$][\w$]*)
  | (?P<op><<<|>>>|===|!==|<=|>=|==|!=|&&|\|\||<<|>>|\+:|-:|[-+*/%&|^~!<>?:=;,(){}\[\]@#.])
  | (?P<sp>\s+)
  | (?P<other>.)
""", re.X)
FLIP = {"+": "-", "-": "+", "&": "|", "|": "&", "&&": "||", "||": "&&", "==": "!=",
        "!=": "==", "<": "<=", "<=": "<", ">": ">=", ">=": ">", "<<": ">>", ">>": "<<",
        "^": "|"}
DECL = re.compile(r"^\s*(input|output|inout|reg|wire|localparam|parameter|integer|genvar|"
                  r"function|endfunction|module|endmodule|task|endtask|\)|`|for\b)")
HANDSHAKE = re.compile(r"valid|ready|advance|take|fire", re.I)


def tokens(code):
    out = []
    for m in TOKEN.finditer(code):
        kind = m.lastgroup
        out.append((kind, m.group(), m.start(), m.end()))
    return out


def parse_number(text):
    """(width or None, value, base letter or None) of a Verilog literal, None if x/z."""
    if "'" not in text:
        return None, int(text), None
    w, rest = text.split("'")
    rest = rest.lstrip("sS")
    base, digits = rest[0].lower(), rest[1:].replace("_", "")
    if re.search(r"[xXzZ]", digits):
        return None
    value = int(digits, {"b": 2, "d": 10, "h": 16}[base])
    return (int(w) if w else None), value, base


def format_number(width, value):
    return f"{width}'d{value}" if width else str(value)


def code_lines(path):
    """(line number, code without its comment) for each line that may be mutated."""
    lines = open(path).read().split("\n")
    out, in_macro, in_check = [], False, False
    for i, line in enumerate(lines, 1):
        code = line.split("//", 1)[0]
        if in_macro:  # a multi-line assertion macro call: skip to its closing paren
            in_macro = code.count("(") - code.count(")") + in_macro > 0 and in_macro
            continue
        if re.match(r"^\s*`SEPIA_ASSERT", code):
            depth = code.count("(") - code.count(")")
            in_macro = depth if depth > 0 else False
            continue
        if re.search(r"begin\s*:\s*g_check", code):
            in_check = True
            continue
        if in_check:
            if re.match(r"^\s*end\b", code):
                in_check = False
            continue
        if not code.strip() or DECL.match(code) and not re.match(r"^\s*wire\b.*=", code):
            continue
        out.append((i, code))
    return lines, out


def replication_spans(toks):
    """Index ranges of tokens inside a replication count ({N{...}} or {(expr){...}})."""
    spans = set()
    for k, (kind, text, _, _) in enumerate(toks):
        if text == "{":
            j = k + 1
            while j < len(toks) and toks[j][0] == "sp":
                j += 1
            if j < len(toks) and toks[j][1] == "(":
                depth, e = 0, j
                while e < len(toks):
                    depth += toks[e][1] == "("
                    depth -= toks[e][1] == ")"
                    if depth == 0:
                        break
                    e += 1
                n = e + 1
                while n < len(toks) and toks[n][0] == "sp":
                    n += 1
                if n < len(toks) and toks[n][1] == "{":
                    spans.update(range(j, e + 1))
            elif j < len(toks) and toks[j][0] in ("num", "id"):
                n = j + 1
                while n < len(toks) and toks[n][0] == "sp":
                    n += 1
                if n < len(toks) and toks[n][1] == "{":
                    spans.add(j)
    return spans


def line_mutants(rel, lineno, code):
    toks = tokens(code)
    skip = replication_spans(toks)
    muts = []

    def add(family, start, end, new, what):
        muts.append({"file": rel, "line": lineno, "family": family, "start": start,
                     "end": end, "new": new, "what": what})

    # Which '<=' are assignments: the first '=' or '<=' at depth 0 of each statement.
    paren = brack = brace = 0
    assigned = False
    bracket_colon = []  # inside [a:b] ranges: constants there are widths, not logic
    for k, (kind, text, s, e) in enumerate(toks):
        if text in "([{" and kind == "op":
            paren += text == "("
            brack += text == "["
            brace += text == "{"
            if text == "[":
                # does this bracket hold a plain ':' (a range, not +: -:)?
                depth, j, colon = 0, k, False
                while j < len(toks):
                    depth += toks[j][1] == "["
                    depth -= toks[j][1] == "]"
                    if depth == 1 and toks[j][1] == ":":
                        colon = True
                    if depth == 0:
                        break
                    j += 1
                bracket_colon.append(colon)
            continue
        if text in ")]}" and kind == "op":
            paren -= text == ")"
            brace -= text == "}"
            if text == "]":
                brack -= 1
                bracket_colon.pop()
            continue
        if text == ";":
            assigned = False
            continue
        in_range = any(bracket_colon)
        if kind == "op" and text in ("=", "<=") and paren == brack == brace == 0 and not assigned:
            assigned = True
            continue
        if k in skip or in_range:
            continue
        if kind == "op" and text in FLIP:
            # Unary '-'/'&'/'|' (after an operator or '('): flipping is still a mutant.
            add("op", s, e, FLIP[text], f"'{text}' -> '{FLIP[text]}'")
        if kind == "num":
            parsed = parse_number(text)
            if parsed is None:
                continue
            width, value, _ = parsed
            if width == 1:
                add("const", s, e, f"1'b{1 - value}", f"{text} -> 1'b{1 - value}")
                continue
            if width is None or value + 1 < (1 << width):
                add("const", s, e, format_number(width, value + 1), f"{text} -> {value + 1}")
            if value > 0:
                add("const", s, e, format_number(width, value - 1), f"{text} -> {value - 1}")

    # Dropped handshake term: a valid/ready operand (optionally negated) of && & ||.
    sig = [t for t in toks if t[0] != "sp"]
    for k, (kind, text, s, e) in enumerate(sig):
        if kind != "op" or text not in ("&&", "&", "||"):
            continue
        # right operand: [!|~] ident, not followed by '[' '(' or '.'
        r = k + 1
        if r < len(sig) and sig[r][1] in ("!", "~"):
            r += 1
        if (r < len(sig) and sig[r][0] == "id" and HANDSHAKE.search(sig[r][1]) and
                (r + 1 >= len(sig) or sig[r + 1][1] not in ("[", "(", "."))):
            add("handshake", s, sig[r][3], "", f"'{code[s:sig[r][3]].strip()}' dropped")
        # left operand: ident [preceded by ! ~], not preceded by ')' ']' or an identifier
        l = k - 1
        if l >= 0 and sig[l][0] == "id" and HANDSHAKE.search(sig[l][1]):
            ls = l - 1 if l >= 1 and sig[l - 1][1] in ("!", "~") else l
            if ls == 0 or sig[ls - 1][1] in ("(", "=", "<=", "?", ":", "&&", "||", ",", "return"):
                add("handshake", sig[ls][2], e, "", f"'{code[sig[ls][2]:e].strip()}' dropped")

    # Stuck bit: an assignment on one line, `lhs = rhs;` / `lhs <= rhs;`, bit 0 tied.
    m = re.match(r"^(\s*(?:assign\s+|wire\s+(?:\[[^\]]*\]\s*)?)?[A-Za-z_][\w]*(?:\[[^\]]*\])?\s*"
                 r"(?:<=|=)\s*)([^;]+);\s*$", code)
    if m and not re.match(r"^\s*(if|else|case|for)\b", code):
        s, e = m.end(1), m.end(2)
        rhs = m.group(2).rstrip()
        add("stuck", s, s + len(rhs), f"({rhs}) | 1'b1", "bit 0 stuck at 1")
        add("stuck", s, s + len(rhs), f"({rhs}) & ~1'b1", "bit 0 stuck at 0")

    # Swapped rounding (the blend core's divide-by-255 rounding: + Half, round_shift).
    for mm in re.finditer(r"\s*\+\s*Half\b", code):
        add("round", mm.start(), mm.end(), "", "'+ Half' dropped (truncate)")
        add("round", mm.start(), mm.end(), " + (Half - 1'b1)", "'+ Half' -> '+ (Half - 1)'")
    mm = re.search(r"(round_shift\s*=\s*hi)\s*\+[^;]*;", code)
    if mm:
        add("round", mm.end(1), mm.end() - 1, "", "round_shift's carry correction dropped")
    return muts


def generate(src_rtl, files, families):
    muts = []
    for rel in files:
        lines, cl = code_lines(os.path.join(src_rtl, rel))
        for lineno, code in cl:
            for m in line_mutants(rel, lineno, code):
                if m["family"] in families:
                    m["old"] = code[m["start"]:m["end"]]
                    if m["old"] != m["new"]:
                        muts.append(m)
    return muts


def apply(text, m):
    lines = text.split("\n")
    line = lines[m["line"] - 1]
    lines[m["line"] - 1] = line[:m["start"]] + m["new"] + line[m["end"]:]
    lines[0] = LINT_OFF + lines[0]
    return "\n".join(lines)


# ---------------------------------------------------------------- the scratch build

def run(cmd, cwd, timeout=None, shell=False):
    try:
        p = subprocess.run(cmd, cwd=cwd, timeout=timeout, capture_output=True, text=True,
                           shell=shell)
        return p.returncode, (p.stdout or "") + (p.stderr or "")
    except subprocess.TimeoutExpired:
        return "timeout", ""


def copy_tree(dst):
    """The tracked files (and uncommitted edits) into dst; only changed files are copied."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=ROOT, check=True, capture_output=True).stdout.split(b"\0")
    for f in files:
        rel = f.decode()
        a, b = os.path.join(ROOT, rel), os.path.join(dst, rel)
        if not rel or not os.path.isfile(a):
            continue
        os.makedirs(os.path.dirname(b), exist_ok=True)
        if not os.path.exists(b) or open(a, "rb").read() != open(b, "rb").read():
            shutil.copy(a, b)  # a fresh mtime, so make sees the change


class Scratch:
    def __init__(self, bdir, jobs):
        self.bdir, self.jobs = bdir, jobs
        self.build_make = os.path.join(bdir, RTL_LIB, "build.make")
        text = open(self.build_make).read()
        # The objects of each model, and each model's Verilog sources (from its verilator
        # command line in build.make), so that nothing here repeats rtl/CMakeLists.txt.
        self.objects, self.sources = {}, {}
        for o in re.findall(rf"^({RTL_LIB}/CMakeFiles/sepia_rtl\.dir/(V\w+)\.dir/[^:\s]+\.o):",
                            text, re.M):
            self.objects.setdefault(o[1], []).append(o[0])
        for cmdline in re.findall(r"verilator_bin .*--prefix (\S+) .*", text):
            pass
        for m in re.finditer(r"verilator_bin .*?--prefix (\S+) (.*)", text):
            self.sources[m.group(1)] = {os.path.basename(w) for w in m.group(2).split()
                                        if w.endswith(".v")}
        self.dirty = set()  # models whose objects were last built from a mutant

    def models_of(self, vfile):
        return {p for p, s in self.sources.items() if vfile in s}

    def rebuild(self, models):
        """Rebuilds those models' objects from the current sources and re-archives."""
        objs = sorted({o for p in models for o in self.objects[p]})
        started = time.time()
        rc, out = run(["make", "-j", str(self.jobs), "-f", self.build_make, *objs], self.bdir)
        if rc != 0:
            return False, out
        # A mutant that changed the set of files verilator writes would leave a stale or
        # missing object: check, so that such a mutant is not judged on the wrong code.
        for p in models:
            vdir = os.path.join(self.bdir, RTL_LIB, f"{p}.dir")
            have = {f for f in os.listdir(vdir) if f.endswith(".cpp")}
            known = {os.path.basename(o)[:-2] for o in self.objects[p]}
            # A file an earlier mutant's verilator run wrote (a constant pool, say) stays
            # behind: older than this rebuild, it is stale, not this mutant's; removed.
            for f in sorted(have - known):
                if os.path.getmtime(os.path.join(vdir, f)) < started:
                    os.remove(os.path.join(vdir, f))
                    have.discard(f)
            if have - known:
                return False, f"verilator wrote files the build does not know: {have - known}"
        rc, out = run(f"rm -f libsepia_rtl.a && sh {RTL_LIB.split('/', 1)[1]}/link.txt",
                      os.path.join(self.bdir, "rtl"), shell=True)
        return rc == 0, out

    def relink(self, test):
        d = os.path.join(self.bdir, "tests")
        rc, out = run(f"sh CMakeFiles/{test}.dir/link.txt", d, shell=True)
        return rc == 0, out

    def run_test(self, test, timeout, spec="~[slow]"):
        exe = os.path.join(self.bdir, "tests", test)
        if not test.startswith("test_sc_"):
            return run([exe, spec], self.bdir, timeout)
        # SystemC elaborates once a process: each case alone (as ctest runs them), only the
        # rtl board's (TEMPLATE_TEST_CASE "... - Rtl"; the timed model's use no RTL).
        # Catch2 2.x exits with the number of names listed: the list is the answer.
        rc, out = run([exe, "--list-test-names-only", "~[slow]"], self.bdir, timeout)
        if rc == "timeout":
            return rc, out
        names = [n for n in out.splitlines() if n.endswith(" - Rtl")]
        if not names:
            return 1, f"{test}: no '- Rtl' test cases"
        deadline = time.time() + timeout
        for n in names:
            spec = re.sub(r"([\\,\[\]])", r"\\\1", n)
            rc, out = run([exe, spec], self.bdir, max(1, deadline - time.time()))
            if rc != 0:
                return rc, out
        return 0, ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build", "rtl-mutation"),
                    help="scratch folder (default build/rtl-mutation)")
    ap.add_argument("--max", type=int, default=0, help="test a sample of N mutants (0: all)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the sample")
    ap.add_argument("--files", default="", help="comma-separated rtl/ files (default: all)")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--only", default="", help="comma-separated mutant ids (from --list)")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--timeout", type=int, default=300, help="seconds a test may run")
    ap.add_argument("--goal", type=float, default=95.0)
    ap.add_argument("-j", type=int, default=2, help="build jobs")
    a = ap.parse_args()

    families = set(a.families.split(","))
    if families - set(FAMILIES):
        print(f"rtl_mutation: unknown family {', '.join(families - set(FAMILIES))} "
              f"(families: {', '.join(FAMILIES)})", file=sys.stderr)
        return 2
    board = [l.split("//")[0].strip() for l in open(os.path.join(ROOT, "rtl", "sepia_board.f"))]
    board = [f for f in board if f and f not in SKIP_FILES]
    files = a.files.split(",") if a.files else board
    for f in files:
        if f not in board:
            print(f"rtl_mutation: --files: {f} is not a mutated board source "
                  f"({', '.join(board)})", file=sys.stderr)
            return 2
    muts = generate(os.path.join(ROOT, "rtl"), files, families)
    texts = {f: open(os.path.join(ROOT, "rtl", f)).read().split("\n") for f in files}
    # Each file's named literal constants (localparam [2:0] SSkip = 3'd5, ...), so that a
    # bit stuck at the value a named constant already has is known for what it is.
    named = {f: {n: parse_number(v)[1] for n, v in
                 re.findall(r"\b([A-Z]\w*)\s*=\s*(\d+'[bdh][0-9a-fA-F_]+)\s*[,;]",
                            "\n".join(t.split("//")[0] for t in texts[f]))}
             for f in files}
    for i, m in enumerate(muts):
        m["id"] = i
        key = (m["file"], texts[m["file"]][m["line"] - 1].strip(), m["old"], m["new"])
        # A bit stuck at the value it already has: an all-zero / all-one constant.
        noop = m["family"] == "stuck" and (
            m["new"].endswith("& ~1'b1") and re.fullmatch(ZERO, m["old"]) or
            m["new"].endswith("| 1'b1") and re.fullmatch(ONE, m["old"]))
        value = named[m["file"]].get(m["old"])
        if m["family"] == "stuck" and value is not None:
            noop = (value & 1) == (1 if m["new"].endswith("| 1'b1") else 0)
        m["equivalent"] = key in EQUIVALENT or bool(noop)
    population = len(muts)
    by_family = {f: sum(m["family"] == f for m in muts) for f in FAMILIES}
    print(f"rtl_mutation: {population} mutants of {len(files)} files ("
          + ", ".join(f"{f} {n}" for f, n in by_family.items() if f in families) + ")")
    if a.only:
        ids = {int(x) for x in a.only.split(",")}
        muts = [m for m in muts if m["id"] in ids]
    elif a.max and a.max < len(muts):
        muts = sorted(random.Random(a.seed).sample(muts, a.max), key=lambda m: m["id"])
        print(f"rtl_mutation: a sample of {len(muts)} (--max {a.max} --seed {a.seed})")
    # Drawn from the whole population (so a sample stays the same when a mutant is found
    # equivalent); the equivalent ones are then set aside, not built.
    equivalent = [m for m in muts if m["equivalent"]]
    if a.list:
        for m in muts:
            print(f"#{m['id']} {m['family']:9s} rtl/{m['file']}:{m['line']}: "
                  f"'{m['old']}' -> '{m['new']}' ({m['what']})"
                  + (" [equivalent]" if m["equivalent"] else ""))
        return 0
    muts = [m for m in muts if not m["equivalent"]]

    t0 = time.time()
    scratch = os.path.abspath(a.build)
    src = os.path.join(scratch, "src")
    bdir = os.path.join(src, "build")  # same depth below src as build/ below the tree: ccache hits
    os.makedirs(src, exist_ok=True)
    copy_tree(src)
    launcher = []
    if shutil.which("ccache"):
        launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    rc, out = run(["cmake", "-S", src, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release", *launcher], ROOT)
    if rc != 0:
        print(f"rtl_mutation: configuring the scratch copy failed:\n{out[-3000:]}", file=sys.stderr)
        return 2
    have_tests = set(os.path.basename(p)[:-4] for p in os.listdir(os.path.join(src, "tests")))
    tests = [t for t in TESTS if t[1] in have_tests]
    rc, out = run(["cmake", "--build", bdir, "-j", str(a.j), "--target", *[t[1] for t in tests]], ROOT)
    if rc != 0:
        print(f"rtl_mutation: the unmutated scratch build failed:\n{out[-3000:]}", file=sys.stderr)
        return 2
    sc = Scratch(bdir, a.j)
    base_time = {}
    for _, t, _ in tests:
        t1 = time.time()
        rc, out = sc.run_test(t, a.timeout)
        base_time[t] = time.time() - t1
        if rc != 0:
            print(f"rtl_mutation: unmutated, {t} fails ({rc}):\n{out[-3000:]}", file=sys.stderr)
            return 2
    print("rtl_mutation: unmutated tests pass (" +
          ", ".join(f"{t} {s:.0f} s" for t, s in base_time.items()) + ")", flush=True)

    killed = timeouts = rejected = 0
    survivors, rejects = [], []
    order = sorted(muts, key=lambda m: (m["file"], m["line"]))  # a file's mutants together
    for i, m in enumerate(order, 1):
        path = os.path.join(src, "rtl", m["file"])
        original = open(path).read()
        t1 = time.time()
        mine = sc.models_of(m["file"])
        verdict, by = "SURVIVED", ""
        try:
            with open(path, "w") as f:
                f.write(apply(original, m))
            stages = []
            for stage in (1, 2):
                stage_tests = [(t, set(ms), "~[slow]") for s, t, ms in tests
                               if s == stage and set(ms) & mine]
                quick = [(t, set(QUICK[t][0]), QUICK[t][1]) for t, ms, _ in stage_tests
                         if t in QUICK and set(QUICK[t][0]) & mine]
                stages += [quick] if quick else []
                stages += [stage_tests] if stage_tests else []
            for stage_tests in stages:
                need = set().union(*[ms & set(sc.objects) for _, ms, _ in stage_tests])
                # Rebuild the mutated file's models, and any model a test here uses that an
                # earlier mutant left dirty (rebuilt from the unmutated source now).
                rebuild = {p for p in need if p in mine or p in sc.dirty}
                ok, out = sc.rebuild(rebuild)
                sc.dirty -= rebuild
                sc.dirty |= rebuild & mine
                for t, _, _ in stage_tests:
                    ok = ok and sc.relink(t)[0]
                if not ok:
                    verdict = "rejected"
                    break
                for t, _, spec in stage_tests:
                    rc, _ = sc.run_test(t, a.timeout, spec)
                    if rc != 0:
                        verdict = "killed (timeout)" if rc == "timeout" else "killed"
                        by = t
                        break
                if verdict != "SURVIVED":
                    break
        finally:
            with open(path, "w") as f:
                f.write(original)
        if verdict.startswith("killed"):
            killed += 1
            timeouts += verdict == "killed (timeout)"
        elif verdict == "rejected":
            rejected += 1
            rejects.append(m)
        else:
            survivors.append(m)
        print(f"[{i}/{len(order)}] {verdict:16s} #{m['id']} {m['family']} rtl/{m['file']}:"
              f"{m['line']}: '{m['old']}' -> '{m['new']}' {by} {time.time() - t1:.0f} s",
              flush=True)
    # Leave the scratch build unmutated.
    if sc.dirty:
        sc.rebuild(sc.dirty)
        for _, t, ms in tests:
            if set(ms) & sc.dirty:
                sc.relink(t)
    judged = killed + len(survivors)
    score = 100.0 * killed / judged if judged else 100.0
    print(f"rtl_mutation: population {population}, tested {len(order)}: killed {killed}/{judged} "
          f"({score:.1f}%; {timeouts} by timeout), rejected by verilator/compiler {rejected}, "
          f"equivalent (listed, not built) {len(equivalent)}, in {time.time() - t0:.0f} s")
    for m in survivors:
        print(f"rtl_mutation: survivor #{m['id']} rtl/{m['file']}:{m['line']}: {m['family']}: "
              f"'{m['old']}' -> '{m['new']}' ({m['what']})")
    for m in rejects:
        print(f"rtl_mutation: rejected #{m['id']} rtl/{m['file']}:{m['line']}: "
              f"'{m['old']}' -> '{m['new']}'")
    return 0 if score >= a.goal else 1


if __name__ == "__main__":
    sys.exit(main())
