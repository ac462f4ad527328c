#!/bin/sh
# cxx98_m32.sh SDK PROGRAMS_DIR WORK
# Every OPEN-R test program's sources (and klopfdog's power monitor, through its link)
# compile with g++ -m32 -std=c++98 -pedantic against the host SDK's headers, with the
# def.h/entry.h/stub the SDK's stubgen2 writes. Fails naming each file that does not.
# gcc33/ is left out: it is written as only gcc 3.3 (and the SDK's relaxed compiler) take it.
set -u
sdk=$1 programs=$2 work=$3
[ -x "$sdk/OPEN_R/bin/stubgen2" ] || { echo "FAIL: no stubgen2 in $sdk (target openr-host-sdk)"; exit 1; }
include=$sdk/OPEN_R/include
rm -rf "$work" && mkdir -p "$work" || exit 1
bad="" count=0
for cfg in "$programs"/*/*/stub.cfg; do
  component=$(dirname "$cfg")
  case $component in "$programs"/gcc33/*) continue ;; esac
  scratch=$work/$(basename "$(dirname "$component")")_$(basename "$component")
  mkdir -p "$scratch" && cp "$component"/*.cc "$component"/*.h "$cfg" "$scratch"/ || exit 1
  (cd "$scratch" && "$sdk/OPEN_R/bin/stubgen2" stub.cfg >/dev/null) || { bad="$bad $component(stubgen2)"; continue; }
  for source in "$scratch"/*.cc; do
    count=$((count + 1))
    if ! g++ -m32 -std=c++98 -pedantic -Wall -Werror -fsyntax-only -I"$scratch" -I"$component/../common" \
         -I"$include/R4000" -I"$include" -I"$include/MCOOP" "$source"; then
      bad="$bad $component/$(basename "$source")"
    fi
  done
done
[ "$count" -gt 0 ] || { echo "FAIL: no sources found under $programs"; exit 1; }
if [ -n "$bad" ]; then
  echo "FAIL: not C++98 for the robot (-m32 -std=c++98 -pedantic):$bad"
  exit 1
fi
echo "compiled $count sources with -m32 -std=c++98 -pedantic"
