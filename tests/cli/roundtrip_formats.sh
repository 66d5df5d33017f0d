#!/usr/bin/env bash
# Every output format of rotconv, piped back into rotconv, reads back to the same rotations
# (issue 14, item 2): for random rotations in every form, each of text, csv, json and jsonl is
# read back with -f FORM (csv by its header's names through --cols), and must give, with
# --lossless, the very numbers that reading the text back gives, which must be the rotations
# drawn (their quaternions within 1e-12). Then one JSON record holding many forms at once is
# read back by each of them. pretty is for people: it lays a record over several lines with
# labels and units ("quat (w x y z)  0.43 ..."), so it is not read back.
# Usage: roundtrip_formats.sh BIN_DIR
set -euo pipefail
bin=$(cd "$1" && pwd)
export PATH="$bin:$PATH"
export LC_ALL=C
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
n=300

forms=(quat quat:xyzw rpy ypr euler:ZYX euler:xyz euler:ZXZ euler:yxy euler:unity axisangle rotvec mrp gibbs
       matrix matrix:col matrix4 matrix4:col)

# The quaternions drawn, to compare against.
rotconv random -n $n --seed 14 -t quat --lossless > "$tmp/drawn"

# Each line of two files of quaternions agrees within 1e-12 (either sign).
same_rotations() {
  paste -d ' ' "$1" "$2" | awk -v what="$3" '
    NF != 8 { print what ": line " NR " has " NF " numbers"; bad = 1; exit }
    {
      d = 0; e = 0
      for (k = 1; k <= 4; k++) {
        a = $k - $(k + 4); b = $k + $(k + 4)
        d = (a < 0 ? -a : a) > d ? (a < 0 ? -a : a) : d
        e = (b < 0 ? -b : b) > e ? (b < 0 ? -b : b) : e
      }
      if ((d < e ? d : e) > 1e-12) { print what ": line " NR " differs by " (d < e ? d : e); bad = 1 }
    }
    END { exit bad }'
}

for form in "${forms[@]}"; do
  f=${form//:/_}
  rotconv random -n $n --seed 14 -t "$form" --lossless --format text > "$tmp/$f.text"
  rotconv -f "$form" -t "$form" --lossless -i "$tmp/$f.text" > "$tmp/$f.back.text"
  rotconv -f "$form" -t quat --lossless -i "$tmp/$f.text" > "$tmp/$f.quat"
  [ "$(wc -l < "$tmp/$f.quat")" = $n ] || { echo "$form text: $(wc -l < "$tmp/$f.quat") records read back"; fail=1; }
  same_rotations "$tmp/drawn" "$tmp/$f.quat" "$form text" || fail=1
  for format in csv json jsonl; do
    rotconv random -n $n --seed 14 -t "$form" --lossless --format $format > "$tmp/$f.$format"
    cols=()
    [ $format = csv ] && cols=(--cols "$(head -n 1 "$tmp/$f.csv")")
    if ! rotconv -f "$form" -t "$form" --lossless "${cols[@]}" -i "$tmp/$f.$format" > "$tmp/$f.back.$format"; then
      echo "$form $format: not read back"
      fail=1
    elif ! cmp -s "$tmp/$f.back.text" "$tmp/$f.back.$format"; then
      echo "$form $format: read back otherwise than text:"
      diff "$tmp/$f.back.text" "$tmp/$f.back.$format" | head -n 5
      fail=1
    fi
  done
done

# One record with many forms (a member each: "quat", "euler" with several sequences, ...):
# each form is read from its member, in each JSON format, and without --lossless too.
many=quat,rpy,ypr,euler:ZXZ,euler:unity,axisangle,rotvec,mrp,gibbs,matrix,matrix4
for format in json jsonl; do
  rotconv random -n $n --seed 14 -t $many --lossless --format $format > "$tmp/many.$format"
  rotconv random -n $n --seed 14 -t $many --format $format > "$tmp/many15.$format"
  for form in ${many//,/ } quat:xyzw matrix:col matrix4:col; do
    rotconv -f "$form" -t quat --lossless -i "$tmp/many.$format" > "$tmp/many.quat"
    same_rotations "$tmp/drawn" "$tmp/many.quat" "$form from the record of $many ($format)" || fail=1
    rotconv -f "$form" -t quat --lossless -i "$tmp/many15.$format" > "$tmp/many15.quat"
    # 15 significant digits: the rotations within 1e-12 still (matrices: a few ulps of 1e-15).
    same_rotations "$tmp/drawn" "$tmp/many15.quat" "$form from $many at 15 digits ($format)" || fail=1
  done
done

# JSON through rotconv again: a record's members come back in the second pass's output, and
# the rotation read back is the first's (a chain of conversions, as in a pipeline).
rotconv random -n $n --seed 14 -t rpy --lossless --format jsonl |
  rotconv -f rpy -t quat --lossless --format jsonl |
  rotconv -f quat -t matrix --lossless --format json |
  rotconv -f matrix -t quat --lossless > "$tmp/chain.quat"
same_rotations "$tmp/drawn" "$tmp/chain.quat" "rpy -> quat -> matrix -> quat through jsonl and json" || fail=1
rotconv random -n 3 --seed 14 -t rpy --format jsonl | rotconv -f rpy -t quat --format jsonl |
  rotconv -f quat -t matrix --format jsonl > "$tmp/chain.jsonl"
order='^\{"euler":\{"rpy":\[[^]]*\]\},"units":"deg","quat":\{[^}]*\},"matrix":\[\['
if [ "$(grep -cE "$order" "$tmp/chain.jsonl")" != 3 ]; then
  echo "the members of a JSON chain: expected euler, units, quat, matrix in that order:"
  cat "$tmp/chain.jsonl"
  fail=1
fi
exit $fail
