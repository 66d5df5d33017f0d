#!/usr/bin/env bash
# Two builds of rotconv side by side on the common jobs: each job run alternately by the two
# binaries, the median CPU time (user + system) of each, and the ratio. CPU time rather than
# wall time, so that a busy machine (other builds) blurs the comparison less.
#
# Usage: tests/bench/compare.sh OLD_BUILD_DIR NEW_BUILD_DIR [LINES]   (default 1000000)
#        RUNS=9 tests/bench/compare.sh ...                            (runs per binary, default 7)
#        MODE=ir tests/bench/compare.sh OLD NEW 100000                (instructions under valgrind's
#                                    callgrind instead: exact and the same on a busy machine, one
#                                    run each; a proxy for time that misses cache and memory effects)
# The new build must include the tests (it makes the inputs with rotconv_bench_generate).
set -euo pipefail
old=$(cd "$1" && pwd)/rotconv
new=$(cd "$2" && pwd)/rotconv
gen=$(cd "$2" && pwd)/tests/rotconv_bench_generate
lines=${3:-1000000}
runs=${RUNS:-7}
source "$(dirname "$0")/measure.sh"  # cpu, median, $work
"$gen" euler "$lines" > "$work/euler.txt"
"$gen" quat "$lines" > "$work/quat.txt"
"$gen" matrix "$lines" > "$work/matrix.txt"
"$gen" quat 10000 timed > "$work/keys10k.txt"

jobs=(
  "-f euler:ZYX -t quat -i $work/euler.txt"
  "-f quat -t euler:ZYX --format csv -i $work/quat.txt"
  "-f matrix -t quat -i $work/matrix.txt"
  "-f quat -t quat,rpy,matrix --format json -i $work/quat.txt"
  "resample -f quat --fps 1000 --method squad -i $work/keys10k.txt"
)
printf '%-62s %11s %11s %7s\n' job old new new/old
for args in "${jobs[@]}"; do
  a=() b=()
  for ((i = 0; i < runs; i++)); do
    a+=("$(cpu "$old $args")")
    b+=("$(cpu "$new $args")")
  done
  ma=$(printf '%s\n' "${a[@]}" | median)
  mb=$(printf '%s\n' "${b[@]}" | median)
  printf '%-62s %11s %11s %7s\n' "${args//$work\//}" "$ma" "$mb" "$(awk -v a="$ma" -v b="$mb" 'BEGIN {printf "%.3f", b / a}')"
done
