#!/bin/sh
# Records study-session-v1.lcmlog (README.md): a study session of the simulated dog at the
# body's real rate, every channel, with lcm-logger. Run from the repository's root
# after building build/default; writes OUT (default /tmp/session.lcmlog).
set -eu
OUT=${1:-/tmp/session.lcmlog}
BIN=build/default/bin/klopfdog
# A group and port of its own, so that no test running beside it is recorded.
URL='udpm://239.255.76.99:7861?ttl=0'
rm -f "$OUT"
/usr/bin/lcm-logger --lcm-url="$URL" -f "$OUT" &
logger=$!
sleep 0.5
$BIN brain --study-sets config/study-sets.yaml --lcm-url "$URL" &
brain=$!
sleep 0.5
$BIN body --backend sim --pace wall --seconds 7 --no-camera --lcm-url "$URL" &
body=$!
sleep 0.5
python3 test/bridge/data/trainer.py "$URL" build/default/bridge/lcmtypes/python &
trainer=$!
# The experimenter: a training trial with the natural set, then one with the unnatural.
(sleep 0.3; printf T; sleep 2.2; printf E; sleep 0.3; printf U; sleep 0.3; printf T; sleep 2; printf X;
 sleep 0.3; printf q) | $BIN study-console --subject 7 --lcm-url "$URL"
wait $trainer
wait $body
sleep 0.3
kill -TERM $brain
wait $brain
sleep 0.3
kill -INT $logger
wait $logger || true
ls -l "$OUT"
