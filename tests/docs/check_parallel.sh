#!/usr/bin/env bash
# The README's recipes for GNU parallel are true: in its section "Scaling out with GNU parallel",
# each "rotconv ..." line of a ```sh block is run as one process, and each "parallel ..." line
# after it (but those with -S, which need other hosts) must write the same output byte for byte:
# as written (inputs of a few default 1 MB chunks), and again with --block 200k (about ten
# chunks, so that many chunk boundaries fall inside the input). Every "parallel ..." line must
# be in the man page's SCALING OUT too. Without parallel the test is skipped (status 77), unless
# ROTCONV_REQUIRE_PARALLEL=1 (as .ci/run sets), where it fails.
# Usage: check_parallel.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
if ! command -v parallel >/dev/null 2>&1; then
  [ "${ROTCONV_REQUIRE_PARALLEL:-}" = 1 ] &&
    die "'parallel' is not installed, and ROTCONV_REQUIRE_PARALLEL=1 (Debian package: parallel)"
  echo "SKIP: GNU parallel is not installed (Debian package: parallel); ROTCONV_REQUIRE_PARALLEL=1 fails instead"
  exit 77
fi
parallel --version 2>/dev/null | grep -q "GNU parallel" || die "'parallel' is not GNU parallel (moreutils has one too)"

readme=$ROOT/README.md
man=$ROOT/man/rotconv.1
bin_dir=$(cd "$(dirname "$ROTCONV")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The inputs the recipes name: quaternions as text, and as a CSV with a header, a name column
# and some quoted names that hold the separator (about 1.7 MB each).
"$ROTCONV" random -n 20000 --seed 14 -t quat >"$work/rotations.txt" || die "rotconv random failed"
"$ROTCONV" random -n 20000 --seed 15 -t quat --format csv |
  awk 'NR == 1 { print "name," $0; next } { printf "%s,%s\n", (NR % 997 ? "p" NR : "\"p, " NR "\""), $0 }' \
    >"$work/poses.csv" || die "could not make poses.csv"

# The recipes: the lines of the section's ```sh blocks that start with "rotconv " or "parallel ".
mapfile -t recipes < <(awk '/^## / { in_section = ($0 == "## Scaling out with GNU parallel") }
                            in_section && /^```/ { in_block = !in_block; next }
                            in_section && in_block && /^(rotconv|parallel) / { print }' "$readme")
# The man page's lines, as printed.
man_lines=()
while IFS= read -r line; do
  text=$(unroff "$line") && man_lines+=("$text")
done <"$man"
in_man() {
  local l
  for l in "${man_lines[@]}"; do [[ $l == "$1" ]] && return 0; done
  return 1
}

# run COMMAND: runs it in the work folder with the built rotconv first on the PATH; prints the
# file it writes (after the last '>').
run() {
  (cd "$work" && PATH="$bin_dir:$PATH" bash -c "$1") || fail "exit status $? from: $1"
}
out_of() { local f=${1##*> }; printf '%s' "${f%% *}"; }

one="" ran=0 csv=0
for recipe in "${recipes[@]}"; do
  out=$(out_of "$recipe")
  [[ -n $out && $out != "$recipe" ]] || { fail "README recipe without '> FILE': $recipe"; continue; }
  if [[ $recipe == rotconv* ]]; then
    rm -f "$work/$out"
    run "$recipe"
    one=$work/$out.one
    mv "$work/$out" "$one"
    [ -s "$one" ] || fail "README: the one-process command wrote nothing: $recipe"
    continue
  fi
  in_man "$recipe" || fail "README recipe not in the man page (SCALING OUT): $recipe"
  [[ $recipe == *" -S "* ]] && continue
  [ -n "$one" ] || { fail "README: no one-process 'rotconv' line before: $recipe"; continue; }
  for variant in "$recipe" "${recipe/#parallel /parallel --block 200k }"; do
    rm -f "$work/$out"
    run "$variant"
    if ! cmp -s "$one" "$work/$out"; then
      fail "not what one process writes: $variant"
      diff "$one" "$work/$out" | head -n 10 >&2
    fi
  done
  ran=$((ran + 1))
  [[ $recipe == *--header* ]] && csv=$((csv + 1))
done
((ran >= 2 && csv >= 1)) ||
  fail "README: expected recipes for a text file and a CSV with a header, found $ran ($csv with --header)"
finish
