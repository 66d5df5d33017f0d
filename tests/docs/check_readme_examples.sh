#!/usr/bin/env bash
# The README's tour is true: in each ```console block, every "$ COMMAND" line is run (standard
# error joined to standard output) and its output compared with the lines that follow it, up
# to the next "$ " line or the end of the block.
# Usage: check_readme_examples.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program jq jq

readme=$ROOT/README.md
[ -f "$readme" ] || die "no README.md"
bin_dir=$(cd "$(dirname "$ROTCONV")" && pwd)
examples=0

check() {  # check COMMAND EXPECTED
  local actual
  examples=$((examples + 1))
  actual=$(PATH="$bin_dir:$PATH" bash -c "$1" 2>&1)
  [[ $actual == "$2" ]] || fail "README example '$1' printed:"$'\n'"$actual"$'\n'"instead of:"$'\n'"$2"
}

in_block=0 command="" expected=""
while IFS= read -r line; do
  if ((in_block == 0)); then
    [[ $line == '```console' ]] && in_block=1
    continue
  fi
  if [[ $line == '```' || $line == '$ '* ]]; then
    [ -n "$command" ] && check "$command" "$expected"
    command="" expected=""
    if [[ $line == '```' ]]; then
      in_block=0
    else
      command=${line#\$ }
    fi
    continue
  fi
  if [ -z "$expected" ]; then expected=$line; else expected+=$'\n'$line; fi
done < "$readme"
((examples >= 5)) || fail "found only $examples examples in README.md's console blocks"
finish
