#!/bin/sh
# makefile_build.sh MAKE SDK SOURCE_DIR SCRATCH BIN_CHECK
# Builds KlopfBody with robot/openr/Makefile through the host SDK, as a lab engineer builds
# it with Sony's, in SCRATCH (out of the source tree), installs it on a memory-stick tree,
# and checks the stick: KLOPFBDY.BIN gzipped, the CONF files, and the .bin loadable by the
# emulator's loader (BIN_CHECK: dlopen, ABI tag, well-known entry).
set -u
make=$1 sdk=$2 src=$3 scratch=$4 bin_check=$5
fail() {
  echo "FAIL: $*"
  exit 1
}
[ -x "$sdk/OPEN_R/bin/stubgen2" ] || fail "no host SDK at $sdk (build the openr-host-sdk target)"
rm -rf "$scratch" && mkdir -p "$scratch/build" || fail "cannot make $scratch"
stick=$scratch/MS
"$make" -C "$scratch/build" -f "$src/robot/openr/Makefile" OPENRSDK_ROOT="$sdk" || fail "make"
"$make" -C "$scratch/build" -f "$src/robot/openr/Makefile" OPENRSDK_ROOT="$sdk" INSTALLDIR="$stick" install ||
  fail "make install"
for f in MW/OBJS/KLOPFBDY.BIN MW/OBJS/POWERMON.BIN MW/CONF/OBJECT.CFG MW/CONF/CONNECT.CFG; do
  [ -f "$stick/OPEN-R/$f" ] || fail "make install left no OPEN-R/$f"
done
gzip -t "$stick/OPEN-R/MW/OBJS/KLOPFBDY.BIN" || fail "KLOPFBDY.BIN is not gzipped"
gzip -dc "$stick/OPEN-R/MW/OBJS/KLOPFBDY.BIN" >"$scratch/KLOPFBDY.so" || fail "gunzip"
cmp "$scratch/KLOPFBDY.so" "$scratch/build/KlopfBody.bin" || fail "KLOPFBDY.BIN is not KlopfBody.bin"
for dir in "$src/robot/openr" "$src/robot/openr/PowerMonitor"; do
  written=$(ls "$dir" | grep -E '\.o$|\.d$|\.bin$|^def\.h$|^entry\.h$|Stub\.' | tr '\n' ' ')
  [ -z "$written" ] || fail "the build wrote into the source tree: $dir: $written"
done
"$bin_check" "$scratch/KLOPFBDY.so" KlopfBody 1 2 || fail "KLOPFBDY.BIN does not load"
gzip -dc "$stick/OPEN-R/MW/OBJS/POWERMON.BIN" >"$scratch/POWERMON.so" || fail "POWERMON.BIN is not gzipped"
"$bin_check" "$scratch/POWERMON.so" PowerMonitor 1 1 || fail "POWERMON.BIN does not load"
# A second make has nothing to do.
"$make" -C "$scratch/build" -f "$src/robot/openr/Makefile" OPENRSDK_ROOT="$sdk" -q KlopfBody.bin ||
  fail "a second make would rebuild KlopfBody.bin"
echo "ok: robot/openr/Makefile built and installed KLOPFBDY.BIN ($(wc -c <"$stick/OPEN-R/MW/OBJS/KLOPFBDY.BIN") bytes gzipped)"
