#!/usr/bin/env bash
# Lints every module in rtl/ with verilator -Wall, each as its own top. Exit non-zero on
# any warning.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
for f in rtl/*.v; do
  top=$(basename "$f" .v)
  if verilator --lint-only -Wall -Irtl --top-module "$top" rtl/*.v; then
    echo "lint ok: $top"
  else
    echo "lint FAILED: $top" >&2
    status=1
  fi
done
exit $status
