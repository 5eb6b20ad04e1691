#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) with clang-14, AddressSanitizer and UBSan in
# build-fuzz/, then runs each for FUZZ_SECONDS (default 30) on its seed corpus
# tests/fuzz_corpus/<harness>/ (every file there, the regression inputs of past findings
# included, runs first). New inputs go to build-fuzz/corpus/<harness>/, crashes to
# build-fuzz/artifacts/<harness>/: add such a crash to the seed corpus once it is fixed.
# Usage: scripts/fuzz.sh [harness ...]   (default: all five)
# Environment: FUZZ_SECONDS, SEPIA_FUZZ_BUILD (build folder), SEPIA_CMAKE_ARGS (extra
# configure arguments, e.g. a compiler launcher).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SEPIA_FUZZ_BUILD:-build-fuzz}
SECONDS_EACH=${FUZZ_SECONDS:-30}
HARNESSES=("$@")
[ ${#HARNESSES[@]} -gt 0 ] ||
  HARNESSES=(fuzz_volume fuzz_transfer_function fuzz_packet fuzz_board_rx fuzz_sim_options)
run() {
  echo "fuzz: + $*"
  "$@"
}
if ! command -v clang++-14 >/dev/null; then
  echo "fuzz: error: clang++-14 not found (scripts/setup.sh installs clang-14 and libclang-rt-14-dev)" >&2
  exit 1
fi
start=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions=$PWD/tests/ubsan.supp
# shellcheck disable=SC2086
run cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DSEPIA_FUZZ=ON \
  -DSEPIA_SANITIZE=address,undefined,fuzzer-no-link ${SEPIA_CMAKE_ARGS:-}
run cmake --build "$BUILD" -j2 --target "${HARNESSES[@]}"
failed=()
for h in "${HARNESSES[@]}"; do
  seeds=tests/fuzz_corpus/$h
  work=$BUILD/corpus/$h
  artifacts=$BUILD/artifacts/$h
  mkdir -p "$work" "$artifacts"
  extra=()
  # the option parser prints an error line (or --help) for nearly every input
  [ "$h" = fuzz_sim_options ] && extra=(-close_fd_mask=3)
  [ -f "fuzz/$h.dict" ] && extra+=(-dict="fuzz/$h.dict")
  if ! run "$BUILD/fuzz/$h" -max_total_time="$SECONDS_EACH" -timeout=20 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "${extra[@]}" "$work" "$seeds"; then
    echo "fuzz: $h FAILED; the input is in $artifacts/" >&2
    failed+=("$h")
  fi
done
elapsed=$(($(date +%s) - start))
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (${elapsed} s)" >&2
  exit 1
fi
echo "fuzz: ${#HARNESSES[@]} harnesses, ${SECONDS_EACH} s each, no findings (${elapsed} s)"
