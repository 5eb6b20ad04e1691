# Sourced by the scripts that run sepia-sim and read its report.json (nlohmann's dump(2):
# one key a line at two spaces, array elements one a line at four).

# need_built SCRIPT PROGRAM...: exits with one clear line if a program was not built.
need_built() {
  local who=$1 exe
  shift
  for exe in "$@"; do
    [ -x "$exe" ] || { echo "$who: $exe not found: build first (README command 1)" >&2; exit 1; }
  done
}

# report_scalar FILE KEY: a top-level scalar, quotes stripped.
report_scalar() {
  sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}$/\1/p" "$1" | head -1 | tr -d '"'
}

# report_array FILE KEY: the elements of a top-level flat array, one a line.
report_array() {
  awk -v k="^  \"$2\": \\\\[" '$0 ~ k {on = 1; next} on && /^  \]/ {on = 0} on {gsub(/[ ",]/, ""); print}' "$1"
}
