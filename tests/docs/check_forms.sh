#!/usr/bin/env bash
# Every FORM spelling that rotconv accepts (core::form_spellings() in src/core/form.cpp) is
# in each completion file, the man page lists every one, and rotconv does accept each.
# (The completion tests check the other way: every form a completion offers is accepted.)
# Usage: check_forms.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"

forms=$(form_spellings) || exit 1
count=$(wc -l <<<"$forms")
((count >= 13)) || die "rotconv --list-forms printed only $count spellings"

# The list read from the source is what the binary takes: each spelling is accepted, and
# near misses are not (so that the check itself can fail).
for form in $forms; do
  form_is_accepted "$form" || fail "rotconv -f $form: rejected, though form_spellings() lists it"
done
for form in euler:ZyX euler:ZZY euler quaternion matrix3; do
  form_is_accepted "$form" && fail "rotconv -f $form: accepted; the acceptance check cannot tell good forms from bad"
done

# Each completion file names every spelling, as a whole word.
for file in completions/rotconv.bash completions/_rotconv completions/rotconv.fish; do
  path=$ROOT/$file
  [ -f "$path" ] || { fail "no $file"; continue; }
  # The colon inside a name is written ':' ('\:' for zsh's _describe, where a bare ':' ends
  # the name); it becomes '@' here, so that "quat" does not match inside "quat:xyzw".
  if [[ $file == */_rotconv ]]; then
    text=$(sed 's/\\\\*:/@/g' "$path")
  else
    text=$(sed -E 's/([[:alnum:]]):([[:alnum:]$])/\1@\2/g' "$path")
  fi
  missing=""
  for form in $forms; do
    grep -qE -- "(^|[^[:alnum:]@])${form//:/@}([^[:alnum:]@]|\$)" <<<"$text" && continue
    # A loop over the sequences ("for s in xyz xzy ...") with "euler:$S", "euler:r$s" ...
    if [[ $form =~ ^euler:([rs]?)([xyzXYZ]{3})$ ]]; then
      prefix=${BASH_REMATCH[1]} seq=${BASH_REMATCH[2]}
      lower=${seq,,}
      if grep -qE "for [a-z]+ in .*\\b$lower\\b" <<<"$text"; then
        if [[ $seq == "$lower" ]]; then var='(s|\{s\})'; else var='(S|\{S\})'; fi
        grep -qE -- "euler@$prefix\\\$$var" <<<"$text" && continue
      fi
    fi
    missing+=" $form"
  done
  [ -z "$missing" ] || fail "$file does not name these forms:$missing"
done

# The man page lists every spelling (in FORMS, "Every spelling").
man=$(mandoc -Tascii -Owidth=1000 "$ROOT/man/rotconv.1" 2>/dev/null | sed 's/.\x08//g') ||
  need_program mandoc mandoc
section=$(sed -n '/^ *Every spelling/,/^[A-Z]/p' <<<"$man")
[ -n "$section" ] || fail "man page: no subsection 'Every spelling' in FORMS"
for form in $forms; do
  if [[ $form =~ ^euler:([rs]?)([xyzXYZ]{3})$ ]]; then
    # Listed by pattern: euler:ABC, euler:abc, euler:rabc and euler:sabc for each sequence,
    # and each sequence is named in FORMS.
    prefix=${BASH_REMATCH[1]} seq=${BASH_REMATCH[2]}
    lower=${seq,,}
    if [[ -z $prefix && $seq != "$lower" ]]; then pat=ABC; else pat=$prefix"abc"; fi
    grep -qF -- "euler:$pat" <<<"$section" || fail "man page: 'Every spelling' lacks the pattern euler:$pat (for $form)"
    grep -qE -- "(^|[^[:alnum:]])$lower([^[:alnum:]]|\$)" <<<"$man" || fail "man page: the sequence $lower (of $form) is not named"
  else
    grep -qE -- "(^|[^[:alnum:]:])$form([^[:alnum:]:]|\$)" <<<"$section" || fail "man page: 'Every spelling' lacks $form"
  fi
done
count_line=$(grep -oE '\(([0-9]+) in all\)' <<<"$section" | grep -oE '[0-9]+')
[[ $count_line == "$count" ]] || fail "man page: 'Every spelling' says ${count_line:-no number} in all, form_spellings() has $count"

finish
