#!/bin/sh
# openr_makefile_mips3.sh SDK SOURCE_DIR SCRATCH READELF
# klopfdog's on-robot objects (KlopfBody and the power monitor) built by their own Makefile
# with the SDK's variables (OPENRSDK_ROOT), against an SDK whose compiler makes o32 code for
# the dog's ISA (-march=mips3 -mabi=32): each .bin must come out a 32-bit little-endian MIPS
# ELF of that ISA.
set -u
sdk=$1 src=$2 scratch=$3 readelf=$4
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$scratch" && mkdir -p "$scratch" || fail "cannot make $scratch"
make -s -C "$scratch" -f "$src/robot/openr/Makefile" OPENRSDK_ROOT="$sdk" all || fail "make -f robot/openr/Makefile all"
count=0
for bin in "$scratch/KlopfBody.bin" "$scratch/PowerMonitor/powerMonitor.bin"; do
  [ -f "$bin" ] || fail "no $bin"
  header=$("$readelf" -h "$bin") || fail "$readelf -h $bin"
  for want in "Class: *ELF32" "little endian" "Machine: *MIPS R3000" "Flags:.*mips3"; do
    echo "$header" | grep -q "$want" || fail "$bin: no '$want' in its ELF header:
$header"
  done
  echo "ok: ${bin#$scratch/}: $(echo "$header" | grep -E 'Class|Flags' | tr -s ' ' | tr '\n' ' ')"
  count=$((count + 1))
done
echo "ok: $count on-robot objects built by their Makefiles as o32 MIPS III code"
