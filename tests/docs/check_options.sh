#!/usr/bin/env bash
# Every option that `rotconv --help` and `rotconv COMMAND --help` show is documented in the
# man page's OPTIONS section, as --help shows it (names and metavariable, in a subsection
# for that command), and appears in each of the three completion files; and the man page
# documents no long option that the tool does not have.
# Usage: check_options.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"

tags=$(man_option_tags) || exit 1
[ -n "$tags" ] || die "man/rotconv.1 has no .TP tags in an OPTIONS section"

# The man page: one tag per option, exactly "-f, --from FORM", under a subsection whose
# title names the command or says "every command".
all_names=""
for command in "${COMMANDS[@]}"; do
  specs=$(help_options "$command") || exit 1
  while IFS='|' read -r names meta; do
    expected=${names//,/, }${meta:+ $meta}
    all_names+=$(tr ',' '\n' <<<"$names")$'\n'
    found=0
    while IFS='|' read -r ss tag; do
      [[ $tag == "$expected" ]] || continue
      [[ $ss == *"$command"* || $ss == *"every command"* ]] && found=1
    done <<<"$tags"
    if ((!found)); then
      near=$(grep -F -- "${names##*,}" <<<"$tags" | tr '\n' ';')
      fail "man page: 'rotconv $command --help' shows '$expected', but OPTIONS has no .TP tag '$expected' in a subsection for $command or every command${near:+ (tags that mention it: $near)}"
    fi
  done <<<"$specs"
done

# Options of the top-level help: each in some tag; those no command has (--version) in a
# subsection "Without a command".
top=$(top_help_options) || exit 1
only=$(toplevel_only_options) || exit 1
for option in $top; do
  if ! cut -d'|' -f2 <<<"$tags" | grep -qE -- "(^|[^[:alnum:]-])$option([^[:alnum:]-]|\$)"; then
    fail "man page: 'rotconv --help' names $option, but no tag of OPTIONS does"
  fi
done
for option in $only; do
  if ! grep -E -- "^Without a command\|" <<<"$tags" | grep -qE -- "(^|[^[:alnum:]-])$option([^[:alnum:]-]|\$)"; then
    fail "man page: $option (an option of 'rotconv --help' alone) is not in the subsection 'Without a command'"
  fi
done

# Conversely: no long option in the man page's tags that no --help shows.
known=$(printf '%s\n%s\n' "$all_names" "$top" | sed '/^$/d' | sort -u)
for option in $(cut -d'|' -f2 <<<"$tags" | grep -oE -- '--[[:alnum:]][[:alnum:]-]*' | sort -u); do
  grep -qxF -- "$option" <<<"$known" ||
    fail "man page: OPTIONS documents $option, which no 'rotconv ... --help' shows"
done

# The version in .TH is the tool's.
version=$("$ROTCONV" --version 2>&1) || fail "'rotconv --version' failed: $version"
th=$(grep -m1 '^\.TH' "$ROOT/man/rotconv.1")
[[ $th == *"\"$version\""* ]] ||
  fail "man page: .TH says '$th', but 'rotconv --version' prints '$version'"

# The man page's source comment that lists the long options as typed (for anyone searching the
# source) is exactly those of --help.
typed=$(grep -m1 '^\.\\" The options as typed' "$ROOT/man/rotconv.1" | grep -oE -- '--[a-z][a-z-]+' | sort -u)
helped=$( { "$ROTCONV" --help; for c in "${COMMANDS[@]}"; do "$ROTCONV" "$c" --help; done; } 2>/dev/null |
  grep -oE -- '--[a-z][a-z-]+' | sort -u)
[[ $typed == "$helped" ]] ||
  fail "man page: the comment 'The options as typed' lists$(printf ' %s' $typed), but --help shows$(printf ' %s' $helped)"

# The completion files name every option (the completion tests check what they offer).
all=$(printf '%s\n%s\n' "$all_names" "$only" | sed '/^$/d' | sort -u)
for file in completions/rotconv.bash completions/_rotconv completions/rotconv.fish; do
  path=$ROOT/$file
  [ -f "$path" ] || { fail "no $file"; continue; }
  for option in $all; do
    if [[ $file == *.fish ]]; then
      # fish spells them "-s f" and "-l from".
      if [[ $option == --* ]]; then pattern="-l ${option#--}"; else pattern="-s ${option#-}"; fi
      grep -qE -- "(^|[[:space:]])$pattern([[:space:]]|\$)" "$path" || fail "$file: no '$pattern' (for $option)"
    else
      grep -qE -- "(^|[^[:alnum:]-])$option([^[:alnum:]-]|\$)" "$path" || fail "$file: no $option"
    fi
  done
done

finish
