#!/bin/sh
# m32.sh MODE CXX SOURCE_DIR SCRATCH STUBGEN2
# The robot's 32-bit world, checked with the host's g++ -m32 (Debian's g++-multilib); the
# host SDK's objects are 64-bit, for the emulator, so this is where ILP32 is proven.
#   sources  every on-robot source (robot/openr and its objects' subdirectories, robot/motion,
#            robot/actions, robot/protocol) alone, C++98, with its stub.cfg's stub
#   headers  every stand-in SDK header (robot/openr_host/include) alone, C++98
#   unit     the robot-side unit tests (codec, SHA-256/HMAC, CRC, motion, safety rules) built
#            as a 32-bit program against a 32-bit GoogleTest compiled here from
#            /usr/src/googletest (libgtest-dev), and run
set -u
mode=$1 cxx=$2 src=$3 scratch=$4 stubgen=$5
fail() {
  echo "FAIL: $*"
  exit 1
}
mkdir -p "$scratch" || fail "cannot make $scratch"
cxx98="-m32 -std=c++98 -pedantic -Wall -Werror"
host=$src/robot/openr_host/include
sdk_includes="-I$host -I$host/R4000 -I$host/MCOOP"

# 32-bit support: headers and libraries of the C and C++ runtime for -m32.
printf '#include <stdint.h>\n#include <string>\nint main() { return sizeof(void*) == 4 ? 0 : 1; }\n' >"$scratch/probe.cc"
if ! "$cxx" -m32 "$scratch/probe.cc" -o "$scratch/probe" >"$scratch/probe.log" 2>&1; then
  echo "FAIL: $cxx cannot build 32-bit programs (install g++-multilib, as tools/install-deps.sh does):"
  sed 's/^/  /' "$scratch/probe.log" | head -5
  exit 1
fi
"$scratch/probe" || fail "a -m32 program does not have 4-byte pointers"

# stub DIR: runs stubgen2 on DIR/stub.cfg into $scratch/stubs/DIR and echoes that directory.
stub() {
  out=$scratch/stubs/$(echo "$1" | sed "s|^$src/||; s|/|_|g")
  mkdir -p "$out" && (cd "$out" && "$stubgen" "$1/stub.cfg" >/dev/null) || return 1
  echo "$out"
}

case $mode in
  sources)
    count=0
    for dir in $(find "$src/robot/openr" -name stub.cfg -exec dirname {} \; | sort); do
      stubs=$(stub "$dir") || fail "stubgen2 $dir/stub.cfg"
      for f in "$dir"/*.cc "$dir"/*.cpp "$stubs"/*Stub.cc; do
        [ -f "$f" ] || continue
        "$cxx" $cxx98 -fsyntax-only -I"$stubs" -I"$dir" -I"$src/robot/openr" -I"$src/robot/include" \
          -I"$src/robot/protocol" $sdk_includes "$f" || fail "$f (-m32 -std=c++98)"
        echo "ok: ${f#$src/}"
        count=$((count + 1))
      done
    done
    for f in "$src"/robot/motion/*.cpp "$src"/robot/actions/*.cpp "$src"/robot/protocol/*.cpp; do
      "$cxx" $cxx98 -fsyntax-only -I"$src/robot/include" -I"$src/robot/openr" -I"$src/robot/protocol" "$f" ||
        fail "$f (-m32 -std=c++98)"
      echo "ok: ${f#$src/}"
      count=$((count + 1))
    done
    echo "ok: $count on-robot sources compile alone with g++ $cxx98"
    ;;
  headers)
    stubs=$(stub "$src/robot/openr") || fail "stubgen2 robot/openr/stub.cfg"  # entry.h, for core_macro.h
    count=0
    headers=$( (cd "$host" && find . -name '*.h' | sed 's|^\./||'; echo openr_host/object_type.hpp) | sort)
    [ -n "$headers" ] || fail "no headers under $host"
    for h in $headers; do
      printf '#include <%s>\n' "$h" | "$cxx" $cxx98 -fsyntax-only $sdk_includes -I"$stubs" -x c++ - ||
        fail "$h alone (-m32 -std=c++98)"
      count=$((count + 1))
    done
    echo "ok: $count stand-in headers compile alone with g++ $cxx98"
    ;;
  unit)
    gtest=/usr/src/googletest/googletest
    [ -f "$gtest/src/gtest-all.cc" ] || fail "no GoogleTest sources in $gtest (install libgtest-dev)"
    lib=$scratch/gtest32
    mkdir -p "$lib"
    if [ ! -f "$lib/libgtest32.a" ] || [ "$gtest/src/gtest-all.cc" -nt "$lib/libgtest32.a" ]; then
      # -O0: the framework is not what is tested, and it is the one large source here.
      echo "building a 32-bit GoogleTest from $gtest"
      for f in gtest-all gtest_main; do
        "$cxx" -m32 -std=c++17 -O0 -pthread -I"$gtest" -I"$gtest/include" -c "$gtest/src/$f.cc" -o "$lib/$f.o" ||
          fail "compiling $gtest/src/$f.cc for -m32"
      done
      rm -f "$lib/libgtest32.a"
      ar rcs "$lib/libgtest32.a" "$lib/gtest-all.o" "$lib/gtest_main.o" || fail "ar"
    fi
    # Each test begins with gtest.h, and parsing it is most of the test's compile: it is
    # precompiled once beside the library, with the tests' own flags (a stamp holds them; GCC
    # takes a .gch only when they match and otherwise reads the header itself).
    test_flags="-m32 -std=c++20 -O1 -Wall -Wextra -Wpedantic -Werror -pthread -DKLOPFDOG_ROBOT_SIDE_ONLY"
    pch=$lib/pch/gtest
    if [ ! -f "$pch/gtest.h.gch" ] || [ "$gtest/include/gtest/gtest.h" -nt "$pch/gtest.h.gch" ] ||
       [ "$(cat "$pch/flags" 2>/dev/null)" != "$test_flags" ]; then
      echo "precompiling gtest.h for the 32-bit tests"
      mkdir -p "$pch" && rm -f "$pch/gtest.h.gch" "$pch/flags"
      printf '#include "%s"\n' "$gtest/include/gtest/gtest.h" >"$pch/gtest.h"
      "$cxx" $test_flags -I"$gtest/include" -x c++-header "$pch/gtest.h" -o "$pch/gtest.h.gch" ||
        fail "precompiling gtest.h for -m32"
      echo "$test_flags" >"$pch/flags"
    fi
    objects=$scratch/unit
    rm -rf "$objects" && mkdir -p "$objects"
    robot_sources="$src/robot/protocol/wire.cpp $src/robot/protocol/sha256.cpp $src/robot/protocol/crc32.cpp
      $src/robot/protocol/nonce.cpp $src/robot/openr/link_config.cpp $src/robot/openr/link.cpp
      $src/robot/openr/safety.cpp $src/robot/motion/motion.cpp $src/robot/actions/actions.cpp"
    # test/robot_cpu's bit-exact digests are left out: -m32 computes in the x87's 80-bit
    # registers, which no dog has (the MIPS build under qemu holds the robot to them).
    tests="$src/test/ers7/test_crypto.cpp $src/test/ers7/test_protocol.cpp $src/test/sim/test_motion.cpp
      $src/test/m32/test_safety_rules.cpp $src/test/robot_cpu/test_wire_bytes.cpp $src/test/robot_cpu/test_camera_copy.cpp"
    includes="-I$src/robot/include -I$src/robot/openr -I$src/robot/protocol"
    n=0
    for f in $robot_sources; do
      n=$((n + 1))
      "$cxx" $cxx98 -Wno-long-long -O1 $includes -c "$f" -o "$objects/robot$n.o" || fail "$f (-m32 -std=c++98)"
    done
    for f in $tests; do
      n=$((n + 1))
      # KLOPFDOG_ROBOT_SIDE_ONLY leaves out what needs the PC's side (OpenSSL, the PC session).
      "$cxx" $test_flags -I"$lib/pch" -I"$gtest/include" $includes -c "$f" -o "$objects/test$n.o" || fail "$f (-m32)"
    done
    "$cxx" -m32 -pthread "$objects"/*.o "$lib/libgtest32.a" -o "$objects/robot_unit_tests_m32" || fail "linking -m32"
    class=$(od -An -tx1 -j4 -N1 "$objects/robot_unit_tests_m32" | tr -d ' ')
    [ "$class" = 01 ] || fail "robot_unit_tests_m32 is not a 32-bit ELF (class $class)"
    "$objects/robot_unit_tests_m32" || fail "the robot-side unit tests fail as a 32-bit program"
    echo "ok: the robot-side unit tests pass as a 32-bit ELF program"
    ;;
  *) fail "unknown mode $mode (sources, headers, unit)" ;;
esac
