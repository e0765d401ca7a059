#!/usr/bin/env bash
# examples/compose_demo.sh OUT_DIR [DANCECUT]: a new dance composed from a library of units, to a song,
# from nothing but dancecut and sox (both installed by scripts/setup.sh):
#   1. three synthetic dances at 116, 122 and 128 BPM (dancecut synth), cut into one library (dancecut index);
#   2. a 32-second song at 124 BPM: a plucked string on every beat, an octave higher on each phrase's
#      first count, after one second of silence (sox);
#   3. dancecut compose: the song's tempo, count 0 and phrases from the audio, every phrase filled with
#      units retimed onto its counts; the dance, its plan, and a page to watch it with the song;
#   4. dancecut score: beat alignment (on the song's counts), foot contact and seams of the new dance.
# Open OUT_DIR/dance.html in a browser afterwards.
set -euo pipefail
export LC_ALL=C
out=${1:?usage: examples/compose_demo.sh OUT_DIR [DANCECUT]}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dc=${2:-$here/build/dancecut}
command -v sox > /dev/null || { echo "compose_demo.sh: needs sox (scripts/setup.sh installs it)" >&2; exit 2; }
[[ -x "$dc" ]] || { echo "compose_demo.sh: no dancecut at $dc (build it first, or give its path)" >&2; exit 2; }
mkdir -p "$out/takes"
cd "$out"

for s in 1 2 3; do
  "$dc" synth -q -o "takes/take$s.bvh" --phrases 6 --bpm $((110 + 6 * s)) --seed "$s"
done
"$dc" index takes --db library.sqlite --quiet

bpm=124
beat=$(echo "60 / $bpm" | bc -l)
rest=$(echo "$beat - 0.05" | bc -l)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sox -n -r 22050 -b 16 "$tmp/beat.wav" synth 0.05 pluck 220 fade 0 0.05 0.04 pad 0 "$rest"
sox -n -r 22050 -b 16 "$tmp/one.wav" synth 0.05 pluck 440 fade 0 0.05 0.04 pad 0 "$rest"
sox "$tmp/one.wav" "$tmp"/beat.wav "$tmp"/beat.wav "$tmp"/beat.wav "$tmp"/beat.wav "$tmp"/beat.wav \
  "$tmp"/beat.wav "$tmp"/beat.wav "$tmp/phrase.wav"
sox -n -r 22050 -b 16 "$tmp/intro.wav" trim 0 1.0
sox "$tmp/intro.wav" $(for _ in 1 2 3 4 5 6 7 8; do echo "$tmp/phrase.wav"; done) song.wav

"$dc" compose --db library.sqlite --song song.wav -o dance.bvh --plan plan.json --view dance.html
# The plan's join times and the song's counts, one time per line, for score's seam and beat measures.
python3 - <<'PY'
import json
plan = json.load(open("plan.json"))
open("joins.txt", "w").write("".join("%r\n" % t for t in plan["join_times_s"]))
open("counts.txt", "w").write("".join("%r\n" % t for t in plan["count_times_s"]))
PY
"$dc" score dance.bvh --beats counts.txt --joins joins.txt
echo "compose_demo.sh: open $out/dance.html to watch the new dance with its song"
