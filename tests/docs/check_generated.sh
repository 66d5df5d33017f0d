#!/usr/bin/env bash
# The shipped completions and the man page's OPTIONS are what the option table generates
# (`rotconv --generate ...`, src/cli/generate.cpp), byte for byte: they cannot drift from the
# tool. After changing an option, regenerate them:
#   rotconv --generate complete-bash >completions/rotconv.bash   (and complete-zsh, complete-fish)
#   and replace the OPTIONS section of man/rotconv.1 by 'rotconv --generate man-options'.
# Usage: check_generated.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"

for pair in complete-bash:completions/rotconv.bash complete-zsh:completions/_rotconv \
  complete-fish:completions/rotconv.fish; do
  what=${pair%%:*} file=${pair#*:}
  [ -f "$ROOT/$file" ] || { fail "no $file"; continue; }
  generated=$("$ROTCONV" --generate "$what") || { fail "'rotconv --generate $what' failed"; continue; }
  if ! diff -u "$ROOT/$file" - <<<"$generated" >&2; then
    fail "$file is not what 'rotconv --generate $what' writes (regenerate it)"
  fi
done

# The man page's OPTIONS: from ".SH OPTIONS" to the next ".SH".
section=$(sed -n '/^\.SH OPTIONS$/,/^\.SH /p' "$ROOT/man/rotconv.1" | sed '$d')
[ -n "$section" ] || fail "man/rotconv.1 has no OPTIONS section"
generated=$("$ROTCONV" --generate man-options) || fail "'rotconv --generate man-options' failed"
if ! diff -u <(printf '%s\n' "$section") <(printf '%s\n' "$generated") >&2; then
  fail "the OPTIONS of man/rotconv.1 are not what 'rotconv --generate man-options' writes (regenerate them)"
fi

# A WHAT it does not know is a usage error.
"$ROTCONV" --generate nothing >/dev/null 2>&1
[ $? = 2 ] || fail "'rotconv --generate nothing' does not exit with status 2"
finish
