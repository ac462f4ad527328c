#!/bin/sh
# klopfdog experiment and merge end to end, with a few fast subjects (think time cut
# to 2 s: this checks the files, not the calibration). Usage: experiment.sh KLOPFDOG PYTHON CHECK_REPORT.py
set -eu
klopfdog=$1 python=$2 check=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fast="--param think_mean_s=2 --param think_sd_s=1"

"$klopfdog" experiment --subjects 2 --seed 3 $fast --out "$work/single" >/dev/null
for f in trials.csv report.md report.html fig8.png fig8_km.png table2.png figures.json; do
  test -s "$work/single/$f" || { echo "experiment wrote no $f"; exit 1; }
done
"$python" "$check" "$work/single"
# report.html stands alone: every image inline, no file it needs beside it.
if grep -o 'src="[^"]*"' "$work/single/report.html" | grep -v 'src="data:image/png;base64,'; then
  echo "report.html refers to a file"; exit 1
fi
test "$(grep -c 'src="data:image/png;base64,' "$work/single/report.html")" -ge 3 || { echo "report.html lacks its plots"; exit 1; }

# The same seed, one worker instead of two: the same trials and report. Its trials are
# also recorded as LCM logs, and a training's log replays identically through the brain.
"$klopfdog" experiment --subjects 2 --seed 3 $fast --jobs 1 --out "$work/again" --lcm-logs "$work/logs" >/dev/null
test "$(ls "$work/logs" | wc -l)" -eq 16 || { echo "expected 16 LCM logs"; ls "$work/logs"; exit 1; }
config_dir=$(dirname "$check")/../../config
"$klopfdog" brain --config "$config_dir/natural-training.yaml" --replay "$work/logs/subject0-training-1-natural-task.lcmlog" \
  --check >/dev/null || { echo "a training's LCM log does not replay identically through klopfdog brain"; exit 1; }
cmp "$work/single/trials.csv" "$work/again/trials.csv" || { echo "same seed, different trials"; exit 1; }
cmp "$work/single/report.md" "$work/again/report.md" || { echo "same seed, different report"; exit 1; }
cmp "$work/single/figures.json" "$work/again/figures.json" || { echo "same seed, different figures.json"; exit 1; }
cmp "$work/single/report.html" "$work/again/report.html" || { echo "same seed, different report.html"; exit 1; }

# Shards merged give what the single run gave.
"$klopfdog" experiment --subjects 2 --seed 3 $fast --shard 1/2 --out "$work/shard1" >/dev/null
"$klopfdog" experiment --subjects 2 --seed 3 $fast --shard 2/2 --out "$work/shard2" >/dev/null
"$klopfdog" merge --out "$work/merged" "$work/shard2/trials.csv" "$work/shard1/trials.csv" >/dev/null
cmp "$work/single/trials.csv" "$work/merged/trials.csv" || { echo "merged shards differ from the single run"; exit 1; }
cmp "$work/single/report.md" "$work/merged/report.md" || { echo "merged report differs from the single run"; exit 1; }
cmp "$work/single/figures.json" "$work/merged/figures.json" || { echo "merged figures differ"; exit 1; }
cmp "$work/single/report.html" "$work/merged/report.html" || { echo "merged report.html differs"; exit 1; }

# A shard given twice is refused.
if "$klopfdog" merge --out "$work/bad" "$work/shard1/trials.csv" "$work/shard1/trials.csv" 2>/dev/null; then
  echo "merge accepted a subject twice"; exit 1
fi
echo "study.experiment: ok"
