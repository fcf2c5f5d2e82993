#!/bin/bash
# One shard of a semloc stress suite per Slurm array task (docs/stress.md, "Scale-out").
# Usage: sbatch --array=1-N stress_array.sbatch SUITE OUT [SEMLOC]
# Task I runs `semloc stress SUITE --shard I/N --out OUT/shardI`; `submit` below queues the
# array and a merge that waits for it.
#SBATCH --job-name=semloc-stress
#SBATCH --cpus-per-task=1
#SBATCH --output=semloc-stress-%A_%a.log
set -euo pipefail
suite=$1 out=$2 semloc=${3:-semloc}
count=${SLURM_ARRAY_TASK_COUNT:?run as an array job: sbatch --array=1-N}
index=${SLURM_ARRAY_TASK_ID}
exec "$semloc" stress "$suite" --shard "$index/$count" --out "$out/shard$index"
