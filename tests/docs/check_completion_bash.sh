#!/usr/bin/env bash
# completions/rotconv.bash, loaded in bash (with bash-completion, and without it), offers the
# right candidates: the subcommands, every option of each command, every FORM after -f and
# -t (after a comma too), the values of --method, --format and the unit options, and files
# after -i.
# Usage: check_completion_bash.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program bash bash
driver=$(dirname "$0")/bash_complete.sh
completion=$ROOT/completions/rotconv.bash
[ -f "$completion" ] || die "no completions/rotconv.bash"
home=$(mktemp -d) || die "mktemp failed"
export HOME=$home  # no ~/.bash_completion of the user's
trap 'rm -rf "$home"' EXIT
[ -r /usr/share/bash-completion/bash_completion ] ||
  die "bash-completion is not installed; this test needs it (Debian package: bash-completion)"

for mode in bash-completion plain; do
  complete_line() { bash --norc --noprofile "$driver" "$mode" "$completion" "$1"; }
  run_completion_cases "bash ($mode)"
done
finish
