#!/usr/bin/env bash
# klopfdog protocol on the real binary: a good run, and bad input refused with
# exit code 2 and a message that names the file, line and key.
set -u
klopfdog=$1 configs=$2 data=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check NAME EXPECTED_CODE PATTERN -- command...
  local name=$1 code=$2 pattern=$3
  shift 4
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [[ $got -ne $code ]] || ! grep -qE -- "$pattern" "$work/out" "$work/err"; then
    echo "FAIL $name: exit $got (wanted $code), output lacks /$pattern/"
    sed 's/^/  | /' "$work/out" "$work/err" | head -20
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
check good 0 '^step,m:forward,m:sit,m:backward,w:forward:head' -- \
  "$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/pairing.csv"
check conditioned 0 ',forward$' -- "$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/pairing.csv"
check bad-config 2 'bad-key.yaml:4: key .treshold.: unknown key' -- \
  "$klopfdog" protocol --config "$data/bad-key.yaml" "$data/pairing.csv"
check missing-config 2 'cannot open' -- "$klopfdog" protocol --config "$work/none.yaml" "$data/pairing.csv"
check unknown-column 2 'unknown-column.csv:1: unknown column .nose.' -- \
  "$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/unknown-column.csv"
check not-a-number 2 'not-a-number.csv:3: column .ball.: .lots. is not a number' -- \
  "$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/not-a-number.csv"
check ragged 2 'ragged.csv:3: ragged row' -- \
  "$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/ragged.csv"
check usage 2 'usage: klopfdog protocol' -- "$klopfdog" protocol
check unknown-command 2 "unknown command 'fetch'" -- "$klopfdog" fetch
# The three back buttons trained in turns, each with its own US (five rounds; the button two steps before
# the US, both held ten steps), then each button alone: under both models each selects its own action
# while held and nothing else (docs/learning.md, changes 5 and 6, for the paper model).
awk 'BEGIN {
  print "step,back_front,back_middle,back_rear,ball,chin,chest"
  for (r = 0; r < 5; r++) for (k = 1; k <= 3; k++) {
    for (t = 0; t < 12; t++) row(t < 10, k, t >= 2)
    for (t = 0; t < 20; t++) row(0, k, 0)
  }
  for (k = 1; k <= 3; k++) { for (t = 0; t < 10; t++) row(1, k, 0); for (t = 0; t < 20; t++) row(0, k, 0) }
}
function row(button, k, us) {
  printf "%d,%d,%d,%d,%d,%d,%d\n", s++, button && k == 1, button && k == 2, button && k == 3, us && k == 1, us && k == 2, us && k == 3
}' >"$work/three-buttons.csv"
for model_config in natural-training.yaml natural-training-paper.yaml; do
  "$klopfdog" protocol --config "$configs/$model_config" "$work/three-buttons.csv" >"$work/three.trace"
  # The probes start at step 480, 30 steps each (10 held, 20 released): "probe,action" and its count.
  seen=$(awk -F, 'NR > 1 && $1 >= 480 { n[int(($1 - 480) / 30) "," $NF]++ } END { for (k in n) print k "=" n[k] }' \
    "$work/three.trace" | sort | tr '\n' ' ')
  if [[ $seen != "0,=20 0,forward=10 1,=20 1,sit=10 2,=20 2,backward=10 " ]]; then
    echo "FAIL three-buttons ($model_config): each button alone does not select its own action only: $seen"
    failures=$((failures + 1))
  fi
done
# Traces print numbers exactly, so two runs agree bit for bit.
"$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/pairing.csv" >"$work/a"
"$klopfdog" protocol --config "$configs/natural-training.yaml" "$data/pairing.csv" >"$work/b"
if ! cmp -s "$work/a" "$work/b"; then echo "FAIL traces differ between runs"; failures=$((failures + 1)); fi
[[ $failures -eq 0 ]] && echo "all protocol checks passed" || exit 1
