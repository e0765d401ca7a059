#!/usr/bin/env bash
# bench/library/slurm_test.sh: the Slurm job array of docs/library.md run for real on a one-node
# cluster (bench/library/slurm_up.sh brings it up as root): a synthetic library of TAKES takes
# indexed as 4 shards by bench/library/index.sbatch, merged by a dependent job, and compared row by
# row with a one-process `dancecut index` of the same folder. Exit 0 when the rows are identical.
# usage: bench/library/slurm_test.sh [BUILD]   (TAKES [12], SHARDS_N [4])
# Not in CI: it needs root and daemons; about a minute on this 2-core machine.
set -euo pipefail
export LC_ALL=C
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=$(cd "${1:-$repo/build}" && pwd)
TAKES=${TAKES:-12}
SHARDS_N=${SHARDS_N:-4}
DC="$BUILD/dancecut"
[[ -x "$DC" ]] || { echo "slurm_test.sh: no dancecut in $BUILD (build it first)" >&2; exit 2; }
command -v sbatch > /dev/null || { echo "slurm_test.sh: no sbatch: run bench/library/slurm_up.sh as root first" >&2; exit 2; }
sinfo -h -o %t | grep -qE 'idle|mix|alloc' || { echo "slurm_test.sh: no Slurm node up: run bench/library/slurm_up.sh" >&2; exit 2; }

# Slurm's jobs read and write here, so not a private /tmp of this shell.
WORK=$(mktemp -d /var/tmp/dancecut-slurm.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
mkdir -p takes shards
echo "path,bpm,start" > takes/takes.csv
for s in $(seq 1 "$TAKES"); do
  bpm=$((96 + 4 * s))
  "$DC" synth -q -o "takes/t$s.bvh" --phrases 3 --bpm $bpm --fps 60 --start 1.0 --seed "$s" --jitter 1
  echo "t$s.bvh,$bpm,1.0" >> takes/takes.csv
done
printf 'HIERARCHY\nbroken\n' > takes/broken.bvh  # a failed take must be recorded in its shard and merged too

t0=$(date +%s.%N)
last=$((SHARDS_N - 1))
jid=$(DANCECUT="$DC" SHARDS="$WORK/shards" sbatch --parsable --array=0-$last --output="$WORK/shards/index-%a.log" \
  --cpus-per-task=1 --mem=1G "$here/index.sbatch" "$WORK/takes" --manifest "$WORK/takes/takes.csv")
mid=$(sbatch --parsable --dependency=afterok:$jid --output="$WORK/shards/merge.log" \
  --wrap "\"$DC\" index --merge $WORK/shards/shard-*.sqlite --db $WORK/all.sqlite")
echo "submitted array $jid ($SHARDS_N tasks) and merge $mid"
# Wait for the merge job to leave the queue (at most 10 minutes).
for _ in $(seq 1 600); do
  squeue -h -j "$jid,$mid" 2>/dev/null | grep -q . || break
  sleep 1
done
t1=$(date +%s.%N)
state=$(sacct -n -j "$mid" -o State 2>/dev/null | head -1 | tr -d ' ' || true)
for f in shards/*.log; do echo "--- $f"; cat "$f"; done
[[ -s all.sqlite ]] || { echo "slurm_test.sh: FAIL: the merge wrote no all.sqlite (merge job $mid ${state:-unknown})" >&2; exit 1; }

"$DC" index "$WORK/takes" --db one.sqlite --manifest "$WORK/takes/takes.csv" --jobs 2 -q 2>/dev/null || [ $? -eq 1 ]
dump() {
  sqlite3 "$1" "SELECT id, path, content_hash, frames, bpm, status, error, parameters_hash FROM takes ORDER BY id;
    SELECT id, take_id, position, start_count, end_count, cues, score FROM segments ORDER BY id;
    SELECT segment_id, counts, symmetric_share, left_feet, right_feet, travel, hex(pose), hex(first_velocity) FROM descriptors ORDER BY segment_id;"
}
ntakes=$(sqlite3 all.sqlite "SELECT COUNT(*) FROM takes")
nsegs=$(sqlite3 all.sqlite "SELECT COUNT(*) FROM segments")
nshards=$(ls shards/shard-*.sqlite | wc -l)
integrity=$(sqlite3 all.sqlite "PRAGMA integrity_check")
printf 'array + merge: %.1f s wall; %d shard files; merged: %d takes, %d segments; integrity %s\n' \
  "$(echo "$t1 - $t0" | bc -l)" "$nshards" "$ntakes" "$nsegs" "$integrity"
if [[ "$nshards" -eq "$SHARDS_N" && "$ntakes" -eq $((TAKES + 1)) && "$integrity" == ok && "$(dump all.sqlite)" == "$(dump one.sqlite)" ]]; then
  echo "PASS: $SHARDS_N Slurm shards merged hold the rows of a one-process index"
else
  echo "FAIL: merged rows differ from the one-process index" >&2
  diff <(dump all.sqlite) <(dump one.sqlite) | head -20 >&2 || true
  exit 1
fi
