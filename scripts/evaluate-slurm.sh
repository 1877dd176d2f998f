#!/usr/bin/env bash
# An example Slurm job array for `asr evaluate` (docs/evaluation.md, "Running past one machine"):
# array task I of N runs shard I/N of the batch. Submit from the repository (after
# `scripts/setup asr`) with array indices 0 to N-1, e.g.
#   sbatch --array=0-15 scripts/evaluate-slurm.sh
# and, once every task is done, merge the shards:
#   build/app/asr evaluate merge out/eval/C2-shift/shard-* --out out/eval/C2-shift/merged
# The batch is set by the variables below (the same for every task); override them on the sbatch
# line, e.g. `sbatch --array=0-7 --export=ALL,EVAL_FAMILY=group scripts/evaluate-slurm.sh`.
#SBATCH --job-name=asr-evaluate
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=slurm-asr-evaluate-%A_%a.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=0-(N-1)}"
: "${SLURM_ARRAY_TASK_COUNT:?run this as a job array: sbatch --array=0-(N-1)}"
scenario=${EVAL_SCENARIO:-scenarios/C2.yaml}
constellation=${EVAL_CONSTELLATION:-3}
family=${EVAL_FAMILY:-shift}
read -r -a magnitudes <<<"${EVAL_MAGNITUDES:-0.5 1 2}"
runs=${EVAL_RUNS:-100}
seed=${EVAL_SEED:-1}
out=${EVAL_OUT:-out/eval/$(basename "$scenario" .yaml)-$family}
exec build/app/asr evaluate "$scenario" --constellation "$constellation" --family "$family" \
  --magnitude "${magnitudes[@]}" --runs "$runs" --seed "$seed" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID"
