#!/bin/sh
# klopfdog merge refuses shards that are not one whole study, with a message saying
# which and exit 2: a shard missing, a shard twice, shards of another count, another
# seed, another klopfdog version, other parameters. Each shard's rows say which shard
# of how many they are; merged, they are the whole study's (1/1), as a single run's.
# Usage: merge_refusals.sh KLOPFDOG
set -eu
klopfdog=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fast="--param think_mean_s=2 --param think_sd_s=1"
# shellcheck disable=SC2086
"$klopfdog" experiment --subjects 2 --seed 3 $fast --phases finding --shard 1/2 --out "$work/a" >/dev/null &
first=$!
# shellcheck disable=SC2086
"$klopfdog" experiment --subjects 2 --seed 3 $fast --phases finding --shard 2/2 --out "$work/b" >/dev/null
wait "$first"
a=$work/a/trials.csv b=$work/b/trials.csv

column() { awk -F, -v c="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) n = i; next } { print $n }' "$2" | sort -u; }
test "$(column shard "$a")" = 1/2 || { echo "shard 1/2's rows say $(column shard "$a")"; exit 1; }
test "$(column shard "$b")" = 2/2 || { echo "shard 2/2's rows say $(column shard "$b")"; exit 1; }

# A copy of shard 2/2 with one column changed on every row.
changed() {
  awk -F, -v OFS=, -v c="$1" -v v="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) n = i } NR > 1 { $n = v } 1' \
    "$b" >"$work/changed.csv"
  echo "$work/changed.csv"
}

# refused WHY MESSAGE SHARD.csv...: merge must exit 2 and say MESSAGE.
refused() {
  why=$1 message=$2
  shift 2
  status=0
  "$klopfdog" merge --out "$work/merged" "$@" >/dev/null 2>"$work/error" || status=$?
  if [ "$status" -ne 2 ]; then
    echo "merge of $why: exit $status, not 2"; cat "$work/error"; exit 1
  fi
  grep -qF "$message" "$work/error" || { echo "merge of $why said:"; cat "$work/error"; echo "(not '$message')"; exit 1; }
}

refused "a missing shard" "shard 2/2 missing" "$a"
refused "a shard twice" "shard 1/2 given twice" "$a" "$a"
refused "shards of another count" "but $a is one of 2 shards" "$a" "$(changed shard 2/3)"
refused "another seed" "another study's seed" "$a" "$(changed study_seed 4)"
refused "another version" "made by klopfdog 0.0.0-other" "$a" "$(changed version 0.0.0-other)"
refused "other parameters" "other parameters: reaction_s=9" "$a" "$(changed parameters reaction_s=9)"
refused "no shard" "'1-2' is no shard K/N" "$a" "$(changed shard 1-2)"
test ! -e "$work/merged" || { echo "a refused merge wrote $work/merged"; exit 1; }

"$klopfdog" merge --out "$work/merged" "$b" "$a" >/dev/null
test "$(column shard "$work/merged/trials.csv")" = 1/1 || { echo "merged rows are not the whole study's (1/1)"; exit 1; }
echo "study.merge_refusals: ok"
