#!/usr/bin/env bash
# Where the Verilated board top's cycles go (issue 14, board speed; bench/README.md,
# "Profile of the board top"). Verilates rtl/sepia_board_top.v (8-bit channels, the over
# build's OpMask unless given) on its own with bench/profile_board.cpp's bare loop, twice:
#   1. as rtl/CMakeLists.txt builds it (its Verilator flags, C++ at -O3): instructions a
#      bare cycle, all, in the input-combinational region (_ico_, run on every eval) and in
#      the clock edge's region (_nba_), clocked as BoardDriver clocks it (one eval a cycle,
#      drivers/clock_edge_memory.h) and, for comparison, with an eval at clk 0 as well;
#   2. with verilator --prof-cfuncs (each always block and assign its own function, named
#      after its module and line), C++ at -O2 -fno-inline so that the functions stay apart:
#      each module's share of the instructions, and the hottest blocks.
# valgrind's callgrind counts the instructions (exact, whatever the machine's load: on a
# shared VM without hardware counters, the one stable measure; perf samples by the clock
# there). Wall-clock cycles/s of the same loop are printed too, for what the load allows.
#   bench/profile_board.sh [--cycles N] [--op-mask VALUE] [--rtl DIR] [--dir DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=20000
mask="17'd10"
rtl=$PWD/rtl
dir=$PWD/build/profile_board
while [ $# -gt 0 ]; do
  case $1 in
    --cycles) cycles=$2; shift 2 ;;
    --op-mask) mask=$2; shift 2 ;;
    --rtl) rtl=$(cd "$2" && pwd); shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    *) echo "profile_board: unknown argument $1 (see the header)" >&2; exit 2 ;;
  esac
done
for tool in verilator valgrind callgrind_annotate make; do
  command -v $tool > /dev/null || { echo "profile_board: $tool not found" >&2; exit 1; }
done
mapfile -t sources < <(sed -e 's|//.*||' -e 's/[[:space:]]//g' -e '/^$/d' -e "s|^|$rtl/|" "$rtl/sepia_board.f")
# rtl/CMakeLists.txt's SEPIA_VERILATOR_ARGS, and the board's parameters
vflags=(-Wall -O3 --x-assign fast --x-initial fast --assert -DSEPIA_ASSERT "-I$rtl"
        --top-module sepia_board_top -GWidth=8 "-GOpMask=$mask" --prefix Vprof)
main=$PWD/bench/profile_board.cpp

build() {  # build NAME OPT [verilator flags...]
  local name=$1 opt=$2
  shift 2
  rm -rf "${dir:?}/${name:?}"
  verilator --cc --exe "${vflags[@]}" "$@" --Mdir "$dir/$name" "${sources[@]}" "$main" \
    -CFLAGS "-I$PWD/drivers" -o profile_board > "$dir/$name.log" 2>&1
  make -C "$dir/$name" -f Vprof.mk VM_PROFC=0 OPT_FAST="$opt" OPT_GLOBAL="$opt" OPT_SLOW=-O1 \
    profile_board >> "$dir/$name.log" 2>&1
}
count() {  # count NAME CYCLES [settle]: callgrind's output file
  valgrind --tool=callgrind --callgrind-out-file="$dir/$1.$2${3:-}.cg" "$dir/$1/profile_board" \
    "$2" ${3:-} > /dev/null 2>> "$dir/$1.log"
  echo "$dir/$1.$2${3:-}.cg"
}
mkdir -p "$dir"
echo "profile_board: OpMask $mask, $cycles cycles, rtl $rtl"
build flat -O3 || { echo "profile_board: build failed, see $dir/flat.log" >&2; exit 1; }
build split "-O2 -fno-inline" --prof-cfuncs || {
  echo "profile_board: build failed, see $dir/split.log" >&2; exit 1; }
echo "wall clock (load $(cut -d' ' -f1-3 /proc/loadavg)): $("$dir/flat/profile_board" 1000000)," \
  "with the low-phase eval $("$dir/flat/profile_board" 1000000 settle)"
python3 - "$cycles" "$(count flat "$cycles")" "$(count flat 0)" \
  "$(count split "$cycles")" "$(count split 0)" "$(count flat "$cycles" settle)" <<'EOF'
import collections, re, subprocess, sys
n = int(sys.argv[1])

def functions(path):
    out = subprocess.run(["callgrind_annotate", "--threshold=100", path],
                         capture_output=True, text=True, check=True).stdout
    fn = collections.Counter()
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*?:(\S+?)\(", line)
        if m and "PROGRAM TOTALS" not in line:
            fn[m.group(2)] += int(m.group(1).replace(",", ""))
    return fn

def per_cycle(run, base):
    a, b = functions(run), functions(base)
    return {k: (a[k] - b.get(k, 0)) / n for k in a}

flat = per_cycle(sys.argv[2], sys.argv[3])
total = sum(flat.values())
ico = sum(v for k, v in flat.items() if "_ico_" in k)
nba = sum(v for k, v in flat.items() if "_nba_" in k)
print(f"as built (-O3): {total:.0f} instructions a bare cycle: {ico:.0f} in _ico_, "
      f"{nba:.0f} in _nba_, {total - ico - nba:.0f} in the scheduler and the loop")
settled = per_cycle(sys.argv[6], sys.argv[3])
print(f"  with an eval at clk 0 as well: {sum(settled.values()):.0f} "
      f"({sum(v for k, v in settled.items() if '_ico_' in k):.0f} in _ico_, both evals)")
split = per_cycle(sys.argv[4], sys.argv[5])
stotal = sum(split.values())
mods, blocks = collections.Counter(), collections.Counter()
for k, v in split.items():
    m = re.search(r"_(ico|nba|act)_sequent__\w+?__PROF__(\w+?)__l(\d+)", k)
    if m:
        mods[m.group(2)] += v
        blocks[f"{m.group(2)}.v:{m.group(3)} ({m.group(1)})"] += v
    else:
        mods["(scheduler, eval, the loop)"] += v
print(f"--prof-cfuncs, -O2 -fno-inline: {stotal:.0f} instructions a cycle, by module:")
for k, v in mods.most_common():
    print(f"  {100 * v / stotal:5.1f}%  {k}")
print("hottest blocks:")
for k, v in blocks.most_common(10):
    print(f"  {100 * v / stotal:5.1f}%  {k}")
EOF
