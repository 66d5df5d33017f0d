#!/usr/bin/env bash
# completions/_rotconv, loaded by compinit in an interactive zsh (driven through zsh/zpty by
# zsh_complete.zsh), offers the right candidates: the subcommands, every option of each
# command, every FORM after -f and -t (after a comma too), the values of --method, --format
# and the unit options, and files after -i.
# Usage: check_completion_zsh.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program zsh zsh
driver=$(cd "$(dirname "$0")" && pwd)/zsh_complete.zsh
[ -f "$ROOT/completions/_rotconv" ] || die "no completions/_rotconv"
head -n 1 "$ROOT/completions/_rotconv" | grep -q '^#compdef rotconv' ||
  fail "completions/_rotconv does not start with '#compdef rotconv'"
# compinit reads the completion from a directory of $fpath: give it one with _rotconv alone.
fpath_dir=$(mktemp -d)
trap 'rm -rf "$fpath_dir"' EXIT
cp "$ROOT/completions/_rotconv" "$fpath_dir/"
export HOME=$fpath_dir ZDOTDIR=$fpath_dir

complete_line() {
  local out status
  out=$(cd "$fpath_dir" && timeout 30 zsh -f "$driver" "$fpath_dir" "$fpath_dir/zcompdump" "$1")
  status=$?
  case $status in
    0) printf '%s\n' "$out" ;;
    3) die "zsh has no zsh/zpty module" ;;
    124) echo "zsh did not finish completing within 30 s" >&2; return 1 ;;
    *) echo "zsh_complete.zsh exit status $status" >&2; return 1 ;;
  esac
}
# The harness works at all: a line it must complete.
got=$(complete_line "rotconv --for") || exit 1
[ -n "$got" ] || die "the zsh harness captured no candidates at all for 'rotconv --for' (is compinit working?)"
run_completion_cases zsh
finish
