#!/usr/bin/env bash
# One shard of a sliderlab sweep per task of a Slurm job array:
#
#   sbatch --array=0-3 scripts/slurm/sweep.sbatch OUT SCENARIO --grid KEY=V1,V2,... [...]
#
# Task I of N (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT) runs the grid points whose index
# % N == I into OUT/shard_I (sweep.csv, sweep.json), on the cores Slurm gave it;
# `sliderlab merge OUT/shard_0 ... OUT/shard_{N-1} --out OUT/merged` then writes the
# sweep.csv one unsharded sweep would (scripts/slurm/submit_sweep.sh submits both).
# sliderlab is $SLIDERLAB, else the one on PATH (sbatch passes the environment on).
#SBATCH --job-name=sliderlab-sweep
#SBATCH --ntasks=1
set -euo pipefail
if (($# < 2)); then
  echo "usage: sbatch --array=0-(N-1) sweep.sbatch OUT SCENARIO [sweep options]" >&2
  exit 2
fi
out=$1
scenario=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?sweep.sbatch runs as a task of a job array (sbatch --array=0-3)}"
# SLURM_ARRAY_TASK_COUNT is set by Slurm >= 19.05; the bounds give it otherwise
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
exec "${SLIDERLAB:-sliderlab}" sweep "$scenario" "$@" --shard="$shard/$count" \
  -j "${SLURM_CPUS_PER_TASK:-1}" -q --out "$out/shard_$shard"
