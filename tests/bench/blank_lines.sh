#!/usr/bin/env bash
# Leading blank lines (issue 20, item 13): MB megabytes of newlines, then one record, from a pipe,
# read as the input format is decided (auto: the look at the first bytes reads past them), with
# --input-format text and json beside (the cost of blank lines in the record sources alone):
# wall time and peak RSS of each. Then `yes ''` through rotconv for a few seconds, whose memory
# must stay flat.
#
# Usage: tests/bench/blank_lines.sh [BUILD_DIR] [MB...]   (defaults: build 8 64)
set -euo pipefail
rc=$(cd "${1:-build}" && pwd)/rotconv
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(8 64)

echo "load: $(cut -d ' ' -f 1-3 /proc/loadavg)"
printf '%-5s %-42s %9s %9s\n' MB command "s (wall)" "peak KB"
for mb in "${sizes[@]}"; do
  for args in "-f euler:ZYX -t quat" "-f euler:ZYX -t quat --input-format text" \
              "-f quat -t quat --input-format json"; do
    case $args in *json*) last='{"quat":[1,0,0,0]}' ;; *) last='10 0 0' ;; esac
    # shellcheck disable=SC2086
    m=$( { /usr/bin/time -f '%e %M' bash -c "(head -c ${mb}M /dev/zero | tr '\\0' '\\n'; echo '$last') | \
           $rc $args > /dev/null"; } 2>&1 | tail -n 1)
    printf '%-5s %-42s %9s %9s\n' "$mb" "$args" ${m}
  done
done

# `yes ''` for 5 seconds: the peak RSS is that of a few blocks, however long it runs.
m=$( { /usr/bin/time -f '%M' bash -c "yes '' | timeout 5 $rc -f quat > /dev/null || true"; } 2>&1 | tail -n 1)
echo "yes '' | rotconv -f quat, 5 s: peak ${m} KB"
