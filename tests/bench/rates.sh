#!/usr/bin/env bash
# The cost of rates: each method's resample (and interp) writing -t quat,angvel against -t quat
# alone, and the ratio (issue 15 asks for at most 1.5). CPU time (user + system), the median of
# RUNS runs, or with MODE=ir the instructions callgrind counts (exact, and the same however busy
# the machine is; one run each).
#
# Usage: tests/bench/rates.sh BUILD_DIR [KEYS]        (default 10000 keys, 0.01 s apart)
#        MODE=ir tests/bench/rates.sh build 10000
set -euo pipefail
bin=$(cd "$1" && pwd)/rotconv
gen=$(cd "$1" && pwd)/tests/rotconv_bench_generate
keys=${2:-10000}
runs=${RUNS:-5}
source "$(dirname "$0")/measure.sh"  # cpu, median, $work
"$gen" quat "$keys" timed > "$work/keys.txt"
"$gen" quat "$keys" > "$work/untimed.txt"

printf '%-58s %12s %12s %6s\n' job quat quat,angvel ratio
for m in slerp nlerp squad bezier cubic cubic:symmetric; do
  # 10 samples a segment: resample at 1000 fps, interp at 10 steps a key.
  for job in "resample -f quat --fps 1000 --method $m -i $work/keys.txt" \
             "interp -f quat --steps $((10 * keys)) --method $m -i $work/untimed.txt"; do
    a=() b=()
    for ((i = 0; i < runs; i++)); do
      a+=("$(cpu "$bin $job -t quat")")
      b+=("$(cpu "$bin $job -t quat,angvel")")
    done
    ma=$(printf '%s\n' "${a[@]}" | median)
    mb=$(printf '%s\n' "${b[@]}" | median)
    printf '%-58s %12s %12s %6s\n' "${job//$work\//}" "$ma" "$mb" "$(awk -v a="$ma" -v b="$mb" 'BEGIN {printf "%.3f", b / a}')"
  done
done
