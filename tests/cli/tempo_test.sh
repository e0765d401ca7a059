#!/bin/bash
# dancecut tempo: motion-only, audio-only (WAV/FLAC/OGG, MP3 when sox can write it), combined, the
# segment hook, and bad input. Songs are click tracks made here with sox; dances with dancecut synth.
source "$(dirname "$0")/lib.sh"

json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
near() { python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) <= float(sys.argv[3]) else 1)" "$@"; }

# Motion only: a synthetic dance at 112 BPM, count 0 at 2 s.
expect_exit 0 "$DC" synth -q -o "$TMP/d.bvh" --bpm 112 --seed 9 --jitter 0.5 --start 2 && pass "synth"
if expect_exit 0 "$DC" tempo "$TMP/d.bvh" --format json -o "$TMP/d.json"; then
  [ "$(json "$TMP/d.json" "d['format']")" = dancecut-tempo ] && pass "format name" || fail "format name"
  near "$(json "$TMP/d.json" "d['bpm']")" 112 2.2 && pass "motion tempo ~112" || fail "motion tempo $(json "$TMP/d.json" "d['bpm']")"
  near "$(json "$TMP/d.json" "d['count0_s']")" 2.0 0.14 && pass "count 0 ~2 s" || fail "count 0 $(json "$TMP/d.json" "d['count0_s']")"
  [ "$(json "$TMP/d.json" "d['estimated']")" = True ] && pass "estimated flag" || fail "estimated flag"
fi
expect_exit 0 "$DC" tempo "$TMP/d.bvh" && grep -q "^tempo " "$TMP/out" && pass "text format" || fail "text format"

# Audio only: a click every 0.5 s (120 BPM) after 1 s of silence.
sox -q -n -r 22050 -c 1 "$TMP/click.wav" synth 0.03 sine 1000 gain -3 pad 0 0.47
sox -q "$TMP/click.wav" "$TMP/clicks.wav" repeat 39 pad 1 0
for ext in wav flac ogg mp3; do
  f="$TMP/clicks.$ext"
  if [ "$ext" != wav ] && ! sox -q "$TMP/clicks.wav" "$f" 2> /dev/null; then echo "skip: sox cannot write $ext"; continue; fi
  if expect_exit 0 "$DC" tempo --audio "$f" --format json -o "$TMP/a.json"; then
    near "$(json "$TMP/a.json" "d['bpm']")" 120 0.5 && pass "audio tempo ($ext)" || fail "audio tempo ($ext): $(json "$TMP/a.json" "d['bpm']")"
    near "$(json "$TMP/a.json" "d['count0_s']")" 1.0 0.07 && pass "audio count 0 after the silent intro ($ext)" ||
      fail "audio count 0 ($ext): $(json "$TMP/a.json" "d['count0_s']")"
  fi
done
# --audio-offset: the song starts 0.25 s before the capture, so capture times are 0.25 s earlier.
if expect_exit 0 "$DC" tempo --audio "$TMP/clicks.wav" --audio-offset 0.25 --format json -o "$TMP/o.json"; then
  near "$(json "$TMP/o.json" "d['count0_s']")" 0.75 0.07 && pass "--audio-offset shifts the beats" || fail "offset: $(json "$TMP/o.json" "d['count0_s']")"
fi

# Combined: a 120 BPM dance (count 0 at 2 s) with the click track (beats at 1 s + k/2): in sync.
expect_exit 0 "$DC" synth -q -o "$TMP/d120.bvh" --bpm 120 --seed 4 --start 2 --phrases 3
if expect_exit 0 "$DC" tempo "$TMP/d120.bvh" --audio "$TMP/clicks.wav" --format json -o "$TMP/c.json"; then
  [ "$(json "$TMP/c.json" "d['sync']['tempo_agrees'] and d['sync']['phase_agrees']")" = True ] && pass "combined: in sync" ||
    fail "combined sync: $(json "$TMP/c.json" "d['sync']['note']")"
  near "$(json "$TMP/c.json" "d['count0_s']")" 2.0 0.07 && pass "combined: count 0 on the audio beat" || fail "combined count 0"
fi
# The same song 0.2 s late: reported, with the offset that fixes it.
sox -q "$TMP/clicks.wav" "$TMP/late.wav" pad 0.2 0
if expect_exit 0 "$DC" tempo "$TMP/d120.bvh" --audio "$TMP/late.wav" --format json -o "$TMP/l.json"; then
  [ "$(json "$TMP/l.json" "d['sync']['phase_agrees']")" = False ] && pass "combined: late song reported" || fail "late song not reported"
  near "$(json "$TMP/l.json" "d['sync']['suggested_offset_s']")" 0.2 0.05 && pass "combined: suggested offset ~0.2 s" ||
    fail "suggested offset $(json "$TMP/l.json" "d['sync']['suggested_offset_s']")"
fi
expect_exit 0 "$DC" segment "$TMP/d120.bvh" --audio "$TMP/clicks.wav" --format json -o "$TMP/sa.json" &&
  [ "$(json "$TMP/sa.json" "d['tempo']['source']")" = estimated_audio ] && pass "segment --audio" || fail "segment --audio"

# Segment with no --bpm uses the estimate and says so.
if expect_exit 0 "$DC" segment "$TMP/d.bvh" --format json -o "$TMP/s.json"; then
  [ "$(json "$TMP/s.json" "d['tempo']['source']")" = estimated ] && pass "segment: tempo estimated" || fail "segment source"
  json "$TMP/s.json" "d['tempo']['tempo_confidence']" > /dev/null && pass "segment: confidence" || fail "segment confidence"
fi

# Bad input: exit 2 with a message naming the problem; no output file left behind.
expect_exit 2 "$DC" tempo && grep -q "BVH file, --audio SONG" "$TMP/err" && pass "no input" || fail "no input"
expect_exit 2 "$DC" tempo "$TMP/d.bvh" --format yaml && grep -q "text or json" "$TMP/err" && pass "bad format" || fail "bad format"
expect_exit 2 "$DC" tempo "$TMP/missing.bvh" && pass "missing BVH" || fail "missing BVH"
expect_exit 2 "$DC" tempo --audio "$TMP/missing.wav" -o "$TMP/never.json" && grep -q "missing.wav" "$TMP/err" && pass "missing song" || fail "missing song"
[ ! -e "$TMP/never.json" ] && pass "no half-written output" || fail "output written on error"
expect_exit 2 "$DC" tempo "$TMP/d.bvh" --min-bpm 100 --max-bpm 150 && pass "range narrower than an octave" || fail "range check"
finish
