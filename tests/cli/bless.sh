#!/usr/bin/env bash
# Writes the current output of the built rotconv as the expected output of the named cases
# (folders under tests/cli/cases). Only for cases whose output was checked by hand or against
# an independent reference first: a blessed wrong answer is a test that cannot fail.
# Usage: tests/cli/bless.sh BIN_DIR CASE...
set -u
bin=$(cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
export PATH="$bin:$PATH"
export LC_ALL=C
for name in "$@"; do
  dir=$here/cases/$name
  [ -f "$dir/cmd" ] || { echo "no case $name" >&2; continue; }
  (
    cd "$dir" || exit 1
    input=/dev/null
    [ -f stdin ] && input=stdin
    bash -c "$(cat cmd)" < "$input" > stdout 2> stderr
    status=$?
    [ -s stderr ] || rm -f stderr
    [ -s stdout ] || rm -f stdout
    if [ $status = 0 ]; then rm -f status; else echo $status > status; fi
  )
  echo "blessed $name"
done
