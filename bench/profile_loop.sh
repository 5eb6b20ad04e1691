#!/usr/bin/env bash
# Instructions a cycle of the over build, bare and in BoardDriver's plain loop, counted by
# valgrind's callgrind in bench_board_speed itself (bench/README.md, "Profile of the board
# top"): exact, whatever the machine's load, so two binaries compare on a shared machine.
#   bench/profile_loop.sh [BENCH_BINARY] [--cycles N]
# (default build/bench/bench_board_speed, 65536 cycles). Prints, for the over build:
#   bare:  BoardDriver::bare_cycles_per_second's instructions / its cycles;
#   loop:  plain_loop_cycles_per_second's, less the frame's inputs' building (not timed,
#          drivers/speed_anchor.cpp: frame_inputs, the packets with zlib's CRC and the DMA
#          tiles; in binaries before 2026-12-22 11:00 UTC, packet::build) / the cycles clocked;
#   and their ratio, the instruction count's form of the aim "loop within 1.25x of bare".
# A binary without --build (before 2026-12-22) is not supported.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bench/bench_board_speed
cycles=65536
while [ $# -gt 0 ]; do
  case $1 in
    --cycles) cycles=$2; shift 2 ;;
    -*) echo "profile_loop: unknown option $1 (see the header)" >&2; exit 2 ;;
    *) bin=$1; shift ;;
  esac
done
for tool in valgrind callgrind_annotate; do
  command -v $tool > /dev/null || { echo "profile_loop: $tool not found" >&2; exit 1; }
done
[ -x "$bin" ] || { echo "profile_loop: $bin is not an executable" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
run=("$bin" --cycles "$cycles" --repeats 1 --build over)
valgrind --tool=callgrind --toggle-collect='sepia::plain_loop_cycles_per_second*' \
  --callgrind-out-file="$dir/loop.cg" "${run[@]}" > "$dir/loop.txt" 2> "$dir/loop.log"
valgrind --tool=callgrind --toggle-collect='sepia::BoardDriver::bare_cycles_per_second*' \
  --callgrind-out-file="$dir/bare.cg" "${run[@]}" > /dev/null 2> "$dir/bare.log"
clocked=$(grep -o 'clocks [0-9]*' "$dir/loop.txt" | cut -d' ' -f2)
[ -n "$clocked" ] || { echo "profile_loop: $bin did not say how many cycles it clocked" >&2; exit 1; }
python3 - "$dir" "$clocked" "$cycles" <<'EOF'
import re, subprocess, sys
d, clocked, bare_cycles = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])

def annotate(path):
    return subprocess.run(["callgrind_annotate", "--inclusive=yes", path],
                          capture_output=True, text=True, check=True).stdout

def total(text):
    return int(re.search(r"([\d,]+)\s+\(100.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))

loop = annotate(f"{d}/loop.cg")
def inclusive(name):
    return sum(int(m.group(1).replace(",", ""))
               for m in re.finditer(r"^\s*([\d,]+) \([^)]*\)\s+\S*:" + name + r"\(", loop, re.M))
packets = inclusive(r"sepia::\(anonymous namespace\)::frame_inputs") or inclusive(r"sepia::packet::build")
per_loop = (total(loop) - packets) / clocked
per_bare = total(annotate(f"{d}/bare.cg")) / bare_cycles
print(f"over build: bare {per_bare:.0f} instructions a cycle ({bare_cycles} cycles); "
      f"plain loop {per_loop:.0f} ({clocked} cycles, the inputs' building, "
      f"{packets / clocked:.0f} a cycle, left out); loop / bare {per_loop / per_bare:.3f}")
EOF
