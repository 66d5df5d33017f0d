#!/usr/bin/env bash
# resample's cost a sample against convert's a record (issue 21 asks for at most 1.3x with
# slerp): convert -f quat -t quat of N records beside resample -f quat --method slerp of the same
# N quaternions as timed keys (0.01 s apart) at --fps 100 (a sample at each key: every sample is
# a key, written as read) and N/10 of them at --fps 1000 (nine samples between each two keys);
# each row divided by the samples it writes. CPU time (the median of RUNS runs) or, with
# MODE=ir, the instructions callgrind counts (exact; one run each).
#
# Usage: tests/bench/resample_per_sample.sh BUILD_DIR [N]      (default 100000)
#        MODE=ir tests/bench/resample_per_sample.sh build 100000
set -euo pipefail
bin=$(cd "$1" && pwd)/rotconv
gen=$(cd "$1" && pwd)/tests/rotconv_bench_generate
n=${2:-100000}
runs=${RUNS:-5}
source "$(dirname "$0")/measure.sh"  # cpu, median, $work
"$gen" quat "$n" > "$work/quat.txt"
"$gen" quat "$n" timed > "$work/keys.txt"
"$gen" quat "$((n / 10))" timed > "$work/keys_tenth.txt"
measure() {
  local a=()
  for ((i = 0; i < runs; i++)); do a+=("$(cpu "$bin $1")"); done
  printf '%s\n' "${a[@]}" | median
}
base=$(measure "-f quat -t quat -i $work/quat.txt")
per=$(awk -v a="$base" -v n="$n" 'BEGIN {printf "%.1f", a / n}')
printf '%-58s %12s %10s %6s\n' job total "a sample" ratio
printf '%-58s %12s %10s %6s\n' "-f quat -t quat ($n records)" "$base" "$per" 1.000
# --fps 100 of keys 0.01 apart: n samples (one at each key); --fps 1000 of n/10 keys: n - 9.
for job in "resample -f quat --fps 100 -i $work/keys.txt:$n" \
           "resample -f quat --fps 1000 -i $work/keys_tenth.txt:$(( (n / 10 - 1) * 10 + 1 ))"; do
  args=${job%:*} samples=${job##*:}
  total=$(measure "$args")
  printf '%-58s %12s %10s %6s\n' "${args//$work\//}" "$total" \
    "$(awk -v a="$total" -v n="$samples" 'BEGIN {printf "%.1f", a / n}')" \
    "$(awk -v a="$total" -v n="$samples" -v b="$per" 'BEGIN {printf "%.3f", a / n / b}')"
done
