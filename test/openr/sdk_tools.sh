#!/bin/sh
# sdk_tools.sh SDK SCRATCH: the host SDK's tools on their own. stubgen2 takes Sony's stub.cfg
# grammar and refuses a malformed line naming file:line; mkbin refuses a bad .ocf naming
# file:line and links a good one; gzcp writes a gzipped copy.
set -u
sdk=$1 scratch=$2
fail() {
  echo "FAIL: $*"
  exit 1
}
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || fail "cannot make $scratch"
stubgen=$sdk/OPEN_R/bin/stubgen2 mkbin=$sdk/OPEN_R/bin/mkbin gzcp=$sdk/OPEN_R/bin/gzcp
for tool in "$stubgen" "$mkbin" "$gzcp" "$sdk/bin/mipsel-linux-g++" "$sdk/bin/mipsel-linux-strip"; do
  [ -x "$tool" ] || fail "$tool is missing"
done

good='// a comment, and a blank line

ObjectName : Tiny
NumOfOSubject   : 1
NumOfOObserver  : 2
Service : "Tiny.Out.OCommandVectorData.S", null, Ready()
Service : "Tiny.In.OSensorFrameVectorData.O" , null, Notify()   // trailing comment
Service : "Tiny.DummyObserver.DoNotConnect.O", null, null
Extra : Later()
'
printf '%s' "$good" >stub.cfg
"$stubgen" stub.cfg >/dev/null || fail "stubgen2 refused a good stub.cfg"
for f in def.h entry.h TinyStub.h TinyStub.cc; do [ -f "$f" ] || fail "stubgen2 wrote no $f"; done
grep -q 'const int obsDummyObserver = 1;' def.h || fail "def.h: no obsDummyObserver = 1"
grep -q 'Entry_Notify\[numOfObserver\] = {8, 9};' entry.h || fail "entry.h: Notify selectors are not 8, 9"
grep -q 'Extra_Entry\[\] = {10};' entry.h || fail "entry.h: the extra entry is not selector 10"
grep -q 'openr_host_object_type' TinyStub.cc || fail "TinyStub.cc has no well-known entry"

# refused: a malformed line, with its line number
refuse() { # refuse LINE_NUMBER TEXT
  printf '%s' "$2" >bad.cfg
  if "$stubgen" bad.cfg >out.txt 2>&1; then fail "stubgen2 took: $2"; fi
  grep -q "^bad.cfg:$1: " out.txt || fail "stubgen2 did not name bad.cfg:$1 for: $2 (said: $(cat out.txt))"
}
head='ObjectName : Tiny
NumOfOSubject : 1
NumOfOObserver : 1
'
refuse 4 "${head}Service : \"Tiny.Out.OCommandVectorData.S\", null, Ready
"
refuse 4 "${head}Service : Tiny.Out.OCommandVectorData.S, null, Ready()
"
refuse 4 "${head}Service : \"Tiny.Out.OCommandVectorData.X\", null, null
"
refuse 4 "${head}Service : \"Tiny.Out.S\", null, null
"
refuse 4 "${head}Sevrice : \"Tiny.Out.OCommandVectorData.S\", null, null
"
refuse 4 "${head}Extra : Later
"
refuse 2 "ObjectName : Tiny
NumOfOSubject : 2
NumOfOObserver : 1
Service : \"Tiny.Out.OCommandVectorData.S\", null, null
Service : \"Tiny.In.OSensorFrameVectorData.O\", null, null
"

# mkbin: the .ocf is checked, the .bin linked
cat >tiny.cc <<'CC'
#include <stdio.h>
extern "C" int tiny_probe() { FILE* f = fopen("/MS/OPEN-R/MW/CONF/NONE.CFG", "r"); return f ? 1 : 0; }
CC
"$sdk/bin/mipsel-linux-g++" -c tiny.cc -o tiny.o || fail "mipsel-linux-g++"
echo "object tiny 3072 16384 128 cache tlb user  # as Sony's samples" >tiny.ocf
"$mkbin" -p "$sdk" -o tiny.bin tiny.o tiny.ocf -L"$sdk/OPEN_R/lib" -lObjectComm -lOPENR -lInternet -lantMCOOP ||
  fail "mkbin refused a good .ocf"
"$sdk/bin/mipsel-linux-strip" tiny.bin || fail "mipsel-linux-strip"
nm -D tiny.bin >syms.txt || fail "nm -D"
for s in openr_host_abi openr_host_ocf tiny_probe; do grep -q " $s\$" syms.txt || fail "tiny.bin lost $s"; done
grep -q "U __wrap_fopen" syms.txt || fail "tiny.bin's fopen is not wrapped"
bad_ocf() { # bad_ocf LINE_NUMBER TEXT
  printf '%s' "$2" >bad.ocf
  if "$mkbin" -p "$sdk" -o bad.bin tiny.o bad.ocf -L"$sdk/OPEN_R/lib" -lOPENR >out.txt 2>&1; then
    fail "mkbin took .ocf: $2"
  fi
  grep -q "^bad.ocf:$1: " out.txt || fail "mkbin did not name bad.ocf:$1 for: $2 (said: $(cat out.txt))"
}
bad_ocf 1 "object tiny 3072 16384 128 cache tlb
"
bad_ocf 2 "# comment
object tiny 3072 16384 128 cached tlb user
"
bad_ocf 1 "object tiny 3072 -5 128 cache tlb user
"
bad_ocf 1 "obj tiny 3072 16384 128 cache tlb user
"
bad_ocf 2 "object tiny 3072 16384 128 cache tlb user
object two 3072 16384 128 cache tlb user
"
bad_ocf 1 "object tiny 3072 16384 128 cache tlb root
"

"$gzcp" tiny.bin TINY.BIN || fail "gzcp"
gzip -dc TINY.BIN | cmp - tiny.bin || fail "gzcp's copy does not unzip to the file"
echo "ok: stubgen2, mkbin, gzcp, mipsel-linux-g++, mipsel-linux-strip"
