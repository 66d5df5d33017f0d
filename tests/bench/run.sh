#!/usr/bin/env bash
# rotconv's benchmark: whole-process timings (median of several runs) of the common jobs, each
# beside the floor (tests/bench/floor.cpp, the simplest program that does the first job) in the
# same run, peak memory, start-up, the cost a token of number parsing and formatting
# (tests/bench/numbers.cpp), and scipy as a peer where it is installed. tests/bench/README.md
# has figures from one machine.
#
# Usage: tests/bench/run.sh [BUILD_DIR] [LINES]      (defaults: build, 1000000)
#        RUNS=7 tests/bench/run.sh ...               (runs per timing, default 5)
#        RESAMPLE_KEYS=500000 tests/bench/run.sh ... (keys for resample_many.sh, default 2000000)
# The build must include the tests (cmake -DBUILD_TESTING=ON, the default), which builds the
# floor, the input generator and the number micro-benchmark.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
lines=${2:-1000000}
runs=${RUNS:-5}
rc=$build/rotconv
floor=$build/tests/rotconv_bench_floor
gen=$build/tests/rotconv_bench_generate
for f in "$rc" "$floor" "$gen"; do [ -x "$f" ] || { echo "missing $f: build with tests first" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
here=$(cd "$(dirname "$0")" && pwd)

"$gen" euler "$lines" > "$work/euler.txt"
"$gen" quat "$lines" > "$work/quat.txt"
"$gen" matrix "$lines" > "$work/matrix.txt"
"$gen" quat 10 > "$work/keys10.txt"
"$gen" quat 10000 timed > "$work/keys10k.txt"   # times 0, 0.01, ..., 99.99

# Median wall time in seconds of a shell command, over $runs runs (after one warm-up).
seconds() {
  local cmd=$1 t=() i s e
  bash -c "$cmd" > /dev/null
  for ((i = 0; i < runs; i++)); do
    s=$(date +%s%N)
    bash -c "$cmd" > /dev/null
    e=$(date +%s%N)
    t+=($(( e - s )))
  done
  printf '%s\n' "${t[@]}" | sort -n | awk '{a[NR]=$1} END {printf "%.4f", a[int((NR+1)/2)] / 1e9}'
}

floor_s=$(seconds "exec '$floor' < '$work/euler.txt' > /dev/null")
printf '%-44s %9s %14s %9s\n' "job ($lines records)" "seconds" "per second" "x floor"
row() {  # name, seconds, count
  awk -v n="$1" -v s="$2" -v c="$3" -v f="$floor_s" 'BEGIN {printf "%-44s %9.3f %13.2fM %9.2f\n", n, s, c / s / 1e6, s / f}'
}
row "floor: euler:ZYX -> quat (from_chars, to_chars)" "$floor_s" "$lines"
job() {  # name, rotconv arguments, input file, count
  row "$1" "$(seconds "exec '$rc' $2 < '$3' > /dev/null")" "$4"
}
job "convert euler:ZYX -> quat"        "-f euler:ZYX -t quat"             "$work/euler.txt"  "$lines"
job "convert quat -> euler:ZYX"        "-f quat -t euler:ZYX"             "$work/quat.txt"   "$lines"
job "convert matrix -> quat"           "-f matrix -t quat"                "$work/matrix.txt" "$lines"
job "convert quat -> matrix"           "-f quat -t matrix"                "$work/quat.txt"   "$lines"
job "convert euler:ZYX -> quat, csv"   "-f euler:ZYX -t quat --format csv"   "$work/euler.txt" "$lines"
job "convert euler:ZYX -> quat, jsonl" "-f euler:ZYX -t quat --format jsonl" "$work/euler.txt" "$lines"
job "convert euler:ZYX -> quat, json"  "-f euler:ZYX -t quat --format json"  "$work/euler.txt" "$lines"
job "convert euler:ZYX -> quat, -j 2"  "-j 2 -f euler:ZYX -t quat"         "$work/euler.txt" "$lines"
job "convert euler:ZYX -> euler:xyz,matrix" "-f euler:ZYX -t euler:xyz,matrix" "$work/euler.txt" "$lines"
job "interp 10 keys, 1000000 samples (slerp)"  "interp -f quat --steps 1000000"             "$work/keys10.txt"  1000000
job "interp 10 keys, 1000000 samples (squad)"  "interp -f quat --steps 1000000 --method squad" "$work/keys10.txt" 1000000
job "interp 10 keys, 1000000 samples, euler:ZYX out" "interp -f quat -t euler:ZYX --steps 1000000" "$work/keys10.txt" 1000000
job "resample 10000 keys at 10 kHz (slerp)"  "resample -f quat --fps 10000"                 "$work/keys10k.txt" 999901
job "resample 10000 keys at 10 kHz (cubic)"  "resample -f quat --fps 10000 --method cubic"  "$work/keys10k.txt" 999901
job "resample 10000 keys at 10 kHz (bezier)" "resample -f quat --fps 10000 --method bezier" "$work/keys10k.txt" 999901
job "resample 10000 keys at 10 kHz (squad)"  "resample -f quat --fps 10000 --method squad"  "$work/keys10k.txt" 999901
job "resample 10000 keys at 10 kHz (nlerp)"  "resample -f quat --fps 10000 --method nlerp"  "$work/keys10k.txt" 999901

# Start-up: one conversion on the command line, against the floor on empty input.
startup() {
  local cmd=$1 n=200 s e
  bash -c "for ((i = 0; i < 20; i++)); do $cmd; done" > /dev/null
  s=$(date +%s%N)
  bash -c "for ((i = 0; i < $n; i++)); do $cmd; done" > /dev/null
  e=$(date +%s%N)
  awk -v d=$(( e - s )) -v n=$n 'BEGIN {printf "%.3f", d / n / 1e6}'
}
floor_ms=$(startup "'$floor' < /dev/null")
rc_ms=$(startup "'$rc' -f euler:ZYX -t quat 90 0 0")
echo
awk -v f="$floor_ms" -v r="$rc_ms" 'BEGIN {printf "start-up: rotconv -f euler:ZYX -t quat 90 0 0  %.2f ms; floor %.2f ms; ratio %.2f\n", r, f, r / f}'

# Peak memory (resident set), which must not grow with the input.
if [ -x /usr/bin/time ]; then
  for i in 1 2 3 4; do cat "$work/euler.txt"; done > "$work/euler4.txt"
  rss() { /usr/bin/time -f %M bash -c "exec $1 > /dev/null" 2>&1 >/dev/null | tail -n 1; }
  echo "peak RSS: convert $((4 * lines)) lines: $(rss "'$rc' -f euler:ZYX -t quat < '$work/euler4.txt'") KiB;" \
       "convert $lines lines: $(rss "'$rc' -f euler:ZYX -t quat < '$work/euler.txt'") KiB;" \
       "resample to 999901 samples: $(rss "'$rc' resample -f quat --fps 10000 --method cubic < '$work/keys10k.txt'") KiB"
fi

# resample of many keys: streaming (slerp) against keeping them (cubic), time and memory.
if [ -x /usr/bin/time ]; then
  echo
  "$here/resample_many.sh" "$build" "${RESAMPLE_KEYS:-2000000}"
fi

# Parsing and formatting a number, against std::from_chars and std::to_chars.
if [ -x "$build/tests/rotconv_bench_numbers" ]; then
  echo
  "$build/tests/rotconv_bench_numbers" 3000000 "$runs"
fi

# The peer: the fastest scipy script we know (numpy loadtxt, Rotation, one big format).
if /usr/bin/python3 -c 'import scipy.spatial.transform' 2> /dev/null; then
  py=$(seconds "exec /usr/bin/python3 '$here/scipy_peer.py' < '$work/euler.txt' > /dev/null")
  echo
  row "peer: scipy script, euler:ZYX -> quat" "$py" "$lines"
fi
