#!/bin/sh
# klopfdog experiment --sweep: two values of a subject parameter on two fast subjects
# (training only, think time cut to 1 s: this checks the files, not the effect). Each
# point is a study of its own; shards merged point by point give the single run's files.
# Usage: sweep.sh KLOPFDOG
set -eu
klopfdog=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fast="--subjects 2 --seed 5 --phases training --param think_sd_s=0.5"

"$klopfdog" experiment $fast --sweep think_mean_s=1,1.5 --out "$work/single" >/dev/null
for point in think_mean_s=1 think_mean_s=1.5; do
  for f in trials.csv report.md report.html figures.json; do
    test -s "$work/single/$point/$f" || { echo "sweep wrote no $point/$f"; exit 1; }
  done
  grep -q "think_mean_s=${point#think_mean_s=};" "$work/single/$point/trials.csv" ||
    { echo "$point: the subjects did not run with the swept value"; exit 1; }
done
test -s "$work/single/sweep.png" || { echo "sweep wrote no sweep.png"; exit 1; }
grep -q "^| 1 |" "$work/single/sweep.md" && grep -q "^| 1.5 |" "$work/single/sweep.md" ||
  { echo "sweep.md lacks a row per value"; cat "$work/single/sweep.md"; exit 1; }
if cmp -s "$work/single/think_mean_s=1/trials.csv" "$work/single/think_mean_s=1.5/trials.csv"; then
  echo "both values gave the same trials"; exit 1
fi

"$klopfdog" experiment $fast --sweep think_mean_s=1,1.5 --shard 1/2 --out "$work/shard1" >/dev/null
"$klopfdog" experiment $fast --sweep think_mean_s=1,1.5 --shard 2/2 --out "$work/shard2" >/dev/null
"$klopfdog" merge --sweep think_mean_s=1,1.5 --out "$work/merged" "$work/shard2" "$work/shard1" >/dev/null
for f in think_mean_s=1/report.md think_mean_s=1.5/figures.json think_mean_s=1.5/report.html sweep.md; do
  cmp "$work/single/$f" "$work/merged/$f" || { echo "merged sweep: $f differs from the single run"; exit 1; }
done
if "$klopfdog" experiment $fast --sweep no_such_parameter=1,2 --out "$work/bad" 2>/dev/null; then
  echo "a sweep of an unknown parameter ran"; exit 1
fi
echo "study.sweep: ok"
