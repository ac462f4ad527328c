#!/bin/sh
# The merge of a klopfdog study's shards (study-shard.sbatch), submitted by
# submit-study.sh to run once every array task has succeeded (afterok): it names
# every shard's CSV, so `klopfdog merge` refuses the study if one is missing, and
# writes OUT/study/ (trials.csv, plots, report.md, report.html) as a single run would.
#
# Usage (by hand): sbatch --dependency=afterok:ARRAY_JOB study-merge.sbatch OUT KLOPFDOG SHARDS [MERGE OPTION...]
#
# Resources, from this 2-core machine's figures (docs/cluster.md, "Figures"): the merge
# is one process, then one Python process for the statistics and plots, whose peak
# resident memory grows with the study: 84 MiB for 2 subjects, 245 MiB for 1000,
# 1.75 GiB for 10 000 (/usr/bin/time -v). 2 GiB covers 10 000 subjects; submit-study.sh
# asks for 128 MiB + 0.2 MiB a subject instead (20 GiB for 100 000).
#SBATCH --job-name=klopfdog-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --ntasks=1
set -eu
if [ $# -lt 3 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB study-merge.sbatch OUT KLOPFDOG SHARDS [MERGE OPTION...]" >&2
  exit 2
fi
out=$1 klopfdog=$2 shards=$3
shift 3
set --  "$@" --out "$out/study"
k=1
while [ "$k" -le "$shards" ]; do
  set -- "$@" "$out/shard-$k/trials.csv"
  k=$((k + 1))
done
exec "$klopfdog" merge "$@"
