#!/bin/bash
# Tempo benchmark: dancecut vs aubio (Debian's aubio-tools; GPL, run as a separate program, never
# linked) on the same rendered songs, accuracy and speed side by side; then dancecut's motion
# tempo on synthetic dances over tempo x frame rate.
#   bench/tempo/run.sh [BUILD_DIR]      (default: ../build-tempo next to the source tree, or ./build)
# Needs: a built dancecut (BUILD_DIR/dancecut and BUILD_DIR/libdancecut.a), aubio, python3.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-}
if [ -z "$BUILD" ]; then for b in "$SRC/../build-tempo" "$SRC/build"; do [ -x "$b/dancecut" ] && BUILD=$b && break; done; fi
[ -n "$BUILD" ] && [ -x "$BUILD/dancecut" ] || { echo "run.sh: no built dancecut; pass the build dir" >&2; exit 2; }
DC=$BUILD/dancecut
command -v aubio > /dev/null || { echo "run.sh: aubio not found (apt-get install aubio-tools)" >&2; exit 2; }
WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT
c++ -std=c++20 -O2 -I"$SRC/include" -I"$SRC/tests/unit" "$SRC/bench/tempo/render_songs.cpp" "$BUILD/libdancecut.a" \
  $(pkg-config --libs sndfile) -o "$WORK/render_songs"
"$WORK/render_songs" "$WORK/songs"
EVAL="python3 $SRC/bench/tempo/evaluate.py"
now() { date +%s.%N; }

echo "## Audio: 30 s songs at 44.1 kHz (F = MIREX beat F-measure at +-70 ms; BPM error vs the true beats' least-squares tempo)"
echo
echo "| song | true BPM | dancecut BPM | dancecut F | aubio tempo BPM | aubio beat F | dancecut s | aubio tempo+beat s |"
echo "|---|---|---|---|---|---|---|---|"
tot_dc=0; tot_au=0; n=0; ok_dc=0; ok_au=0; sf_dc=0; sf_au=0
for wav in "$WORK"/songs/*.wav; do
  name=$(basename "$wav" .wav); truth="$WORK/songs/$name.beats.txt"
  t0=$(now); "$DC" tempo --audio "$wav" --format json -o "$WORK/$name.json"; t1=$(now)
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print('\n'.join(str(b) for b in d['beat_times_s'])); print(d['bpm'], file=open(sys.argv[2],'w'))" \
    "$WORK/$name.json" "$WORK/$name.dcbpm" > "$WORK/$name.dc.txt"
  t2=$(now); abpm=$(aubio tempo -i "$wav" 2>/dev/null | awk '/bpm/ {print $1}' | tail -1); aubio beat -i "$wav" > "$WORK/$name.au.txt" 2>/dev/null; t3=$(now)
  read -r fdc tb _ < <($EVAL "$truth" "$WORK/$name.dc.txt")
  read -r fau _ _ < <($EVAL "$truth" "$WORK/$name.au.txt")
  dbpm=$(cat "$WORK/$name.dcbpm")
  sdc=$(echo "$t1 - $t0" | bc -l); sau=$(echo "$t3 - $t2" | bc -l)
  printf "| %s | %.2f | %.2f | %.3f | %s | %.3f | %.3f | %.3f |\n" "$name" "$tb" "$dbpm" "$fdc" "${abpm:-?}" "$fau" "$sdc" "$sau"
  n=$((n + 1))
  ok_dc=$(python3 -c "print($ok_dc + (abs($dbpm - $tb) <= 0.5))")
  ok_au=$(python3 -c "print($ok_au + (abs(${abpm:-0} - $tb) <= 0.5))")
  sf_dc=$(echo "$sf_dc + $fdc" | bc -l); sf_au=$(echo "$sf_au + $fau" | bc -l)
  tot_dc=$(echo "$tot_dc + $sdc" | bc -l); tot_au=$(echo "$tot_au + $sau" | bc -l)
done
echo
printf "Summary over %d songs: tempo within 0.5 BPM: dancecut %d, aubio %d; mean F: dancecut %.3f, aubio %.3f; total time: dancecut %.2f s, aubio %.2f s\n" \
  "$n" "$ok_dc" "$ok_au" "$(echo "$sf_dc / $n" | bc -l)" "$(echo "$sf_au / $n" | bc -l)" "$tot_dc" "$tot_au"
echo
echo "## Motion: synthetic dances (dancecut synth, 4 phrases, jitter 1 deg, wobble 0.05 beats, count 0 at 2 s)"
echo
echo "| true BPM | fps | seed | estimated BPM | error % | octave ok | count 0 error (beats) | dance start s | time s |"
echo "|---|---|---|---|---|---|---|---|---|"
good=0; total=0; c0ok=0
for fps in 30 40 60 120; do for bpm in 70 80 90 100 110 120 130 140 150 160 170 180; do
  seed=$(( (bpm + fps) % 7 + 1 ))
  "$DC" synth -q -o "$WORK/d.bvh" --bpm "$bpm" --fps "$fps" --phrases 4 --seed "$seed" --jitter 1 --wobble 0.05 --start 2
  t0=$(now); "$DC" tempo "$WORK/d.bvh" --format json -o "$WORK/d.json"; t1=$(now)
  line=$(python3 - "$WORK/d.json" "$bpm" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); b = float(sys.argv[2]); p = 60 / b
err = (d['bpm'] / b - 1) * 100
c0 = (d['count0_s'] - 2.0) / p
print("%.2f %.2f %d %.2f %.3f" % (d['bpm'], err, abs(err) <= 2.0, c0, d['dance_start_s']))
PY
)
  read -r est err ok c0 ds <<< "$line"
  printf "| %d | %d | %d | %s | %s | %s | %s | %s | %.2f |\n" "$bpm" "$fps" "$seed" "$est" "$err" "$([ "$ok" = 1 ] && echo yes || echo NO)" "$c0" "$ds" "$(echo "$t1 - $t0" | bc -l)"
  total=$((total + 1)); good=$((good + ok))
  c0ok=$(python3 -c "print($c0ok + (abs($c0) <= 0.25))")
done; done
echo
echo "Summary: tempo within 2 % (octave right) on $good of $total dances; count 0 within 1/4 beat on $c0ok of $total"
