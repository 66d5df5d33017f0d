#!/usr/bin/env bash
# Every option that takes a value, of every command, refuses an empty value (issue 20, item 12):
# `--weight-col ''` (an unset shell variable) is a usage error naming the option, exit 2, never
# "not given". The options come from `rotconv COMMAND --help` (tests/docs/lib.sh reads CLI11's
# layout), so an option added later is covered without a change here. Each is tried as a word of
# its own (OPT ''), glued with = for a long name (--cols=), and as blanks alone (OPT ' '; a
# FILE may be named ' ', so -i ' ' is only required not to read standard input).
# Usage: empty_values.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/../docs/lib.sh"

tried=0
# expect_empty COMMAND NAMES META ARG...: rotconv COMMAND ARG... fails with the message of an
# empty value of the option NAMES (as "-t/--to"), exit status 2.
expect_empty() {
  local command=$1 names=$2 meta=$3 out status want
  shift 3
  out=$("$ROTCONV" "$command" "$@" 2>&1 </dev/null)
  status=$?
  local value=${!#}
  want="rotconv: error: $names '$value': an empty value (an unset shell variable?): give $meta"
  [[ $value == *=* ]] && want="rotconv: error: $names '': an empty value (an unset shell variable?): give $meta"
  if ((status != 2)) || [[ $out != "$want" ]]; then
    fail "rotconv $command $(printf '%q ' "$@"): exit status $status, said '$out'; expected 2 and '$want'"
  fi
  tried=$((tried + 1))
}

for command in "${COMMANDS[@]}"; do
  specs=$(help_options "$command") || exit 1
  while IFS='|' read -r names meta; do
    [ -n "$meta" ] || continue  # a flag
    # As messages name it: -t/--to, --cols.
    shown=${names//,/\/}
    short="" long=""
    for n in ${names//,/ }; do
      if [[ $n == --* ]]; then long=$n; else short=$n; fi
    done
    for name in $short $long; do
      expect_empty "$command" "$shown" "$meta" "$name" ""
    done
    [ -n "$long" ] && expect_empty "$command" "$shown" "$meta" "$long="
    if [[ $meta == FILE ]]; then
      # A file may be named ' ': not an empty value (convert, below, shows it is opened).
      out=$("$ROTCONV" "$command" "${long:-$short}" ' ' 2>&1 </dev/null)
      [[ $out != *"an empty value"* ]] || fail "rotconv $command ${long:-$short} ' ': said '$out'"
    else
      expect_empty "$command" "$shown" "$meta" "${long:-$short}" "  "
    fi
  done <<<"$specs"
done

out=$(echo "1 0 0 0" | "$ROTCONV" -f quat -t quat -i ' ' 2>&1)
[[ $out == "rotconv: error: ' ': No such file or directory" ]] ||
  fail "rotconv -f quat -i ' ': said '$out', expected the file ' ' to be missing (not standard input read)"

# The test itself: it found the options of the issue.
((tried > 100)) || fail "only $tried empty values tried: has --help's layout changed?"
for probe in "mean --weight-col" "random -n" "random --seed" "convert -j" "resample --time-col" "convert -i"; do
  read -r command option <<<"$probe"
  out=$("$ROTCONV" "$command" "$option" '' 2>&1)
  [[ $out == *"$option"*"an empty value"* ]] || fail "rotconv $command $option '': said '$out'"
done
finish
