#!/usr/bin/env bash
# bench/library/run.sh: the unit library's speed and size (the tables of docs/performance.md).
#   1. index throughput with --jobs 2 against --jobs 1 (same takes, fresh files, side by side);
#   2. index per take against `dancecut segment` of the same takes with the same tempo options;
#   3. database size per hour of motion;
#   4. search over 1,000,000 units in memory (search_bench), and the memory per unit.
# usage: bench/library/run.sh   (BUILD=build folder with dancecut and search_bench [build],
#   TAKES=number of synthetic takes [16], PHRASES per take [16], FPS [120], UNITS [1000000])
set -euo pipefail
export LC_ALL=C
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-$repo/build}
TAKES=${TAKES:-16}
PHRASES=${PHRASES:-16}
FPS=${FPS:-120}
UNITS=${UNITS:-1000000}
DC="$BUILD/dancecut"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

mkdir -p "$WORK/takes"
echo "path,bpm,start" > "$WORK/takes/takes.csv"
for s in $(seq 1 "$TAKES"); do
  bpm=$((100 + 3 * s))
  "$DC" synth -q -o "$WORK/takes/t$s.bvh" --phrases "$PHRASES" --bpm $bpm --fps "$FPS" --start 1.5 --seed "$s" --jitter 1
  echo "t$s.bvh,$bpm,1.5" >> "$WORK/takes/takes.csv"
done
# "WALL CPU" seconds of one command (CPU = user + system of it and its threads: what the
# command costs, whatever else shares the cores; wall time is what --jobs can shorten).
secs() {
  /usr/bin/time -o "$WORK/time.txt" -f "%e %U %S" "$@" > /dev/null 2>&1 || true
  local w u s
  read -r w u s < <(tail -1 "$WORK/time.txt")
  echo "$w $(echo "$u + $s" | bc -l)"
}
wall() { echo "${1% *}"; }
cpu() { echo "${1#* }"; }
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"

echo "## index throughput ($TAKES takes, $PHRASES phrases each at $FPS fps, tempo from the manifest)"
for round in 1 2; do
  rm -f "$WORK"/j*.sqlite*
  r1=$(secs "$DC" index "$WORK/takes" --db "$WORK/j1.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 1 -q)
  r2=$(secs "$DC" index "$WORK/takes" --db "$WORK/j2.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 2 -q)
  t1=$(wall "$r1") t2=$(wall "$r2")
  printf 'round %d: --jobs 1 %.2f s (CPU %.2f s), --jobs 2 %.2f s (CPU %.2f s), speed-up %.2fx (load %s)\n' $round \
    "$t1" "$(cpu "$r1")" "$t2" "$(cpu "$r2")" "$(echo "$t1 / $t2" | bc -l)" "$(cut -d' ' -f1 /proc/loadavg)"
done

echo "## the machine's own scaling: the same takes as two --jobs 1 processes of half the takes each, at once"
for round in 1 2; do
  rm -f "$WORK"/h*.sqlite*
  t0=$(date +%s.%N)
  "$DC" index "$WORK/takes" --db "$WORK/h0.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 1 --shard 0/2 -q &
  "$DC" index "$WORK/takes" --db "$WORK/h1.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 1 --shard 1/2 -q &
  wait
  t1=$(date +%s.%N)
  r1=$(secs "$DC" index "$WORK/takes" --db "$WORK/h2.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 1 -q)
  printf 'round %d: one process %.2f s, two processes at once %.2f s, speed-up %.2fx\n' $round "$(wall "$r1")" \
    "$(echo "$t1 - $t0" | bc -l)" "$(echo "$(wall "$r1") / ($t1 - $t0)" | bc -l)"
done

echo "## per take: index --jobs 1 vs segment (same tempo options), summed over the takes"
for round in 1 2; do
  tseg=0 cseg=0
  for s in $(seq 1 "$TAKES"); do
    bpm=$((100 + 3 * s))
    r=$(secs "$DC" segment "$WORK/takes/t$s.bvh" --bpm $bpm --start 1.5 --format json -o "$WORK/seg.json")
    tseg=$(echo "$tseg + $(wall "$r")" | bc -l)
    cseg=$(echo "$cseg + $(cpu "$r")" | bc -l)
  done
  rm -f "$WORK"/j1.sqlite*
  r=$(secs "$DC" index "$WORK/takes" --db "$WORK/j1.sqlite" --manifest "$WORK/takes/takes.csv" --jobs 1 -q)
  tidx=$(wall "$r") cidx=$(cpu "$r")
  printf 'round %d: segment %.2f s (CPU %.2f s), index %.2f s (CPU %.2f s), index / segment %.3f wall, %.3f CPU\n' \
    $round "$tseg" "$cseg" "$tidx" "$cidx" "$(echo "$tidx / $tseg" | bc -l)" "$(echo "$cidx / $cseg" | bc -l)"
done

echo "## database size"
hours=$(sqlite3 "$WORK/j1.sqlite" "SELECT SUM(duration_s) / 3600.0 FROM takes")
units=$(sqlite3 "$WORK/j1.sqlite" "SELECT COUNT(*) FROM segments")
sqlite3 "$WORK/j1.sqlite" "PRAGMA wal_checkpoint(TRUNCATE)" > /dev/null
bytes=$(stat -c %s "$WORK/j1.sqlite")
printf '%.3f h of motion, %d units, %.2f MB: %.1f MB per hour, %.0f bytes per unit\n' "$hours" "$units" \
  "$(echo "$bytes / 1000000" | bc -l)" "$(echo "$bytes / 1000000 / $hours" | bc -l)" "$(echo "$bytes / $units" | bc -l)"

echo "## search ($UNITS units in memory, one core)"
"$BUILD/search_bench" "$UNITS" 21
