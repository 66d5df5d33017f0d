# Shared helpers of the documentation tests (sourced by the check_*.sh scripts).
#
# The tests compare the man page and the shell completions with the tool itself: the options
# of `rotconv --help` and `rotconv COMMAND --help`, and the FORM spellings of
# core::form_spellings() (src/core/form.cpp). Each script takes the rotconv binary and the
# repository root:  check_X.sh ROTCONV REPO_ROOT

set -u -o pipefail
export LC_ALL=C

ROTCONV=${1:?usage: $0 ROTCONV REPO_ROOT}
ROOT=${2:?usage: $0 ROTCONV REPO_ROOT}
# The commands, from the registry itself (src/cli/commands.cpp).
mapfile -t COMMANDS < <("$ROTCONV" --list-commands)
((${#COMMANDS[@]} > 0)) || { echo "FAIL: 'rotconv --list-commands' printed nothing" >&2; exit 1; }

failures=0
# fail MESSAGE...: report one failure and go on (the script exits 1 at the end).
fail() {
  printf 'FAIL: %s\n' "$*" >&2
  failures=$((failures + 1))
}
# die MESSAGE...: a failure that stops the script (a tool or file the test needs is missing).
# Inside $(...) it stops only that subshell: callers check the status (x=$(f) || exit 1).
die() {
  printf 'FAIL: %s\n' "$*" >&2
  exit 1
}
finish() {
  if ((failures > 0)); then
    printf '%d failure(s)\n' "$failures" >&2
    exit 1
  fi
  echo "ok"
  exit 0
}
need_program() {  # need_program PROGRAM DEBIAN_PACKAGE
  command -v "$1" >/dev/null 2>&1 ||
    die "'$1' is not installed; this test needs it (Debian package: $2)"
}

if [ ! -f "$ROTCONV" ] || [ ! -x "$ROTCONV" ]; then die "no rotconv binary at '$ROTCONV'"; fi
[ -d "$ROOT/src" ] || die "'$ROOT' is not the repository root"

# help_text [COMMAND]: the output of `rotconv --help` or `rotconv COMMAND --help`; a failure
# to print it stops the test.
help_text() {
  local out status
  out=$("$ROTCONV" "$@" --help 2>&1)
  status=$?
  if ((status != 0)) || [ -z "$out" ]; then
    die "'rotconv $* --help' does not print the help (exit status $status): $(printf '%s' "$out" | head -n 3)"
  fi
  printf '%s\n' "$out"
}

# help_options COMMAND: one line per option of `rotconv COMMAND --help` (CLI11's layout),
# as "NAMES|METAVAR", such as "-f,--from|FORM", "--no-header|", "--format|FMT".
help_options() {
  local text line head names rest meta n=0
  text=$(help_text "$1") || exit 1
  while IFS= read -r line; do
    [[ $line =~ ^\ \ -[^\ ] ]] || continue
    head=${line#  }
    head=${head%%  *}            # the description starts after two spaces
    read -r names rest <<<"$head"
    if [[ $rest =~ ^(\'[^\']*\') ]]; then
      meta=${BASH_REMATCH[1]}    # a quoted metavar, spaces and all: 'FORM N...'
    else
      meta=${rest%%[: ]*}        # CLI11 appends ":{a,b}" or ":INT in [..]" to the metavar
    fi
    printf '%s|%s\n' "$names" "$meta"
    n=$((n + 1))
  done <<<"$text"
  ((n > 0)) || die "found no options in 'rotconv $1 --help' (has its layout changed?)"
}

# help_option_names COMMAND: the option names of `rotconv COMMAND --help`, one per line.
help_option_names() {
  local spec
  help_options "$1" | while IFS='|' read -r spec _; do
    tr ',' '\n' <<<"$spec"
  done
}

# top_help_options: every option named anywhere in `rotconv --help`, one per line.
top_help_options() {
  local text
  text=$(help_text) || exit 1
  grep -oE -- '(^|[^[:alnum:]-])--?[[:alpha:]][[:alnum:]-]*' <<<"$text" |
    sed -E 's/^[^-]+//' | sort -u
}

# toplevel_only_options: options of `rotconv --help` that no command has (--version).
toplevel_only_options() {
  local all c
  all=$(for c in "${COMMANDS[@]}"; do help_option_names "$c"; done | sort -u)
  comm -23 <(top_help_options) <(printf '%s\n' "$all")
}

# form_spellings: every FORM spelling, one per line, as the tool lists them
# (rotconv --list-forms prints core::form_spellings()).
form_spellings() {
  local out
  out=$("$ROTCONV" --list-forms) || die "'rotconv --list-forms' failed"
  [ -n "$out" ] || die "'rotconv --list-forms' printed nothing"
  printf '%s\n' "$out"
}

# form_is_accepted FORM: whether `rotconv -f FORM` takes it (status 0 on empty input; an
# unknown form is a usage error, status 2).
form_is_accepted() {
  "$ROTCONV" -f "$1" -t quat </dev/null >/dev/null 2>&1
}

# oneline LIST: the lines of LIST on one line, separated by spaces.
oneline() { tr '\n' ' ' <<<"$1" | sed 's/ *$//'; }

# compare_sets WHAT EXPECTED ACTUAL: fail unless the two newline-separated lists hold the
# same items (order and repeats aside), saying which are missing and which are extra.
compare_sets() {
  local what=$1 missing extra
  missing=$(comm -23 <(printf '%s\n' "$2" | sed '/^$/d' | sort -u) <(printf '%s\n' "$3" | sed '/^$/d' | sort -u))
  extra=$(comm -13 <(printf '%s\n' "$2" | sed '/^$/d' | sort -u) <(printf '%s\n' "$3" | sed '/^$/d' | sort -u))
  if [ -n "$missing" ] || [ -n "$extra" ]; then
    fail "$what:${missing:+ missing: $(oneline "$missing")}${extra:+; unexpected: $(oneline "$extra")}"
    return 1
  fi
  return 0
}

# roff_text LINE: the text of one roff line as a reader sees it (font macros such as .B, .BR
# and .BI applied, escapes of the kind used in man/rotconv.1 undone), such as
# '.BR \-f ", " \-\-from " \fIFORM\fR"' -> '-f, --from FORM'.
roff_text() {
  local line=$1 macro="" args=() arg="" quoted=0 started=0 i c out
  if [[ $line == .* ]]; then
    macro=${line%% *}
    [[ $line == *" "* ]] && line=${line#* } || line=""
    for ((i = 0; i < ${#line}; i++)); do
      c=${line:i:1}
      if [[ $c == '"' ]]; then
        if ((quoted)) && [[ ${line:i+1:1} == '"' ]]; then arg+='"'; i=$((i + 1)); continue; fi
        quoted=$((1 - quoted)); started=1
      elif [[ $c == ' ' ]] && ((!quoted)); then
        ((started)) && args+=("$arg")
        arg="" started=0
      else
        arg+=$c; started=1
      fi
    done
    ((started)) && args+=("$arg")
    case $macro in
      .B | .I | .SM | .SB) out="${args[*]}" ;;
      .BR | .BI | .IB | .IR | .RB | .RI) out=$(printf '%s' "${args[@]}") ;;
      *) out="${args[*]}" ;;
    esac
  else
    out=$line
  fi
  out=${out//\\f[BIRP]/}
  out=${out//\\-/-}
  out=${out//\\&/}
  out=${out//\\(aq/\'}
  out=${out//\\(dq/\"}
  out=${out//\\e/\\}
  printf '%s\n' "$out"
}

# man_option_tags: the tags of the man page's OPTIONS section, one per line, each as
# "SUBSECTION|TAG", such as "Options of every command|-f, --from FORM".
man_option_tags() {
  local man=$ROOT/man/rotconv.1 line in_options=0 want_tag=0 ss=""
  [ -f "$man" ] || die "no man page at $man"
  while IFS= read -r line; do
    case $line in
      .SH*) [[ $(roff_text "$line") == OPTIONS ]] && in_options=1 || in_options=0; continue ;;
    esac
    ((in_options)) || continue
    case $line in
      .SS*) ss=$(roff_text "$line"); continue ;;
      .TP* | .TQ*) want_tag=1; continue ;;
    esac
    if ((want_tag)); then
      printf '%s|%s\n' "$ss" "$(roff_text "$line")"
      want_tag=0
    fi
  done <"$man"
}

# run_completion_cases SHELL: checks the candidates that the completion of SHELL offers for
# partial command lines. The calling script defines complete_line LINE, which prints what a
# Tab at the end of LINE offers: whole words as they would stand on the line after it (so
# "quat,euler:ZYX" for "rotconv -t quat,eu", "--format=json" for "rotconv --format=j").
run_completion_cases() {
  local shell=$1 forms top_only c work got item
  local -A options
  forms=$(form_spellings) || exit 1
  top_only=$(toplevel_only_options) || exit 1
  for c in "${COMMANDS[@]}"; do
    options[$c]=$(help_option_names "$c") || exit 1
  done
  work=$(mktemp -d)
  touch "$work/keys.csv" "$work/kite.txt" "$work/other.txt"

  # expect LINE EXPECTED: the candidates are exactly EXPECTED (newline-separated).
  expect() {
    local got
    got=$(complete_line "$1") || { fail "$shell: completing '$1' failed: $got"; return; }
    compare_sets "$shell: '$1<Tab>'" "$2" "$got"
  }
  # expect_within LINE AT_LEAST AT_MOST: every candidate of AT_LEAST, none outside AT_MOST.
  expect_within() {
    local got missing extra
    got=$(complete_line "$1") || { fail "$shell: completing '$1' failed: $got"; return; }
    missing=$(comm -23 <(sort -u <<<"$2") <(sort -u <<<"$got"))
    extra=$(comm -13 <(sort -u <<<"$3") <(sort -u <<<"$got") | sed '/^$/d')
    [ -z "$missing" ] || fail "$shell: '$1<Tab>': missing: $(oneline "$missing")"
    [ -z "$extra" ] || fail "$shell: '$1<Tab>': unexpected: $(oneline "$extra")"
  }
  # accepted WHAT CANDIDATES: every form offered is one that rotconv -f takes.
  accepted() {
    local form
    for form in $2; do
      form_is_accepted "$form" || fail "$shell: '$1<Tab>' offers $form, which rotconv -f rejects"
    done
  }

  # The commonest completions.
  expect "rotconv -f eu" "$(grep '^eu' <<<"$forms")"
  expect "rotconv -t quat,eu" "$(grep '^eu' <<<"$forms" | sed 's/^/quat,/')"
  expect "rotconv interp --me" "--method"
  expect "rotconv resample --method " "$(printf '%s\n' slerp nlerp squad bezier cubic cubic:symmetric channels:linear channels:cubic)"
  expect "rotconv --for" "--format"
  expect "rotconv -f quat --format " "$(printf '%s\n' text pretty csv json jsonl)"

  # Commands; every form, both ways (what is offered is what rotconv takes).
  expect "rotconv " "$(printf '%s\n' "${COMMANDS[@]}" help)"
  # rotconv help COMMAND: the commands, and nothing after one.
  expect "rotconv help " "$(printf '%s\n' "${COMMANDS[@]}")"
  expect "rotconv help re" "resample"
  expect "rotconv help resample " ""
  got=$(complete_line "rotconv -f ") || fail "$shell: completing 'rotconv -f ' failed"
  compare_sets "$shell: 'rotconv -f <Tab>' (the forms of form_spellings())" "$forms" "$got"
  accepted "rotconv -f " "$got"
  got=$(complete_line "rotconv interp -t quat,") || fail "$shell: completing 'rotconv interp -t quat,' failed"
  # -t takes the forms, the pseudo-form angle (src/cli: every command writes it) and, for interp
  # and resample alone, the rates.
  local rates="angvel angvel:body angacc angacc:body"
  compare_sets "$shell: 'rotconv interp -t quat,<Tab>'" \
    "$(printf '%s\nangle\n%s\n' "$forms" "${rates// /$'\n'}" | sed 's/^/quat,/')" "$got"
  for item in $got; do
    [[ $item == quat,angle ]] && continue
    if [[ " $rates " == *" ${item#quat,} "* ]]; then  # a usage error (2) if refused; no keys is 1
      "$ROTCONV" interp -f quat -t "$item" --steps 2 </dev/null >/dev/null 2>&1
      [ $? = 2 ] && fail "$shell: 'rotconv interp -t quat,<Tab>' offers $item, which rotconv interp rejects"
      continue
    fi
    form_is_accepted "${item#quat,}" || fail "$shell: 'rotconv interp -t quat,<Tab>' offers $item, which rotconv rejects"
  done
  expect "rotconv resample -t quat,angv" "$(printf '%s\n' quat,angvel quat,angvel:body)"
  expect "rotconv -t quat,angv" ""
  expect "rotconv -f euler:Z" "$(grep '^euler:Z' <<<"$forms")"
  expect "rotconv resample -f quat -t euler:zyx,euler:Z" "$(grep '^euler:Z' <<<"$forms" | sed 's/^/euler:zyx,/')"

  # Values of options, also as --option=value.
  expect "rotconv interp -f quat --method " "$(printf '%s\n' slerp nlerp squad bezier cubic cubic:symmetric channels:linear channels:cubic)"
  expect "rotconv --format=j" "$(printf '%s\n' --format=json --format=jsonl)"
  expect "rotconv -f quat --units " "$(printf '%s\n' deg rad)"
  expect "rotconv -f quat --delimiter " "$(printf '%s\n' auto comma semicolon tab space any)"
  expect "rotconv -f quat --input-format " "$(printf '%s\n' auto text json)"
  expect "rotconv mean --input-format=j" "--input-format=json"
  expect "rotconv -f quat --in-frame o" "$(printf '%s\n' opencv opengl)"
  expect "rotconv -f quat --in-frame p" "px4"
  expect "rotconv -f quat --in-frame ros --out-frame ros/p" "ros/px4"
  expect "rotconv -f quat --in-frame enu --out-frame enu/f" "$(printf '%s\n' enu/flu enu/frd)"
  expect "rotconv -f quat --delimiter=s" "$(printf '%s\n' --delimiter=semicolon --delimiter=space)"
  expect "rotconv -f quat --in-units " "$(printf '%s\n' deg rad)"
  expect "rotconv -f quat --out-units r" "rad"
  expect "rotconv -f quat -i $work/k" "$(printf '%s\n' "$work/keys.csv" "$work/kite.txt")"

  # Every option of each command, and no other: convert's at the start (it is the default,
  # with --version), each command's after its name.
  expect "rotconv -" "$(printf '%s\n%s\n' "${options[convert]}" "$top_only")"
  for c in "${COMMANDS[@]}"; do
    expect "rotconv $c -" "${options[$c]}"
  done
  # After -f quat: convert's options (a shell may leave out the -f already given).
  expect_within "rotconv -f quat -" "$(grep -vxE -- '-f|--from' <<<"${options[convert]}")" "${options[convert]}"
  expect_within "rotconv resample -f quat --t" "$(grep -E -- '^--t' <<<"${options[resample]}")" \
    "$(grep -E -- '^--t' <<<"${options[resample]}")"

  # After "--" every argument is a NUMBER: no options.
  expect "rotconv -f quat -- -" ""

  rm -rf "$work"
}

# unroff LINE: a line of a man page's .EX block as printed (the escapes that the page uses in
# them); status 1 for a line with another escape.
unroff() {
  local s=$1
  s=${s//\\-/-}
  s=${s//\\(aq/\'}
  s=${s//\\(dq/\"}
  s=${s//\\&/}
  s=${s//\\e/$'\x01'}
  [[ $s == *\\* ]] && return 1
  s=${s//$'\x01'/\\}
  printf '%s\n' "$s"
}
