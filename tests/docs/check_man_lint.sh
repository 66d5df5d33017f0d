#!/usr/bin/env bash
# The man page lints clean: groff -man -ww -z and mandoc -Tlint print nothing (mandoc's STYLE
# notes count), and groff formats it for terminals of common widths without a warning.
# Usage: check_man_lint.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program groff groff-base
need_program mandoc mandoc
man=$ROOT/man/rotconv.1
[ -f "$man" ] || die "no man page at man/rotconv.1"

# lint NAME COMMAND...: fail if the command prints anything or exits non-zero.
lint() {
  local name=$1 out status
  shift
  out=$("$@" 2>&1)  # mandoc -Tlint writes to standard output, groff to standard error
  status=$?
  if ((status != 0)) || [ -n "$out" ]; then
    fail "$name (exit status $status):"
    printf '%s\n' "$out" | head -n 40 >&2
  fi
}
lint "groff -man -ww -z" groff -man -ww -z "$man"
lint "mandoc -Tlint" mandoc -Tlint "$man"
# mandoc -Tlint implies -W all, but say it, in case a version does not.
lint "mandoc -Tlint -W style" mandoc -Tlint -W style "$man"
for width in 65 78 100; do
  lint "groff -man -ww -Tutf8 -rLL=${width}n" groff -man -ww -Tutf8 -rLL="${width}n" -z "$man"
  lint "groff -man -ww -Tascii -rLL=${width}n" groff -man -ww -Tascii -rLL="${width}n" -z "$man"
done
# The sections the page promises.
sections=$(grep '^\.SH' "$man" | sed -E 's/^\.SH +//; s/"//g')
for s in NAME SYNOPSIS DESCRIPTION COMMANDS FORMS INPUT CONVENTIONS "INTERPOLATION METHODS" OPTIONS \
  OUTPUT "EXIT STATUS" EXAMPLES "SEE ALSO"; do
  grep -qxF -- "$s" <<<"$sections" || fail "man page: no section $s"
done

finish
