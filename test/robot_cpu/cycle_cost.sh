#!/bin/sh
# cycle_cost.sh CYCLE_COST [CYCLES [smoke]]: instructions the body object's own work takes per 32 ms
# sensor update and per 8 ms frame on the dog's CPU, counted by qemu-mipsel executing
# cycle_cost one instruction per translation block and logging each (-singlestep -d exec):
# the count for CYCLES updates less the count for none, over CYCLES. Then the share of the
# ERS-7's 576 MHz R7000, at one instruction a cycle (its best case: a cache miss or a
# multiply costs more, so the share is a floor).
# With `smoke`, only the 8 ms frame and the update without and with a 15 fps camera.
set -u
program=$1 cycles=${2:-60} smoke=${3:-}
qemu=${QEMU_MIPSEL:-qemu-mipsel}
said=$(mktemp) && trap 'rm -f "$said"' EXIT
count() { # count CYCLES FPS SCALE [frames]: instructions executed; what the program said in $said
  "$qemu" -L /usr/mipsel-linux-gnu -singlestep -d exec,nochain "$program" "$@" 2>&1 >"$said" | grep -c '^Trace'
}
report() { # report LABEL FPS SCALE [frames]
  base=$(count 0 "$2" "$3" ${4:-}) && total=$(count "$cycles" "$2" "$3" ${4:-}) ||
    { echo "FAIL: $program under $qemu"; exit 1; }
  per_update=$(((total - base) / cycles))
  [ "$per_update" -gt 0 ] || { echo "FAIL: no instructions counted ($total - $base)"; exit 1; }
  # 32 ms of the 576 MHz CPU is 18,432,000 cycles; 8 ms is 4,608,000.
  period=$([ -n "${4:-}" ] && echo 4608000 || echo 18432000)
  share=$(awk -v n="$per_update" -v p="$period" 'BEGIN { printf "%.2f", 100 * n / p }')
  images=$(sed -n 's/.* images \([0-9]*\).*/\1/p' "$said")
  sent=$([ -n "$images" ] && [ "$2" -gt 0 ] &&
    awk -v i="$images" -v n="$cycles" 'BEGIN { printf ", %.1f images/s sent", i / (n * 0.032) }')
  echo "per $1: $per_update instructions ($share % of the CPU at 576 MHz$sent)"
}
report "8 ms frame, walking" 0 1 frames
report "32 ms update, camera off" 0 2
report "32 ms update, camera 15 fps" 15 2
[ "$smoke" = smoke ] && exit 0
report "32 ms update, camera 30 fps full size" 30 1
