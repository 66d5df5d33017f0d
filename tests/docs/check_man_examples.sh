#!/usr/bin/env bash
# The examples of the man page are true: each "$ COMMAND" line of an .EX block in EXAMPLES is
# run (with standard error joined to standard output) and its output compared with the lines
# that follow it. "$ cat FILE" is not run: the lines that follow it become FILE, for the
# commands after it to read.
# Usage: check_man_examples.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program jq jq
need_program awk mawk

man=$ROOT/man/rotconv.1
[ -f "$man" ] || die "no man page at man/rotconv.1"
bin_dir=$(cd "$(dirname "$ROTCONV")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run_example COMMAND EXPECTED: run one command (or, for "cat FILE", write FILE).
examples=0
run_example() {
  local command=$1 expected=$2 actual
  if [[ $command =~ ^cat\ ([A-Za-z0-9._-]+)$ ]]; then
    printf '%s\n' "$expected" >"$work/${BASH_REMATCH[1]}"
    return
  fi
  examples=$((examples + 1))
  actual=$(cd "$work" && PATH="$bin_dir:$PATH" bash -c "$command" 2>&1)
  if [[ $actual != "$expected" ]]; then
    fail "man page example: \$ $command"
    diff -u --label "the man page" --label "rotconv" <(printf '%s\n' "$expected") <(printf '%s\n' "$actual") | head -n 30 >&2
  fi
}

in_examples=0 in_block=0 command="" have_command=0
output=()  # the expected lines of the current command
joined() { local IFS=$'\n'; printf '%s' "${output[*]}"; }
while IFS= read -r line; do
  case $line in
    .SH*) [[ $line == ".SH EXAMPLES" ]] && in_examples=1 || in_examples=0; continue ;;
  esac
  ((in_examples)) || continue
  case $line in
    .EX*) in_block=1; continue ;;
    .EE*)
      ((have_command)) && run_example "$command" "$(joined)"
      in_block=0 have_command=0
      continue
      ;;
  esac
  ((in_block)) || continue
  if ! text=$(unroff "$line"); then
    fail "man page: an escape that tests/docs/check_man_examples.sh does not know, in: $line"
    continue
  fi
  if [[ $text == '$ '* ]]; then
    ((have_command)) && run_example "$command" "$(joined)"
    command=${text#\$ } output=() have_command=1
  elif ((have_command)); then
    output+=("$text")
  else
    fail "man page: a line of an example before any '\$ ' command: $text"
  fi
done <"$man"

((examples >= 5)) || fail "man page: only $examples runnable examples found in EXAMPLES"
finish
