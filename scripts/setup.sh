#!/usr/bin/env bash
# Installs the Debian packages the project builds, tests and benchmarks with.
# Safe to run twice. Needs root (or sudo).
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config
  verilator            # Verilog -> C++ (the board RTL) and its CMake package
  libsystemc-dev       # the host, link and display models
  libglm-dev           # vectors and matrices in host/
  catch2               # the tests
  libpng-dev zlib1g-dev  # PNG output; gzip layer of .nii.gz
  nlohmann-json3-dev   # report.json
  libcli11-dev         # sepia-sim's command line
  libnifti2-dev        # NIfTI volume input
  libpixman-1-dev      # Porter-Duff reference in the tests
  libvolpack1-dev      # the shear-warp reference in the benchmark, and brainsmall.den
  yosys                # synthesis counts of the RTL
  z3                   # SMT solver of the formal proofs (scripts/formal.sh, via yosys-smtbmc):
                       # Debian's boolector (1.5, 2013) rejects smtbmc's set-option; yices is not packaged
  gnuplot-nox          # charts
  gtkwave              # fst2vcd reads traces in the tests; gtkwave views them
  clang-14             # the libFuzzer harnesses (fuzz/, scripts/fuzz.sh)
  libclang-rt-14-dev   # clang's sanitizer and -fsanitize=fuzzer runtimes, FuzzedDataProvider.h
                       #   (only recommended by clang-14, and this installs no recommends)
  libopenmpi-dev openmpi-bin  # MPI: `mpirun -np K build/sepia-sim` spreads a run over
                       #   processes and hosts (systemc/window_sync.h); optional to the build
  libfuzzer-14-dev     # Debian's libFuzzer package (libFuzzer.a); -fsanitize=fuzzer links the copy in libclang-rt-14-dev
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
