#!/usr/bin/env bash
# JSON input against text input (issue 14, items 5 and 7): the same records, as text lines and
# as JSON lines of {"quat": {"w": .., "x": .., "y": .., "z": ..}}, converted end to end; then the
# peak memory of 4M JSON-lines records and of one array of 4M records, each streamed from a
# pipe (the budget: under 32 MiB).
#
# Usage: tests/bench/json_input.sh [BUILD_DIR] [LINES] [BIG]   (defaults: build 1000000 4000000)
#        MODE=ir tests/bench/json_input.sh build 100000          (instructions under callgrind:
#                                        exact on a busy machine; one run each, no memory part)
#        RUNS=9 ...                                               (wall-time runs, default 7)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
rc=$build/rotconv
gen=$build/tests/rotconv_bench_generate
lines=${2:-1000000}
big=${3:-4000000}
runs=${RUNS:-7}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# JSON lines of the generator's quaternions, and one array of them (a record a line).
to_jsonl() { awk '{ printf "{\"quat\": {\"w\": %s, \"x\": %s, \"y\": %s, \"z\": %s}}\n", $1, $2, $3, $4 }'; }
to_array() {
  awk 'BEGIN { print "[" } NR > 1 { print "," }
       { printf "{\"quat\": {\"w\": %s, \"x\": %s, \"y\": %s, \"z\": %s}}", $1, $2, $3, $4 } END { print "\n]" }'
}
"$gen" quat "$lines" > "$work/quat.txt"
to_jsonl < "$work/quat.txt" > "$work/quat.jsonl"

jobs=("-f quat -t euler:ZYX" "-f quat -t quat --format csv" "-f quat -t euler:ZYX --format jsonl")
echo "load: $(cut -d ' ' -f 1-3 /proc/loadavg), $lines records"
if [ "${MODE:-time}" = ir ]; then
  ir() {
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 > /dev/null | grep -o 'Collected : [0-9]*' |
      grep -o '[0-9]*'
  }
  printf '%-40s %14s %14s %7s\n' job text jsonl ratio
  for args in "${jobs[@]}"; do
    # shellcheck disable=SC2086
    t=$(ir $rc $args -i "$work/quat.txt")
    # shellcheck disable=SC2086
    j=$(ir $rc $args -i "$work/quat.jsonl")
    printf '%-40s %14s %14s %7s\n' "$args" "$t" "$j" "$(awk -v a="$t" -v b="$j" 'BEGIN {printf "%.2f", b / a}')"
  done
  exit 0
fi

# Wall seconds of one run (output thrown away), the median of RUNS, alternating the inputs.
wall() { local s e; s=$(date +%s%N); "$@" > /dev/null; e=$(date +%s%N); echo "$(( (e - s) / 1000000 ))"; }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
printf '%-40s %9s %9s %7s\n' "job (ms of wall time, median)" text jsonl ratio
for args in "${jobs[@]}"; do
  a=() b=()
  for ((i = 0; i < runs; i++)); do
    # shellcheck disable=SC2086
    a+=("$(wall $rc $args -i "$work/quat.txt")")
    # shellcheck disable=SC2086
    b+=("$(wall $rc $args -i "$work/quat.jsonl")")
  done
  ma=$(printf '%s\n' "${a[@]}" | median)
  mb=$(printf '%s\n' "${b[@]}" | median)
  printf '%-40s %9s %9s %7s\n' "$args" "$ma" "$mb" "$(awk -v a="$ma" -v b="$mb" 'BEGIN {printf "%.2f", b / a}')"
done

# Peak memory, streamed from a pipe (the input is never a file rotconv could map).
rss() { /usr/bin/time -f %M "$rc" -f quat -t euler:ZYX 2>&1 > /dev/null | tail -n 1; }
"$gen" quat "$big" > "$work/big.txt"
text_kb=$(rss < "$work/big.txt")
jsonl_kb=$(to_jsonl < "$work/big.txt" | rss)
array_kb=$(to_array < "$work/big.txt" | rss)
echo "peak RSS, $big records from a pipe: text $text_kb KiB, JSON lines $jsonl_kb KiB, one array $array_kb KiB"
