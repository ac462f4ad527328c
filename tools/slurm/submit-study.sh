#!/bin/sh
# Submits a klopfdog study to Slurm: an array of shards (study-shard.sbatch), then
# their merge (study-merge.sbatch) as a job that waits for every shard to succeed.
# Prints both job ids; the merge's id alone on the last line.
set -eu
usage() {
  cat >&2 <<'USAGE'
usage: submit-study.sh --subjects N --shards K --out DIR [--seed S] [--klopfdog PATH]
                       [--power] [--sbatch OPTION]... [-- EXPERIMENT OPTION...]
  Runs `klopfdog experiment --subjects N --seed S` as K array tasks (shard k/K each),
  then `klopfdog merge` into DIR/study/. DIR must be on a file system every node sees.
  --klopfdog   the klopfdog command (default: the one on PATH)
  --power      passed to the merge (a power analysis in the report)
  --sbatch     an option for both jobs' sbatch (e.g. --sbatch --partition=long);
               it overrides the scripts' #SBATCH lines (--sbatch --cpus-per-task=4)
  Options after -- go to klopfdog experiment (e.g. --param think_mean_s=2).
USAGE
  exit 2
}
here=$(cd "$(dirname "$0")" && pwd)
subjects='' shards='' out='' seed=1 klopfdog='' power='' sbatch_options=''
while [ $# -gt 0 ]; do
  case $1 in
    --subjects) subjects=${2:?}; shift 2 ;;
    --shards) shards=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --klopfdog) klopfdog=${2:?}; shift 2 ;;
    --power) power=--power; shift ;;
    --sbatch) sbatch_options="$sbatch_options ${2:?}"; shift 2 ;;
    --) shift; break ;;
    *) echo "submit-study.sh: unknown option $1" >&2; usage ;;
  esac
done
[ -n "$subjects" ] && [ -n "$shards" ] && [ -n "$out" ] || usage
case $shards in ''|*[!0-9]*|0) echo "submit-study.sh: --shards must be a positive number" >&2; exit 2 ;; esac
case $subjects in ''|*[!0-9]*|0) echo "submit-study.sh: --subjects must be a positive number" >&2; exit 2 ;; esac
if [ "$shards" -gt "$subjects" ]; then
  echo "submit-study.sh: $shards shards for $subjects subjects would leave a shard empty" >&2
  exit 2
fi
# The jobs run elsewhere and later: every path they get is absolute.
[ -n "$klopfdog" ] || klopfdog=$(command -v klopfdog) || { echo "submit-study.sh: no klopfdog on PATH; give --klopfdog" >&2; exit 2; }
klopfdog=$(cd "$(dirname "$klopfdog")" && pwd)/$(basename "$klopfdog")
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)

# $sbatch_options is split into words on purpose: each is one sbatch option.
# shellcheck disable=SC2086
array=$(sbatch --parsable $sbatch_options --array="1-$shards" --output="$out/logs/shard-%a.out" \
  "$here/study-shard.sbatch" "$out" "$klopfdog" "$subjects" "$seed" "$shards" "$@")
array=${array%%;*}
# The merge's Python holds every row: 0.17 MiB a subject measured (docs/cluster.md), 0.2 asked.
merge_memory=$((128 + subjects / 5))M
# shellcheck disable=SC2086
merge=$(sbatch --parsable --mem="$merge_memory" $sbatch_options --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.out" "$here/study-merge.sbatch" "$out" "$klopfdog" "$shards" $power)
merge=${merge%%;*}
echo "submit-study.sh: shards: job array $array (1-$shards); merge: job $merge into $out/study" >&2
echo "$merge"
