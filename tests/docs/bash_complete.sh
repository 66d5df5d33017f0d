#!/usr/bin/env bash
# bash_complete.sh MODE COMPLETION LINE: loads completions/rotconv.bash in a fresh bash and
# prints the candidates of a Tab at the end of LINE, one per line, as whole words of the line
# (what readline would put there). MODE is "bash-completion" (load bash-completion first, as
# an interactive bash would) or "plain" (without it).
mode=$1 completion=$2 line=$3
case $mode in
  bash-completion)
    bc=""
    for f in /usr/share/bash-completion/bash_completion /etc/bash_completion; do
      [ -r "$f" ] && { bc=$f; break; }
    done
    [ -n "$bc" ] || { echo "bash-completion is not installed (Debian package: bash-completion)" >&2; exit 2; }
    # shellcheck disable=SC1090
    source "$bc"
    declare -F _init_completion >/dev/null || { echo "$bc defines no _init_completion" >&2; exit 2; }
    ;;
  plain) unset -f _init_completion _filedir 2>/dev/null ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
# shellcheck disable=SC1090
source "$completion"
spec=$(complete -p rotconv 2>/dev/null) || { echo "$completion registers no completion for rotconv" >&2; exit 2; }
[[ $spec =~ -F\ ([^ ]+) ]] || { echo "the completion of rotconv is not a function: $spec" >&2; exit 2; }
function=${BASH_REMATCH[1]}

# Split the line into words as readline does: at white space, and around runs of
# COMP_WORDBREAKS characters (so "-f euler:Z" is -f, euler, :, Z).
COMP_WORDBREAKS=${COMP_WORDBREAKS:-$' \t\n"\'><=;|&(:'}
COMP_WORDS=()
word="" in_break=0
for ((i = 0; i < ${#line}; i++)); do
  c=${line:i:1}
  if [[ $c == [[:space:]] ]]; then
    [ -n "$word" ] && COMP_WORDS+=("$word")
    word="" in_break=0
  elif [[ $COMP_WORDBREAKS == *"$c"* ]]; then
    if ((in_break)); then word+=$c; else
      [ -n "$word" ] && COMP_WORDS+=("$word")
      word=$c in_break=1
    fi
  else
    if ((in_break)); then COMP_WORDS+=("$word"); word="" in_break=0; fi
    word+=$c
  fi
done
COMP_WORDS+=("$word")
COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
COMP_LINE=$line
COMP_POINT=${#line}
COMP_TYPE=9
COMP_KEY=9
COMPREPLY=()
cur=${COMP_WORDS[COMP_CWORD]}
prev=""
((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
"$function" rotconv "$cur" "$prev"

# What stands before readline's word in the last whitespace-separated token stays.
token=${line##*[[:space:]]}
keep=${token%"$cur"}
for reply in "${COMPREPLY[@]}"; do
  printf '%s%s\n' "$keep" "$reply"
done
