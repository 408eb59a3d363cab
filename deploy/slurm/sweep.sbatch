#!/usr/bin/env bash
# One mistuning sweep as a Slurm job array: array task I runs task I of the plan in PLAN (a
# directory on a shared file system, made by `indicial sweep plan --tasks N --out PLAN`) and
# writes PLAN/task-I.json. The array must be 0..N-1:
#   sbatch --array=0-$((N - 1)) --export=ALL,PLAN=/shared/plan deploy/slurm/sweep.sbatch
# then, when every task is done:
#   indicial sweep merge --plan /shared/plan --out statistics.json
#SBATCH --job-name=indicial-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --output=indicial-sweep-%A_%a.log
set -euo pipefail
: "${PLAN:?set PLAN to the plan directory}"
# SLURM_ARRAY_TASK_ID selects the task; a requeued task overwrites its output identically.
exec "${INDICIAL:-indicial}" sweep run --plan "$PLAN"
