#!/bin/bash
# A polyaudit fuzz campaign as a Slurm job array: one task per shard. Slurm
# sets SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT; --shard auto reads
# them (an array starting at 1 is shifted by SLURM_ARRAY_TASK_MIN).
#   sbatch slurm-array.sh            # 16 shards
#   sbatch --dependency=afterany:<jobid> --wrap \
#     'polyaudit merge results/shard-*.jsonl --out results/merged.jsonl --summary results/buckets.json'
#SBATCH --job-name=polyaudit-fuzz
#SBATCH --array=0-15
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=results/slurm-%A_%a.out
set -euo pipefail
mkdir -p results
shard="results/shard-${SLURM_ARRAY_TASK_ID}"
# --resume continues after a preempted or requeued task's checkpoint
exec polyaudit fuzz --shard auto --seed "${POLYAUDIT_SEED:-1}" --seconds 3600 --jobs "${SLURM_CPUS_PER_TASK:-2}" \
  --resume --log "$shard.jsonl" --checkpoint "$shard.checkpoint.json" --report "$shard.report.json"
