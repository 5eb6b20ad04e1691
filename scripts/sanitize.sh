#!/usr/bin/env bash
# Builds the whole tree with AddressSanitizer and UBSan (-DSEPIA_SANITIZE=address,undefined:
# the project's code, the Verilated models and Verilator's runtime) in build-asan/, and runs
# the default tests under them; the first report ends the test that made it
# (halt_on_error=1). tests/ubsan.supp holds the one third-party suppression.
# Usage: scripts/sanitize.sh [extra cmake configure arguments, e.g. a compiler launcher]
# Environment: SEPIA_ASAN_BUILD (build folder, default build-asan); SEPIA_SANITIZE_CTEST_ARGS
# (extra ctest arguments, e.g. '-E 2\^32' to skip the four exhaustive pixman sweeps, 65%
# of the test time under the sanitizers; CI runs every default test).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SEPIA_ASAN_BUILD:-build-asan}
run() {
  echo "sanitize: + $*"
  "$@"
}
start=$(date +%s)
# No leak detection: at exit LeakSanitizer stops every thread and reads its stack, and on
# SystemC's coroutine stacks (its thread processes) its tracer crashes with a SIGSEGV
# after the test itself has passed.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$PWD/tests/ubsan.supp
echo "sanitize: ASAN_OPTIONS=$ASAN_OPTIONS"
echo "sanitize: UBSAN_OPTIONS=$UBSAN_OPTIONS"
run cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEPIA_SANITIZE=address,undefined "$@"
run cmake --build "$BUILD" -j2
# shellcheck disable=SC2086
run ctest --test-dir "$BUILD" -LE slow -j2 --output-on-failure ${SEPIA_SANITIZE_CTEST_ARGS:-}
echo "sanitize: the default tests pass under address,undefined ($(($(date +%s) - start)) s)"
