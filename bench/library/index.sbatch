#!/bin/bash
# index.sbatch: one shard of a dancecut library per array task (docs/library.md).
#   mkdir -p shards && sbatch --array=0-15 index.sbatch /data/takes [more index options]
# then merge (afterany: shards with failed takes still merge):
#   sbatch --dependency=afterany:JOBID --wrap 'dancecut index --merge shards/shard-*.sqlite --db all.sqlite'
# DANCECUT (default: dancecut on PATH) and SHARDS (default: shards) may be set in the environment.
#SBATCH --job-name=dancecut-index
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=shards/index-%a.log
set -euo pipefail
N=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=0-N index.sbatch PATH...}
I=${SLURM_ARRAY_TASK_ID}
DANCECUT=${DANCECUT:-dancecut}
SHARDS=${SHARDS:-shards}
mkdir -p "$SHARDS"
# Exit status 1 = some takes failed (they are recorded in the shard); only 2 stops the pipeline.
"$DANCECUT" index "$@" --db "$SHARDS/shard-$I.sqlite" --shard "$I/$N" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet \
  || [ $? -eq 1 ]
