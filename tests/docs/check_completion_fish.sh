#!/usr/bin/env bash
# completions/rotconv.fish, loaded in fish, offers the right candidates (fish's own
# `complete -C`): the subcommands, every option of each command, every FORM after -f and -t
# (after a comma too), the values of --method, --format and the unit options, and files
# after -i.
# Usage: check_completion_fish.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program fish fish
completion=$ROOT/completions/rotconv.fish
[ -f "$completion" ] || die "no completions/rotconv.fish"
# A home of its own, so that no user configuration or history is read or written.
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
export HOME=$home XDG_CONFIG_HOME=$home/.config XDG_DATA_HOME=$home/.local/share XDG_CACHE_HOME=$home/.cache

complete_line() {
  # complete -C prints "candidate<TAB>description" lines.
  timeout 30 fish --no-config -c 'source $argv[1]; or exit 3; complete -C $argv[2]' "$completion" "$1" | cut -f1
}
errors=$(fish --no-config -c 'source $argv[1]' "$completion" 2>&1) ||
  die "fish cannot load completions/rotconv.fish: $errors"
[ -z "$errors" ] || fail "fish prints messages while loading completions/rotconv.fish: $errors"
run_completion_cases fish
finish
