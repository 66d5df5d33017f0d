#!/usr/bin/env bash
# A bad record in the middle of the input, in every input format and for every command that
# reads records (issue 20, "Tests that would have caught these"; CLI.md "Errors and exit
# status"; the man page's EXIT STATUS and the streaming rules of interp and resample):
#
#   formats   text (a comment and a blank line first), CSV with a header and --cols by name (and a
#             pass-through column), JSON lines, one JSON array (an element a line), NUMBERs as
#             arguments;
#   commands  convert, convert --unwrap, interp, resample (slerp, which streams, and cubic, which
#             holds its keys), compose, compose --running, inverse, apply, diff, mean, align,
#             identify;
#   bad       a field that is not a number, a record one number short (text and CSV), a JSON line
#             cut short (JSON lines), two bad records in a row.
#
# Fail-fast: exit status 1, one error message, naming the bad record's line (or argument); on
# standard output, what the records before the bad one give: for the commands that write a
# record per record (convert, compose, inverse, apply, diff) and a streaming resample, exactly
# the output of those records alone (key times off the sample grid, so that the last sample
# before the bad key is the same either way); nothing for the commands that hold their records
# until the end (interp, resample --method cubic, mean, align, identify), whose result needs
# them all. --keep-going: exit status 1, one error message a bad record, naming it, and exactly
# the output of the good records alone (before and after the bad one): every good record of a
# per-record command, the result computed from the good records of the others.
#
# Then -j: convert on a regular file of 40000 records (several of convert's 512 KiB chunks) with
# bad records spread through it (the first record, chunk boundaries, the last line), in text,
# CSV with a header and JSON lines, fail-fast and --keep-going: -j 2, -j 3 and -j 0 give the
# same standard output, standard error and exit status as -j 1, byte for byte (man page,
# --threads). Then the other per-record commands (compose, inverse, apply, diff, and compose
# --running and diff --consecutive, which stay on one thread) on the same records as text, with
# frames, fail-fast and --keep-going: -j 2 and -j 0 against -j 1 alike (issue 22, item 12).
# Usage: bad_record_middle.sh BIN_DIR
set -uo pipefail
bin=$(cd "$1" && pwd)
export PATH="$bin:$PATH"
export LC_ALL=C
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
checks=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# The good records, a record a line (numbers separated by spaces), for each schema.
good=6 # records, the bad one goes after the third
rotconv random -n $good --seed 20 -t quat --precision 9 > "$tmp/q1"
rotconv random -n $good --seed 21 -t quat --precision 9 > "$tmp/q2"
rotconv random -n $good --seed 22 -t euler:ZYX,quat --precision 9 > "$tmp/eq"
# Key times 0, 1.3, 2.6, ...: the last key before the bad one (2.6) is not a sample at --fps 2.
awk '{ printf "%.1f\n", (NR - 1) * 1.3 }' "$tmp/q1" > "$tmp/times"
printf '%s\n' "1 0 0" "0 1 0" "0 0 1" "1 1 0" "0 1 1" "1 0 1" > "$tmp/v1"
paste -d ' ' "$tmp/q1" "$tmp/v1" > "$tmp/quat_vector"
paste -d ' ' "$tmp/q1" "$tmp/q2" > "$tmp/quat_quat"
paste -d ' ' "$tmp/times" "$tmp/q1" > "$tmp/time_quat"
rotconv apply -f quat -i "$tmp/quat_vector" --precision 9 > "$tmp/v2"
paste -d ' ' "$tmp/v1" "$tmp/v2" > "$tmp/pairs"
cp "$tmp/eq" "$tmp/euler_quat"
cp "$tmp/q1" "$tmp/quat"

# A schema (its records are the file $tmp/SCHEMA): the slots' sizes, the CSV names of the
# numbers, the JSON members of the slots.
declare -A sizes names keys
sizes[quat]="4" names[quat]=qw,qx,qy,qz keys[quat]=quat
sizes[time_quat]="1 4" names[time_quat]=t,qw,qx,qy,qz keys[time_quat]="t quat"
sizes[quat_quat]="4 4" names[quat_quat]=qw,qx,qy,qz,rw,rx,ry,rz keys[quat_quat]="a b"
sizes[quat_vector]="4 3" names[quat_vector]=qw,qx,qy,qz,vx,vy,vz keys[quat_vector]="quat vector"
sizes[pairs]="3 3" names[pairs]=ax,ay,az,bx,by,bz keys[pairs]="a b"
sizes[euler_quat]="3 4" names[euler_quat]=u1,u2,u3,k1,k2,k3,k4 keys[euler_quat]="u k"

# The cases: a name, the schema, the command line, and what fail-fast writes: "before" (what the
# records before the bad one give) or "nothing".
cases=(
  "convert|quat|convert -f quat -t ypr|before"
  "convert_unwrap|quat|convert -f quat -t ypr --unwrap|before"
  "interp|quat|interp -f quat -t quat --steps 7|nothing"
  "resample_slerp|time_quat|resample -f quat -t quat --fps 2|before"
  "resample_cubic|time_quat|resample -f quat -t quat --fps 2 --method cubic|nothing"
  "compose|quat_quat|compose -f quat,quat -t ypr|before"
  "compose_running|quat|compose -f quat -t quat --running|before"
  "inverse|quat|inverse -f quat -t rotvec|before"
  "apply|quat_vector|apply -f quat|before"
  "diff|quat_quat|diff -f quat,quat -t quat|before"
  "mean|quat|mean -f quat -t quat|nothing"
  "align|pairs|align -t quat|nothing"
  "identify|euler_quat|identify -f euler -k quat|nothing"
)

# Writes the records of file $1 (the schema $2) in format $3 to stdout; the records at the lines
# of the list $4 (" 4 5 ", 1-based) are bad, of kind $5: "number" (the second number is 'x'),
# "short" (the last number missing), "cut" (a JSON line cut short); NUMBERs are written one a
# line.
render() {
  local file=$1 schema=$2 format=$3 bad=$4 kind=$5
  awk -v format="$format" -v bad="$bad" -v kind="$kind" -v sizes="${sizes[$schema]}" \
    -v names="${names[$schema]}" -v keys="${keys[$schema]}" '
    BEGIN {
      nslots = split(sizes, size, " "); split(keys, key, " ")
      if (format == "text") { print "# a comment, then a blank line"; print "" }
      if (format == "csv") print "name," names
      if (format == "array") printf "["
    }
    {
      n = split($0, v, " ")
      spoiled = index(bad, " " NR " ") > 0
      id = spoiled ? "bad" : "r" (++good)
      if (spoiled && kind == "number") v[2] = "x"
      if (spoiled && kind == "short") n--
      if (format == "text") { line = v[1]; for (i = 2; i <= n; i++) line = line " " v[i]; print line }
      else if (format == "csv") { line = id; for (i = 1; i <= n; i++) line = line "," v[i]; print line }
      else if (format == "args") { for (i = 1; i <= n; i++) print v[i] }
      else {
        at = 0; line = "{\"name\":\"" id "\""
        for (s = 1; s <= nslots; s++) {
          line = line ",\"" key[s] "\":"
          if (size[s] == 1) { at++; line = line (v[at] == "x" ? "\"x\"" : v[at]); continue }
          line = line "["
          for (i = 1; i <= size[s]; i++) { at++; line = line (i > 1 ? "," : "") (v[at] == "x" ? "\"x\"" : v[at]) }
          line = line "]"
        }
        line = line "}"
        if (spoiled && kind == "cut") line = substr(line, 1, index(line, "[") + 4)
        if (format == "array") printf "%s%s", (NR > 1 ? ",\n" : ""), line
        else print line
      }
    }
    END { if (format == "array") print "]" }' "$file"
}

# The first line of the input that holds record $1 (1-based) in format $2; for NUMBERs, the
# argument number of number $3 (1-based) of that record, given $4 numbers a record.
where_of() {
  case $2 in
    text) echo "line $(($1 + 2))" ;;
    csv) echo "line $(($1 + 1))" ;;
    jsonl | array) echo "line $1" ;;
    args) echo "argument $((($1 - 1) * $4 + $3))" ;;
  esac
}

# Runs `rotconv WORDS...` on the input file $2 (format $1: NUMBERs are its lines as arguments);
# stdout to $3, stderr to $4; prints the exit status.
run() {
  local format=$1 input=$2 out=$3 err=$4
  shift 4
  if [ "$format" = args ]; then
    mapfile -t numbers < "$input"
    rotconv "$@" "${numbers[@]}" > "$out" 2> "$err"
  else
    rotconv "$@" < "$input" > "$out" 2> "$err"
  fi
  echo $?
}

# The options a format adds to a schema's command line.
format_options() {
  local schema=$1 format=$2
  case $format in
    csv)
      local cols=${names[$schema]}
      if [ "$schema" = time_quat ]; then
        echo "--time-col t --cols ${cols#t,}"
      else
        echo "--cols $cols"
      fi
      ;;
    jsonl | array)
      case $schema in
        quat_quat | pairs) echo "--cols a,b" ;;
        euler_quat) echo "--cols u,k" ;;
      esac
      ;;
  esac
}

# The error lines of file $1, and whether there are $2 of them, each naming a place in the list
# $3 (places separated by '|'), in order.
errors_name() {
  local file=$1 count=$2 places=$3
  local lines
  lines=$(grep '^rotconv: error: ' "$file")
  [ "$(printf '%s' "$lines" | grep -c '^')" = "$count" ] || return 1
  local i=0 place
  IFS='|' read -ra wanted <<< "$places"
  while IFS= read -r line; do
    place=${wanted[$i]}
    [[ $line == "rotconv: error: $place:"* || $line == "rotconv: error: $place,"* ]] || return 1
    i=$((i + 1))
  done <<< "$lines"
}

# The command line of a case in a format (the array `words`), and what its good records give
# alone (good.out) and what those before record $5 give alone (before.out: nothing for the
# commands that write nothing when a record is bad).
references() {
  local name=$1 schema=$2 command=$3 format=$4 first_bad=$5 writes=$6
  local file=$tmp/$schema
  local options
  options=$(format_options "$schema" "$format")
  # shellcheck disable=SC2206
  words=($command $options)
  head -n $((first_bad - 1)) "$file" > "$tmp/before_records"
  render "$tmp/before_records" "$schema" "$format" "" none > "$tmp/before_input"
  render "$file" "$schema" "$format" "" none > "$tmp/good_input"
  local status
  status=$(run "$format" "$tmp/good_input" "$tmp/good.out" "$tmp/good.err" "${words[@]}")
  [ "$status" = 0 ] || fail "$name, $format: the good records alone: exit status $status ($(head -n 2 "$tmp/good.err"))"
  if [ "$writes" = before ]; then
    status=$(run "$format" "$tmp/before_input" "$tmp/before.out" "$tmp/before.err" "${words[@]}")
    [ "$status" = 0 ] || fail "$name, $format: the records before the bad one alone: exit status $status"
  else
    : > "$tmp/before.out"
  fi
}

# One case in one format with one kind of bad record: $5 bad records from record $4 on (the
# records after them keep their numbers), against the references.
check_case() {
  local name=$1 schema=$2 first_bad=$3 nbad=$4 format=$5 kind=$6 writes=$7
  local file=$tmp/$schema
  local size=0 s
  for s in ${sizes[$schema]}; do size=$((size + s)); done
  # The input: the good records with nbad copies of record first_bad put in before it, spoiled.
  awk -v at="$first_bad" -v n="$nbad" 'NR == at { for (k = 0; k < n; k++) print } { print }' "$file" > "$tmp/all"
  local bad_lines=" " k
  for ((k = 0; k < nbad; k++)); do bad_lines+="$((first_bad + k)) "; done
  render "$tmp/all" "$schema" "$format" "$bad_lines" "$kind" > "$tmp/input"
  local what="$name, $format, $kind$([ "$nbad" -gt 1 ] && echo " x$nbad")"
  local places=""
  for ((k = 0; k < nbad; k++)); do
    local number=2
    [ "$kind" = short ] && number=$size
    places+="$([ -n "$places" ] && echo '|')$(where_of $((first_bad + k)) "$format" $number $size)"
  done
  local first_place=${places%%|*}
  checks=$((checks + 1))
  local status

  # Fail-fast.
  status=$(run "$format" "$tmp/input" "$tmp/out" "$tmp/err" "${words[@]}")
  [ "$status" = 1 ] || fail "$what, fail-fast: exit status $status, not 1"
  errors_name "$tmp/err" 1 "$first_place" ||
    fail "$what, fail-fast: not one error naming $first_place: $(grep '^rotconv: error' "$tmp/err" | head -n 3)"
  if ! cmp -s "$tmp/out" "$tmp/before.out"; then
    if [ "$writes" = before ]; then
      fail "$what, fail-fast: the output is not that of the records before the bad one:" \
        "$(diff "$tmp/before.out" "$tmp/out" | head -n 6)"
    else
      fail "$what, fail-fast: wrote $(wc -l < "$tmp/out") lines, none expected: $(head -n 2 "$tmp/out")"
    fi
  fi

  # --keep-going.
  status=$(run "$format" "$tmp/input" "$tmp/out" "$tmp/err" "${words[@]}" --keep-going)
  [ "$status" = 1 ] || fail "$what, --keep-going: exit status $status, not 1"
  errors_name "$tmp/err" "$nbad" "$places" ||
    fail "$what, --keep-going: not $nbad error(s) naming $places: $(grep '^rotconv: error' "$tmp/err" | head -n 3)"
  cmp -s "$tmp/out" "$tmp/good.out" ||
    fail "$what, --keep-going: the output is not that of the good records alone:" \
      "$(diff "$tmp/good.out" "$tmp/out" | head -n 6)"
}

for spec in "${cases[@]}"; do
  IFS='|' read -r name schema command writes <<< "$spec"
  for format in text csv jsonl array args; do
    references "$name" "$schema" "$command" "$format" 4 "$writes"
    kinds="number"
    case $format in
      text | csv) kinds="number short" ;;
      jsonl) kinds="number cut" ;;
    esac
    for kind in $kinds; do
      check_case "$name" "$schema" 4 1 "$format" "$kind" "$writes"
    done
    check_case "$name" "$schema" 4 2 "$format" number "$writes"
  done
done

# same_as_one_thread WHAT FILE J... -- WORDS...: rotconv WORDS on FILE (as standard input) with
# each -j J gives the standard output, standard error and exit status of -j 1 ($tmp/j1.*, $s1).
same_as_one_thread() {
  local what=$1 file=$2 j sn
  shift 2
  local js=()
  while [ "$1" != -- ]; do js+=("$1"); shift; done
  shift
  for j in "${js[@]}"; do
    checks=$((checks + 1))
    rotconv "$@" -j "$j" < "$file" > "$tmp/jn.out" 2> "$tmp/jn.err"
    sn=$?
    [ "$sn" = "$s1" ] || fail "$what, -j $j: exit status $sn, with -j 1 $s1"
    cmp -s "$tmp/j1.out" "$tmp/jn.out" ||
      fail "$what, -j $j: standard output differs from -j 1's: $(cmp "$tmp/j1.out" "$tmp/jn.out" 2>&1 | head -n 1)"
    cmp -s "$tmp/j1.err" "$tmp/jn.err" ||
      fail "$what, -j $j: standard error differs from -j 1's: $(diff "$tmp/j1.err" "$tmp/jn.err" | head -n 4)"
  done
}

# -j: 40000 records with bad ones spread through them, in text, CSV with a header and JSON lines.
n=40000
rotconv random -n $n --seed 23 -t quat --lossless > "$tmp/many"
# --keep-going: bad records at the first record, the middle, around the 512 KiB chunk boundaries
# (about 13000 lines of these lengths a chunk) and the last line; fail-fast: from 13001 on.
declare -A bad_at=([keep-going]=" 1 2 20000 12999 13000 13001 26000 26001 39999 40000 " [fail-fast]=" 13001 26000 ")
declare -A written=([keep-going]=$((n - 10)) [fail-fast]=13000)
declare -A messages=([keep-going]=10 [fail-fast]=1)
for mode in keep-going fail-fast; do
  kg=()
  [ $mode = keep-going ] && kg=(--keep-going)
  awk -v bad="${bad_at[$mode]}" '{ if (index(bad, " " NR " ")) { $2 = "x" } print }' "$tmp/many" > "$tmp/many_bad"
  cp "$tmp/many_bad" "$tmp/many.text"
  awk 'BEGIN { print "name,qw,qx,qy,qz" } { gsub(/ /, ","); print "r" NR "," $0 }' "$tmp/many_bad" > "$tmp/many.csv"
  awk '{ x = ($2 == "x") ? "\"x\"" : $2; printf "{\"id\":%d,\"quat\":[%s,%s,%s,%s]}\n", NR, $1, x, $3, $4 }' \
    "$tmp/many_bad" > "$tmp/many.jsonl"
  for input in text csv jsonl; do
    cols=()
    [ $input = csv ] && cols=(--cols qw,qx,qy,qz)
    for out in text csv json; do
      words=(-f quat -t ypr,quat --format $out "${cols[@]}" "${kg[@]}")
      what="convert, $input input, $mode, --format $out"
      rotconv "${words[@]}" -j 1 -i "$tmp/many.$input" > "$tmp/j1.out" 2> "$tmp/j1.err"
      s1=$?
      checks=$((checks + 1))
      [ "$s1" = 1 ] || fail "$what, -j 1: exit status $s1, not 1"
      got=$(grep -c '' "$tmp/j1.out")
      [ $out = csv ] && got=$((got - 1))
      [ $out = json ] && got=$(grep -c '"quat"' "$tmp/j1.out")
      [ "$got" = "${written[$mode]}" ] || fail "$what, -j 1: $got records written, not ${written[$mode]}"
      errs=$(grep -c '^rotconv: error: ' "$tmp/j1.err")
      [ "$errs" = "${messages[$mode]}" ] || fail "$what, -j 1: $errs error messages, not ${messages[$mode]}"
      same_as_one_thread "$what" "$tmp/many.$input" 2 3 0 -- "${words[@]}"
    done
  done
done
# The other per-record commands take -j too: the same output as one thread, byte for byte.
paste -d ' ' "$tmp/many" <(tail -n +2 "$tmp/many"; head -n 1 "$tmp/many") > "$tmp/many.quat_quat"
awk '{ print $0, NR % 7 - 3, 1, -2 }' "$tmp/many" > "$tmp/many.quat_vector"
cp "$tmp/many" "$tmp/many.quat"
for command in "compose -f quat,quat --right" "compose -f quat,quat --running" "inverse -f quat" \
  "apply -f quat" "apply -f quat --vector 1,0,0 -t vector,quat" "diff -f quat,quat -t quat,angle" "diff -f quat --consecutive"; do
  # shellcheck disable=SC2206
  words=($command --in-frame enu --out-frame ned)
  [[ $command == *--right ]] && words=(compose -f quat,quat --right "euler:ZYX 90 0 0" --in-frame enu --out-frame ned)
  case $command in
    "compose -f quat,quat"* | "diff -f quat,quat"*) input=quat_quat ;;
    "apply -f quat") input=quat_vector ;;
    *) input=quat ;;
  esac
  for mode in keep-going fail-fast; do
    kg=()
    [ $mode = keep-going ] && kg=(--keep-going)
    awk -v bad="${bad_at[$mode]}" '{ if (index(bad, " " NR " ")) { $2 = "x" } print }' "$tmp/many.$input" > "$tmp/many_bad"
    what="$command, $mode"
    rotconv "${words[@]}" "${kg[@]}" -j 1 -i "$tmp/many_bad" > "$tmp/j1.out" 2> "$tmp/j1.err"
    s1=$?
    checks=$((checks + 1))
    [ "$s1" = 1 ] || fail "$what, -j 1: exit status $s1, not 1"
    [ "$(grep -c '' "$tmp/j1.out")" -gt 1000 ] || fail "$what, -j 1: $(grep -c '' "$tmp/j1.out") lines written"
    same_as_one_thread "$what" "$tmp/many_bad" 2 0 -- "${words[@]}" "${kg[@]}"
  done
done
# mean and align write one result from all the records: no -j (a usage error, not a silent thread).
for command in "mean -f quat" "align"; do
  checks=$((checks + 1))
  # shellcheck disable=SC2086
  rotconv $command -j 2 -i "$tmp/quat" > /dev/null 2>&1
  s=$?
  [ $s = 2 ] || fail "$command -j 2: exit status $s, not 2"
done

echo "$checks checks, $failures failures"
[ "$failures" = 0 ]
