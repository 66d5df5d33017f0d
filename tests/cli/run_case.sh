#!/usr/bin/env bash
# Runs one CLI golden case: a folder with `cmd` (a bash command line that calls rotconv),
# optionally `stdin`, and the expected `stdout`, `stderr` (absent: empty) and `status`
# (absent: 0). The command runs in the case folder, so it can name files kept there.
# Usage: run_case.sh BIN_DIR CASE_DIR
set -u
bin=$(cd "$1" && pwd)
dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PATH="$bin:$PATH"
export LC_ALL=C
# A sanitized build (AddressSanitizer maps terabytes of shadow memory) cannot run under the
# memory limits that some cases set: they look at this to leave the limit out.
if grep -qa __asan_init "$bin/rotconv" 2>/dev/null; then export ROTCONV_SANITIZED=1; fi
cd "$dir" || exit 1
input=/dev/null
[ -f stdin ] && input=stdin
bash -c "$(cat cmd)" < "$input" > "$tmp/stdout" 2> "$tmp/stderr"
status=$?
fail=0
for stream in stdout stderr; do
  expected=/dev/null
  [ -f "$stream" ] && expected=$stream
  if ! cmp -s "$expected" "$tmp/$stream"; then
    echo "--- $stream differs (expected, then actual):"
    diff -u --label "expected $stream" --label "actual $stream" "$expected" "$tmp/$stream" | head -n 60
    fail=1
  fi
done
want=0
[ -f status ] && want=$(cat status)
if [ "$status" != "$want" ]; then
  echo "--- exit status $status, expected $want"
  fail=1
fi
if [ $fail != 0 ]; then
  echo "command: $(cat cmd)"
fi
exit $fail
