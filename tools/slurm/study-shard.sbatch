#!/bin/sh
# One shard of a klopfdog study, as one task of a Slurm job array: task K (its
# SLURM_ARRAY_TASK_ID) of a study in N shards runs `klopfdog experiment --shard K/N`, each subject in a worker process
# of its own, one worker per CPU Slurm gives the task. submit-study.sh submits it with
# the merge (study-merge.sbatch) as a job that runs once every shard has succeeded.
#
# Usage (by hand): sbatch --array=1-N study-shard.sbatch OUT KLOPFDOG SUBJECTS SEED N [EXPERIMENT OPTION...]
#   (--array=3,7 reruns shards 3 and 7 of N: N is an argument, not the array's size)
#   OUT       the study's folder, on a file system every node sees; shard K writes OUT/shard-K/
#   KLOPFDOG  the klopfdog command, as an absolute path every node can run
#
# Resources, from this 2-core machine's figures (docs/cluster.md, "Figures"):
# - a worker is one process that keeps one core busy (its user time is its wall time
#   on an idle core) and never waits on another, so a task runs one worker per CPU
#   (--jobs is SLURM_CPUS_PER_TASK); 2 CPUs a task is the smallest node's share and
#   halves the array's tasks against 1; ask for more with sbatch --cpus-per-task=N;
# - one worker's peak resident memory is 66 MiB (/usr/bin/time -v, one subject, and
#   the same for two), and the parent holds only the shard's rows (about 250 bytes a
#   trial, 8 trials a subject: 2 MiB for 1000 subjects): 160 MiB a CPU is a worker's
#   peak with room for the parent, and grows with --cpus-per-task as the workers do.
#SBATCH --job-name=klopfdog-shard
#SBATCH --cpus-per-task=2
#SBATCH --mem-per-cpu=160M
#SBATCH --ntasks=1
set -eu
usage="usage: sbatch --array=1-N study-shard.sbatch OUT KLOPFDOG SUBJECTS SEED N [EXPERIMENT OPTION...]"
[ $# -ge 5 ] || { echo "$usage" >&2; exit 2; }
out=$1 klopfdog=$2 subjects=$3 seed=$4 shards=$5
shift 5
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || { echo "study-shard.sbatch: not an array task; $usage" >&2; exit 2; }
k=$SLURM_ARRAY_TASK_ID
if [ "$k" -lt 1 ] || [ "$k" -gt "$shards" ]; then
  echo "study-shard.sbatch: array task $k is no shard of 1-$shards" >&2
  exit 2
fi
exec "$klopfdog" experiment --subjects "$subjects" --seed "$seed" --shard "$k/$shards" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k" "$@"
