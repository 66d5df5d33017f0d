#!/usr/bin/env zsh
# zsh_complete.zsh COMPLETION_DIR DUMP LINE: starts an interactive zsh (zsh -f, in a pseudo
# terminal, with compinit and COMPLETION_DIR first in $fpath), types LINE and a Tab, and prints
# the candidates that the completion system offers, one per line, as whole words of the line
# (with the prefix that zsh keeps, such as "quat," in "-t quat,euler:ZYX"). DUMP is compinit's
# dump file: made if it does not exist, else read without checking (compinit -C), which saves
# about a second a line.
#
# compadd is wrapped so that every match added to the final list is printed as well; a
# comppostfuncs hook marks the end. Exit status 3: no zsh/zpty; 4: the shell did not start.
emulate -L zsh
zmodload zsh/zpty 2>/dev/null || exit 3
local dir=$1 dump=$2 line=$3 out
zpty z env TERM=dumb zsh -f -i || exit 4
zpty -w z "PS1='' PS2='' RPS1=''; unsetopt beep"
local fast=""
[[ -s $dump ]] && fast=-C
zpty -w z "fpath=(${(q)dir} \$fpath); autoload -Uz compinit; compinit -u $fast -d ${(q)dump}"
zpty -w z 'compadd () {
  if [[ ${@[1,(i)(-|--)]} == *-(O|A|D)\ * ]]; then builtin compadd "$@"; return $?; fi
  local -a __hits; local -A __opts
  zparseopts -E -A __opts P: p: 2>/dev/null
  builtin compadd -A __hits "$@"
  local h; for h in $__hits; do print -r -- "<CAND>$IPREFIX${__opts[-P]}${__opts[-p]}$h"; done
  builtin compadd "$@"
}'
zpty -w z '__rotconv_test_end() { print -r -- "<E""ND>"; }; comppostfuncs=(__rotconv_test_end); bindkey "^I" complete-word'
zpty -w z 'print -r -- "<RE""ADY>"'
zpty -r z out '*<READY>*' || exit 4
zpty -w -n z "$line"$'\t'
local all="" l
while zpty -r z out; do
  all+=$out
  [[ $out == *'<END>'* ]] && break
done
zpty -d z
for l in "${(@f)${all//$'\r'/}}"; do
  [[ $l == *'<CAND>'* ]] && print -r -- "${l#*<CAND>}"
done
return 0
