# Sourced by compare.sh and rates.sh: how one run of a command is measured.
#   cpu COMMAND   the CPU seconds (user + system) of one run, its output thrown away; with
#                 MODE=ir the instructions valgrind's callgrind counts instead (exact, and the
#                 same however busy the machine is: then runs=1)
#   median        the median of the numbers on standard input
# and $work, a folder for the inputs, removed at exit.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cpu() { /usr/bin/time -f '%U %S' bash -c "$1 > /dev/null" 2>&1 >/dev/null | tail -n 1 | awk '{printf "%.3f", $1 + $2}'; }
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
if [ "${MODE:-cpu}" = ir ]; then
  runs=1
  cpu() { valgrind --tool=callgrind --callgrind-out-file=/dev/null $1 2>&1 >/dev/null | grep -o 'Collected : [0-9]*' | grep -o '[0-9]*'; }
fi
