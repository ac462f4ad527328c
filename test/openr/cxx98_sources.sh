#!/bin/sh
# cxx98_sources.sh CXX HOST_INCLUDE ROBOT_INCLUDE OPENR_DIR STUB_DIR SOURCE...
# Compiles each on-robot source as C++98 (-Wall -Wextra -Wpedantic -Werror), as
# Sony's gcc 3.3 would need, and also for a 32-bit target when the compiler can. The
# host include directories are the SDK's three: include, include/MCOOP, include/R4000.
set -e
cxx=$1 host=$2 robot=$3 openr=$4 stub=$5
shift 5
flags="-std=c++98 -Wall -Wextra -Wpedantic -Werror -Wno-long-long -I$host -I$host/MCOOP -I$host/R4000 -I$robot -I$openr -I$stub"
# Headers the sources share with other parts (the wire protocol), when given.
[ -n "$KLOPFDOG_CXX98_EXTRA_INCLUDE" ] && flags="$flags -I$KLOPFDOG_CXX98_EXTRA_INCLUDE"
m32=""
if echo 'int main(){return 0;}' | "$cxx" -m32 -x c++ -fsyntax-only - 2>/dev/null && \
   echo '#include <stdint.h>' | "$cxx" -m32 -x c++ -fsyntax-only - 2>/dev/null; then m32=yes; fi
for source in "$@"; do
  "$cxx" $flags -fsyntax-only "$source"
  if [ -n "$m32" ]; then "$cxx" -m32 $flags -fsyntax-only "$source"; fi
  echo "ok: $source${m32:+ (also -m32)}"
done
[ -n "$m32" ] || echo "note: no 32-bit support in this compiler; ILP32 checked by review only"
