#!/usr/bin/env bash
# Segmentation speed against reading speed, on a 10-minute dance (issue: `dancecut segment` on a
# 10-minute file takes no more than 1.5x the time to read it).
#
#   bench/segment/run.sh [path/to/dancecut] [SOURCE.bvh] [REPEATS] [path/to/old/dancecut]
#
# Makes a 10-minute file from SOURCE (default: the Perfume trio's aachan.bvh from ../shared/data,
# else the shipped CMU example) with ../shared/bench/peers/make_big.sh (or a local loop when that
# is absent), then times, REPEATS times each (median and min reported):
#   info        read + validate + body roles (the reading time a user sees)
#   segment     --bpm 130 --start 2.8 (the paper's setting: tempo given)
#   segment-est no tempo given: tempo, count 0 and phrase phase estimated from the motion first
# Run it on an idle machine: every number is wall time of the whole command. With an old binary,
# each command runs old then new, REPEATS times, interleaved (both see the same load), and the
# CPU time (user + system, from /usr/bin/time) is reported beside the wall time.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dc=${1:-$here/build/dancecut}
src=${2:-}
repeats=${3:-5}
old=${4:-}
shared="$here/../shared"
if [[ -z "$src" ]]; then
  if [[ -r "$shared/data/perfume/aachan.bvh" ]]; then src="$shared/data/perfume/aachan.bvh"; else src="$here/examples/data/cmu_05_02.bvh"; fi
fi
[[ -x "$dc" ]] || { echo "run.sh: no dancecut binary at $dc (build first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
big="$work/$(basename "$src" .bvh)_10min.bvh"
if [[ -x "$shared/bench/peers/make_big.sh" ]]; then
  "$shared/bench/peers/make_big.sh" "$work" "$src" 10 >/dev/null
else
  # Repeat the MOTION rows until 10 minutes, fixing the Frames line.
  awk 'BEGIN{m=0} m==0{h[++nh]=$0; if ($1=="MOTION") m=1; next}
       m==1 && /^Frames:/{next} m==1 && /^Frame Time:/{ft=$3; ftl=$0; m=2; next}
       m==2{r[++nr]=$0}
       END{n=int(600/ft); for(i=1;i<=nh;i++) print h[i]; print "Frames: " n; print ftl;
           for(i=0;i<n;i++) print r[(i%nr)+1]}' "$src" > "$big"
fi
bytes=$(stat -c %s "$big")
frames=$(awk '/^Frames:/{print $2; exit}' "$big")

time_cmd() {  # prints "wall cpu" seconds of one run
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -o "$work/t" -f "%U %S" "$@" > /dev/null 2>&1 || true
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" '{printf "%.6f %.6f\n", b - a, $1 + $2}' "$work/t"
}
med() { sort -g | awk '{a[NR]=$1} END{printf "%.4f %.4f", a[int((NR+1)/2)], a[1]}'; }
stats() {  # name, then the command after the binary: prints "name wall_median wall_min cpu_median [old ...]"
  local name=$1; shift
  local nw=() nc=() ow=() oc=()
  for ((i = 0; i < repeats; i++)); do
    if [[ -n "$old" ]]; then read -r w c < <(time_cmd "$old" "$@"); ow+=("$w"); oc+=("$c"); fi
    read -r w c < <(time_cmd "$dc" "$@"); nw+=("$w"); nc+=("$c")
  done
  local line="$name $(printf '%s\n' "${nw[@]}" | med) $(printf '%s\n' "${nc[@]}" | med | cut -d' ' -f1)"
  [[ -n "$old" ]] && line="$line $(printf '%s\n' "${ow[@]}" | med) $(printf '%s\n' "${oc[@]}" | med | cut -d' ' -f1)"
  echo "$line"
}
{
  stats info info "$big"
  stats segment segment "$big" --bpm 130 --start 2.8 --format json -o "$work/seg.json"
  stats segment-est segment "$big" --format json -o "$work/seg-est.json"
} > "$work/times"
read_med=$(awk '$1=="info"{print $2}' "$work/times")
echo "file: $(basename "$big") ($bytes bytes, $frames frames), $repeats runs each, $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ -n "$old" ]]; then
  old_read=$(awk '$1=="info"{print $5}' "$work/times")
  printf '%-12s %10s %10s %10s %12s | %10s %10s %10s %12s\n' command median_s min_s cpu_s x_read old_median old_min old_cpu old_x_read
  awk -v r="$read_med" -v o="$old_read" '{printf "%-12s %10.3f %10.3f %10.3f %12.2f | %10.3f %10.3f %10.3f %12.2f\n", $1, $2, $3, $4, $2 / r, $5, $6, $7, $5 / o}' "$work/times"
else
  printf '%-12s %10s %10s %10s %14s\n' command median_s min_s cpu_s x_read_time
  awk -v r="$read_med" '{printf "%-12s %10.3f %10.3f %10.3f %14.2f\n", $1, $2, $3, $4, $2 / r}' "$work/times"
fi
