#!/usr/bin/env bash
# Formal proofs of the RTL (rtl/README.md, "Formal proofs"): yosys 0.23 reads a harness of
# rtl/formal/ with the real modules; engine smtbmc writes SMT-LIB2 and yosys-smtbmc proves
# it with z3, bounded (BMC to a depth) and, where it closes, by k-induction; engine abc
# writes an AIG and abc's dprove proves it unbounded (SAT sweeping, induction, PDR).
#   scripts/formal.sh PROPERTY [-DNAME ...]    exit 0 = proved, 1 = failed or error
#   scripts/formal.sh --list                   the properties
# -D defines go to read_verilog (mutant switches of a harness, say). Environment:
# FORMAL_MODE=bmc or induction runs one half only (engine smtbmc);
# FORMAL_ENGINE=abc or smtbmc overrides the property's engine;
# SEPIA_RTL_DIR reads the RTL from another directory (a mutated copy); FORMAL_DIR keeps
# the .smt2/.aig files, the logs and a counterexample trace (.vcd, smtbmc) there.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
rtl=${SEPIA_RTL_DIR:-$here/rtl}
fdir=$here/rtl/formal

list="rx_overflow rx_accounting crc_linear crc_burst crc_rx align_unique streams_rx streams_align streams_tx streams_blend streams_split"
if [ "${1:-}" = "--list" ]; then
  echo "$list"
  exit 0
fi
if [ $# -lt 1 ]; then
  echo "usage: scripts/formal.sh PROPERTY [-DNAME ...] (scripts/formal.sh --list)" >&2
  exit 2
fi
prop=$1
shift
defs=()
for d in "$@"; do
  case $d in
    -D*) defs+=("$d") ;;
    *) echo "formal.sh: bad argument '$d' (only -DNAME defines follow the property)" >&2; exit 2 ;;
  esac
done

# Per property: harness, top, RTL files, whether the modules' SEPIA_ASSERT checks are read,
# registers wired out to the harness (yosys connect), assertions made assumptions (the
# module's checks on its inputs: the environment's side), BMC depth, induction depth (0:
# bounded only).
connects=()
to_assume=()
engine=smtbmc
sepia_assert=0
case $prop in
  rx_overflow | streams_rx)
    harness=formal_rx_overflow.v top=formal_rx_overflow files="sepia_net_rx.v sepia_crc32.v"
    connects=("rx_state_q u_rx.state_q" "rx_kind_q u_rx.kind_q" "rx_full_q u_rx.full_q"
              "rx_credit_pend_q u_rx.credit_pend_q" "rx_ovf_q u_rx.ovf_q")
    bmc=14 ind=4
    if [ "$prop" = streams_rx ]; then sepia_assert=1 engine=abc; fi ;;
  rx_accounting)
    harness=formal_rx_account.v top=formal_rx_account files="sepia_net_rx.v sepia_crc32.v"
    connects=("rx_state_q u_rx.state_q" "rx_kind_q u_rx.kind_q" "rx_full_q u_rx.full_q"
              "rx_ovf_q u_rx.ovf_q")
    bmc=14 ind=4 ;;
  crc_linear | crc_burst)  # combinational lemmas
    harness=formal_crc.v top=formal_$prop files="sepia_crc32.v" engine=abc
    bmc=0 ind=0 ;;
  crc_rx)
    harness=formal_crc.v top=formal_crc_rx files="sepia_net_rx.v sepia_crc32.v"
    connects=("rx_state_q u_rx.state_q" "rx_crc_q u_rx.crc_q")
    engine=abc bmc=0 ind=0 ;;
  align_unique)
    harness=formal_align.v top=formal_align files="sepia_tile_align.v"
    bmc=12 ind=0 ;;
  streams_align)
    harness=formal_streams.v top=formal_streams_align files="sepia_tile_align.v"
    sepia_assert=1 to_assume=("u_al.u_check_net.*" "u_al.u_check_loc.*")
    bmc=10 ind=4 ;;
  streams_tx)
    harness=formal_streams.v top=formal_streams_tx files="sepia_net_tx.v sepia_crc32.v"
    sepia_assert=1 to_assume=("u_tx.u_check_desc.*" "u_tx.u_check_px.*")
    connects=("tx_state_q u_tx.state_q" "tx_credits_q u_tx.credits_q")
    bmc=10 ind=4 ;;
  streams_split)
    harness=formal_streams.v top=formal_streams_split files="sepia_depth_split.v"
    sepia_assert=1 to_assume=("u_split.u_check_in.*")
    engine=abc bmc=0 ind=0 ;;
  streams_blend)
    harness=formal_streams.v top=formal_streams_blend files="sepia_blend_core.v"
    sepia_assert=1 to_assume=("u_core.u_check_in.*")
    engine=abc bmc=0 ind=0 ;;
  *)
    echo "formal.sh: unknown property '$prop' (one of: $list)" >&2
    exit 2 ;;
esac

engine=${FORMAL_ENGINE:-$engine}  # abc or smtbmc: the property's own unless told
case $engine in abc | smtbmc) ;; *) echo "formal.sh: FORMAL_ENGINE must be abc or smtbmc" >&2; exit 2 ;; esac
for tool in yosys yosys-smtbmc z3 yosys-abc; do
  command -v $tool >/dev/null || { echo "formal.sh: $tool not found (scripts/setup.sh)" >&2; exit 2; }
done

work=${FORMAL_DIR:-$(mktemp -d)}
mkdir -p "$work"
[ -n "${FORMAL_DIR:-}" ] || trap 'rm -rf "$work"' EXIT

srcs="$fdir/$harness"
for f in $files; do srcs="$srcs $rtl/$f"; done
if [ $sepia_assert = 1 ]; then
  defs+=(-DSEPIA_ASSERT)
  srcs="$srcs $rtl/sepia_stream_check.v"
fi
ys="read_verilog -sv -formal ${defs[*]:-} -I$rtl $srcs; hierarchy -check -top $top; proc; flatten"
for c in "${connects[@]}"; do ys="$ys; connect -set $c"; done
for a in "${to_assume[@]}"; do ys="$ys; chformal -assert2assume c:$a"; done
ys="$ys; prep -top $top; async2sync; dffunmap"
if [ $engine = abc ]; then
  # Bit-blasted to an AIG (write_aiger): the assertions' failures are its bad-state
  # outputs, the assumptions its constraints; a flip-flop with no initial value gets a free
  # input for it (-zinit), and an x bit becomes a free input (setundef -anyseq): more
  # behaviours, so still a proof.
  ys="$ys; memory_map; opt -fast; setundef -anyseq; techmap; opt -fast; dffunmap; aigmap"
  ys="$ys; opt_clean; write_aiger -zinit $work/$prop.aig"
else
  ys="$ys; write_smt2 -wires $work/$prop.smt2"
fi
t0=$(date +%s)
if ! yosys -q -l "$work/$prop.yosys.log" -p "$ys" >/dev/null 2>&1; then
  echo "formal.sh: $prop: yosys failed ($work/$prop.yosys.log):" >&2
  grep -m3 ERROR "$work/$prop.yosys.log" >&2 || true
  exit 1
fi
if [ $engine = abc ]; then
  # abc's dprove: constraints folded in, the bad outputs ORed, then SAT sweeping
  # (fraiging: merges the equal nodes of two copies of a CRC step, where z3 and minisat
  # ran over 5 minutes on crc_linear's miter and crc_rx's BMC), and for a sequential
  # design induction and PDR (IC3): an unbounded proof, no depth, no invariant needed.
  nassert=$(head -1 "$work/$prop.aig" | cut -d' ' -f7)  # aig M I L O A B C: B bad states
  nassume=$(head -1 "$work/$prop.aig" | cut -d' ' -f8)
  (cd "$work" && yosys-abc -c "read_aiger $prop.aig; fold; strash; orpos; dprove") >"$work/$prop.abc.log" 2>&1 || true
  if grep -qE 'UNSATISFIABLE|Networks are equivalent' "$work/$prop.abc.log"; then
    echo "formal.sh: $prop: PASSED (unbounded, abc dprove; $nassert assertions, $nassume assumptions; $(( $(date +%s) - t0 )) s)"
    exit 0
  fi
  echo "formal.sh: $prop: FAILED:" >&2
  grep -E 'SATISFIABLE|Networks|UNDECIDED|rror' "$work/$prop.abc.log" | head -3 >&2
  [ -n "${FORMAL_DIR:-}" ] && echo "  log: $work/$prop.abc.log" >&2
  exit 1
fi
nassert=$(grep -c '^; yosys-smt2-assert ' "$work/$prop.smt2" || true)
nassume=$(grep -c '^; yosys-smt2-assume ' "$work/$prop.smt2" || true)

run() {  # mode label, smtbmc args...
  local label=$1
  shift
  # --unroll --noincr: z3 4.8 then bit-blasts each check (QF_BV); incremental z3 takes
  # minutes over one CRC-32 step that this solves in seconds.
  if yosys-smtbmc -s z3 --unroll --noincr --noprogress "$@" --dump-vcd "$work/$prop.$label.vcd" "$work/$prop.smt2" \
      >"$work/$prop.$label.log" 2>&1 && grep -q 'Status: PASSED' "$work/$prop.$label.log"; then
    return 0
  fi
  echo "formal.sh: $prop: $label FAILED:" >&2
  grep -E 'failed|Assert|Status|rror' "$work/$prop.$label.log" | head -8 >&2
  [ -n "${FORMAL_DIR:-}" ] && echo "  trace: $work/$prop.$label.vcd" >&2
  return 1
}
mode=${FORMAL_MODE:-both}  # bmc, induction or both
result=""
if [ "$mode" != induction ]; then
  run bmc -t "$bmc"
  result="bounded to depth $bmc"
fi
if [ "$ind" -gt 0 ] && [ "$mode" != bmc ]; then
  run induction -i -t "$ind"
  result="${result:+$result, }k-induction at k = $ind"
fi
echo "formal.sh: $prop: PASSED ($result; $nassert assertions, $nassume assumptions; $(( $(date +%s) - t0 )) s)"
