#!/bin/sh
# Study mode for people: in klopfdog teach --study the experimenter swaps behaviour
# sets and marks trials; klopfdog study-report makes the CSV and report from the log.
# Usage: study_mode.sh KLOPFDOG
set -eu
klopfdog=$1
command -v tmux >/dev/null || { echo "tmux is missing: tools/install-deps.sh installs it"; exit 1; }
work=$(mktemp -d)
session=klopfdog-study-$$
trap 'tmux kill-session -t $session 2>/dev/null || true; rm -rf "$work"' EXIT
tmux new-session -d -s $session -x 130 -y 42 \
  "$klopfdog teach --ascii --study --subject 7 --speed 4 --seconds 40 --log $work/session.lcmlog; echo TEACH-EXIT-\$?; sleep 30"
keys() { for k in "$@"; do tmux send-keys -t $session "$k"; sleep 0.4; done; }
sleep 1
keys F b b          # natural set: find forward's US (the ball); the trial ends when the dog walks
keys U S h h        # unnatural set: find sit's US (the head)
keys T 1 x x 1 E    # train with the unnatural set; the experimenter ends it, done
sleep 0.5
tmux capture-pane -t $session -p > "$work/screen.txt"
keys q
for _ in $(seq 1 40); do
  tmux capture-pane -t $session -p > "$work/end.txt"
  grep -q TEACH-EXIT "$work/end.txt" && break
  sleep 0.5
done
fail() { echo "$1"; echo "--- screen:"; cat "$work/screen.txt"; exit 1; }
grep -q "study: subject 7, set unnatural" "$work/screen.txt" || fail "no study line on the screen"
grep -q "TEACH-EXIT-0" "$work/end.txt" || fail "teach did not end cleanly"
"$klopfdog" study-report --out "$work/report" "$work/session.lcmlog" > /dev/null 2> "$work/report.err" ||
  { cat "$work/report.err"; fail "study-report failed"; }
# Every mark the session wrote is a valid message: none is refused.
if grep -q refused "$work/report.err"; then cat "$work/report.err"; fail "study-report refused marks of a fresh log"; fi
csv="$work/report/trials.csv"
grep -q ",7,0,unnatural,finding_us,1,natural,forward,ball,natural.yaml,0,1," "$csv" || { cat "$csv"; fail "no found forward trial"; }
grep -q ",7,0,unnatural,finding_us,2,unnatural,sit,head,unnatural.yaml,0,1," "$csv" || { cat "$csv"; fail "no found sit trial"; }
grep -q ",7,0,unnatural,training,1,unnatural,task,chest+head+ball,unnatural.yaml," "$csv" || { cat "$csv"; fail "no training trial"; }
grep -q "People (klopfdog teach --study) train" "$work/report/report.md" || fail "the report is not a people's report"
test -s "$work/report/fig8.png" || fail "no Fig. 8 plot"
echo "study.study_mode: ok"
