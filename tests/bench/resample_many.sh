#!/usr/bin/env bash
# resample of many keys: wall time and peak memory (resident set) of slerp, which streams the
# keys through a window, and cubic, which keeps them (about 100 bytes a key for quat keys).
# The keys are tests/bench/generate.cpp's timed quaternions (times 0, 0.01, ...), resampled at
# --fps 100 (a sample at each key) and --fps 1000 (nine between each two).
#
# Usage: tests/bench/resample_many.sh [BUILD_DIR] [KEYS]      (defaults: build, 2000000)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
keys=${2:-2000000}
rc=$build/rotconv
gen=$build/tests/rotconv_bench_generate
for f in "$rc" "$gen" /usr/bin/time; do [ -x "$f" ] || { echo "missing $f" >&2; exit 2; }; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$gen" quat "$keys" timed > "$work/keys.txt"
# bytes/key: the peak above that of the streaming run (which holds no keys), per key.
printf '%-44s %9s %12s %10s\n' "resample of $keys keys" "seconds" "peak KiB" "bytes/key"
for fps in 100 1000; do
  base=0
  for method in slerp cubic; do
    /usr/bin/time -o "$work/time" -f '%e %M' "$rc" resample -f quat --fps "$fps" --method "$method" \
      < "$work/keys.txt" > /dev/null
    read -r seconds kib < "$work/time"
    [ "$method" = slerp ] && base=$kib
    awk -v n="--fps $fps --method $method" -v s="$seconds" -v k="$kib" -v b="$base" -v c="$keys" \
      'BEGIN {printf "%-44s %9.2f %12d %10.1f\n", n, s, k, (k - b) * 1024 / c}'
  done
done
