#!/usr/bin/env bash
# The README's quick start works as root without sudo (a fresh Debian container) and as a user
# with sudo, and skips apt when everything is installed. Its fenced block under "Quick start"
# is exactly two lines, the second `.ci/run`; the first is run here, unchanged, in bash, sh and
# zsh, in a copy of the source tree, with PATH giving stubs of apt-get, dpkg-query, id and
# (for the user) sudo that log their arguments, in front of links to every other program on
# PATH (so cmake and g++ are the real ones, and a real sudo is hidden). Nothing is installed
# and the network is not used; the build and the conversion are real (the first case builds
# the rotconv target from scratch, the others relink it; .ci/run lets that build use ccache,
# filled by its own release build, through CMAKE_CXX_COMPILER_LAUNCHER).
# Usage: check_readme_quickstart.sh ROTCONV REPO_ROOT
source "$(dirname "$0")/lib.sh"
need_program cmake cmake
need_program g++ g++

readme=$ROOT/README.md
[ -f "$readme" ] || die "no README.md"
expected_quat="0.707106781186548 0 0 0.707106781186548"

# The fenced block under "## Quick start": its lines, without the fences.
block=$(awk '/^## / { in_section = ($0 ~ /^## Quick start/) }
             in_section && /^```/ { if (open) exit; open = 1; next }
             in_section && open' "$readme")
[ -n "$block" ] || die "README.md: no fenced block under '## Quick start'"
lines=$(wc -l <<<"$block")
((lines == 2)) || fail "README.md: the quick-start block has $lines lines, not 2 (a one-line command, then .ci/run)"
first=$(head -n 1 <<<"$block")
second=$(sed -n 2p <<<"$block")
[[ $second == ".ci/run" ]] || fail "README.md: the quick start's second command is '$second', not '.ci/run'"

# The copy lives in the build folder, beside the build that runs this test: the two trees then
# sit at the same depth under the repository, so a compiler cache whose base is the repository
# (CCACHE_BASEDIR, as .ci/run sets it) sees the same relative paths in both builds.
work=$(mktemp -d "$(dirname "$ROTCONV")/quickstart.XXXXXX") || die "mktemp failed"
trap 'rm -rf "$work"' EXIT

# The source tree as a user would have it (no build folder).
mkdir "$work/src"
for part in CMakeLists.txt src tests man completions; do
  cp -R "$ROOT/$part" "$work/src/" || die "cannot copy $part"
done

# Every program on PATH, except the ones stubbed (and sudo, which the root case must not have).
stubbed=" apt-get apt dpkg-query id sudo "
real_id=$(command -v id) || die "no id program"
mkdir "$work/bin"
IFS=: read -r -a path_dirs <<<"$PATH"
for dir in "${path_dirs[@]}"; do
  [ -d "$dir" ] || continue
  for program in "$dir"/*; do
    name=${program##*/}
    [[ -f $program && -x $program && $stubbed != *" $name "* && ! -e $work/bin/$name ]] || continue
    ln -s "$program" "$work/bin/$name"
  done
done
[ -e "$work/bin/cmake" ] || die "cmake is not on PATH"

# make_stubs DIR UID INSTALLED SUDO: the stubs of one case. UID is what `id -u` says; INSTALLED
# (yes/no) whether dpkg-query reports the packages installed; SUDO (yes/no) whether there is a
# sudo. Each logs one line to DIR/log.
make_stubs() {
  local dir=$1 uid=$2 installed=$3 sudo=$4
  mkdir -p "$dir"
  : >"$dir/log"
  cat >"$dir/id" <<EOF
#!/bin/sh
case "\$*" in
  -u|--user) echo $uid ;;
  -un|-nu) if [ $uid = 0 ]; then echo root; else echo user; fi ;;
  *) exec "$real_id" "\$@" ;;
esac
EOF
  # apt-get: as root (uid 0, or through the sudo stub) it logs and succeeds; as a user it
  # fails as the real one does.
  cat >"$dir/apt-get" <<EOF
#!/bin/sh
if [ -n "\${QUICKSTART_STUB_SUDO:-}" ]; then how=sudo; elif [ $uid = 0 ]; then how=root; else how=user; fi
echo "apt-get (\$how) \$*" >>"$dir/log"
if [ \$how = user ]; then
  echo "E: Could not open lock file /var/lib/dpkg/lock-frontend - open (13: Permission denied)" >&2
  exit 100
fi
exit 0
EOF
  # dpkg-query -W [-f=FORMAT] PACKAGE...: each package installed, or none known.
  cat >"$dir/dpkg-query" <<EOF
#!/usr/bin/env bash
echo "dpkg-query \$*" >>"$dir/log"
format='\${Package}\t\${Version}\n' packages=() status=0
while [ \$# -gt 0 ]; do
  case \$1 in
    -f|--showformat) format=\$2; shift ;;
    -f*) format=\${1#-f}; format=\${format#=} ;;
    --showformat=*) format=\${1#*=} ;;
    -*) ;;
    *) packages+=("\$1") ;;
  esac
  shift
done
for p in "\${packages[@]}"; do
  if [ $installed = yes ]; then
    s=\${format//'\${db:Status-Abbrev}'/ii }
    s=\${s//'\${db:Status-Status}'/installed}
    s=\${s//'\${Status}'/install ok installed}
    s=\${s//'\${Package}'/\$p}
    s=\${s//'\${binary:Package}'/\$p}
    s=\${s//'\${Version}'/1.0}
    printf '%b' "\$s"
  else
    echo "dpkg-query: no packages found matching \$p" >&2
    status=1
  fi
done
exit \$status
EOF
  if [ "$sudo" = yes ]; then
    cat >"$dir/sudo" <<EOF
#!/bin/sh
echo "sudo \$*" >>"$dir/log"
case \$1 in -*) echo "sudo stub: options are not supported: \$*" >&2; exit 1 ;; esac
QUICKSTART_STUB_SUDO=1 exec "\$@"
EOF
  fi
  chmod +x "$dir"/*
}

# The stubs shadow the tools, and the root case has no sudo at all.
make_stubs "$work/probe" 0 no no
PATH="$work/probe:$work/bin" bash -c 'command -v sudo' >/dev/null &&
  die "the root case would still find a sudo: $(PATH="$work/probe:$work/bin" bash -c 'command -v sudo')"
[[ $(PATH="$work/probe:$work/bin" bash -c 'command -v apt-get') == "$work/probe/apt-get" ]] ||
  die "the apt-get stub does not shadow the real one"

shells=(bash)
command -v sh >/dev/null && shells+=(sh)
command -v zsh >/dev/null && shells+=(zsh)

# run_case NAME UID INSTALLED SUDO SHELL: run the first command; check the build and the
# conversion. On success, log holds the stubs' log.
log=""
run_case() {
  local name=$1 uid=$2 installed=$3 sudo=$4 shell=$5 dir out status last
  log=""
  dir=$work/case-$name-$shell
  make_stubs "$dir" "$uid" "$installed" "$sudo"
  rm -f "$work/src/build/rotconv"  # so that the command must build it
  out=$(cd "$work/src" && PATH="$dir:$work/bin" "$(command -v "$shell")" -c "$first" </dev/null 2>&1)
  status=$?
  last=$(tail -n 1 <<<"$out")
  if ((status != 0)) || [[ $last != "$expected_quat" ]]; then
    fail "quick start ($name, $shell): exit status $status, last line '$last' instead of '$expected_quat'; the output ends:"$'\n'"$(tail -n 15 <<<"$out")"$'\n'"stub log:"$'\n'"$(cat "$dir/log")"
    return 1
  fi
  [ -x "$work/src/build/rotconv" ] || { fail "quick start ($name, $shell): no build/rotconv was built"; return 1; }
  log=$(cat "$dir/log")
}

# check_log NAME SHELL LOG HOW: apt-get ran update, then install -y, each HOW (root or
# sudo); through sudo exactly when HOW is sudo. HOW "none": neither apt-get nor sudo ran.
check_log() {
  local name=$1 shell=$2 log=$3 how=$4 apt
  apt=$(grep '^apt-get ' <<<"$log")
  if [[ $how == none ]]; then
    [ -z "$apt" ] || fail "quick start ($name, $shell): everything is installed, yet apt-get ran: $apt"
    grep -q '^sudo ' <<<"$log" && fail "quick start ($name, $shell): everything is installed, yet sudo ran: $(grep '^sudo ' <<<"$log")"
    return
  fi
  if ! grep -qE "^apt-get \\($how\\) update\$" <<<"$apt" ||
     ! grep -qE "^apt-get \\($how\\) install( .*)? -y( .*)? cmake( |\$)" <<<"$apt" ||
     [[ $(grep -vE "^apt-get \\($how\\) " <<<"$apt") ]] ||
     [[ $(head -n 1 <<<"$apt") != *" update" ]]; then
    fail "quick start ($name, $shell): expected apt-get update, then apt-get install -y ... cmake ..., run as $how; apt-get ran:"$'\n'"${apt:-(never)}"
  fi
  if [[ $how == sudo ]]; then
    grep -q '^sudo apt-get update$' <<<"$log" || fail "quick start ($name, $shell): 'sudo apt-get update' did not run"
  fi
}

for shell in "${shells[@]}"; do
  run_case root-missing 0 no no "$shell" && check_log root-missing "$shell" "$log" root
  run_case user-missing 1000 no yes "$shell" && check_log user-missing "$shell" "$log" sudo
  run_case root-installed 0 yes no "$shell" && check_log root-installed "$shell" "$log" none
  # A user without sudo, with everything installed, needs no sudo either.
  run_case user-installed 1000 yes no "$shell" && check_log user-installed "$shell" "$log" none
done
finish
