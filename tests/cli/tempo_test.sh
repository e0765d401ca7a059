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

# The beats out as an Audacity label track (-o .txt) and as CSV (-o .csv), labelled with their
# counts; both read back by --beats (the same segmentation as the JSON's beats) and by eval --truth.
if expect_exit 0 "$DC" tempo "$TMP/d.bvh" -o "$TMP/beats.txt" && expect_exit 0 "$DC" tempo "$TMP/d.bvh" -o "$TMP/beats.csv" \
  && expect_exit 0 "$DC" tempo "$TMP/d.bvh" --envelope-out "$TMP/env.csv" --format json -o "$TMP/dj.json"; then
  python3 - "$TMP/beats.txt" "$TMP/beats.csv" "$TMP/dj.json" "$TMP/env.csv" <<'PY' && pass "tempo: Audacity and CSV beats match the JSON's; the envelope repeats at the beat period" || fail "tempo beats out"
import csv, json, sys
aud = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
rows = list(csv.DictReader(open(sys.argv[2])))
j = json.load(open(sys.argv[3]))
beats = j["beat_times_s"]
assert len(aud) == len(beats) == len(rows), (len(aud), len(beats), len(rows))
# The JSON rounds times to 0.1 ms; the CSV writes them exactly, the labels to 1 us.
assert all(abs(float(a[0]) - b) <= 5.1e-5 and a[0] == a[1] for a, b in zip(aud, beats))
assert all(abs(float(r["time_s"]) - float(a[0])) <= 5e-7 for r, a in zip(rows, aud))
assert [a[2] for a in aud] == [r["label"] for r in rows]
# Labels are phrase.count: count 1 of a phrase where the JSON's phrase starts are.
first = j["phrase_start_beats"][0]
assert aud[first][2].endswith(".1") and aud[first + 1][2].endswith(".2"), aud[first:first + 2]
assert all(len(a[2].split(".")) == 2 and all(p.isdigit() for p in a[2].split(".")) for a in aud), aud[:3]
env = list(csv.DictReader(open(sys.argv[4])))
t = [float(r["time_s"]) for r in env]; v = [float(r["strength"]) for r in env]
assert abs((t[1] - t[0]) - 0.01) < 1e-9, t[:2]  # 100 Hz
# The envelope's strongest periodicity (autocorrelation over lags 0.3-1.6 s) is the beat period.
m = sum(v) / len(v); c = [x - m for x in v]
ac = lambda k: sum(c[i] * c[i + k] for i in range(len(c) - k))
best = max(range(30, 160), key=ac) / 100.0
assert abs(best - 60.0 / j["bpm"]) <= 0.02, (best, 60.0 / j["bpm"])
PY
  for f in beats.txt beats.csv; do
    expect_exit 0 "$DC" segment "$TMP/d.bvh" --beats "$TMP/$f" --format json -o "$TMP/seg_$f.json" || fail "segment --beats $f"
  done
  python3 -c "
import json, sys
a = json.load(open('$TMP/seg_beats.txt.json')); b = json.load(open('$TMP/seg_beats.csv.json'))
sys.exit(0 if [x['count'] for x in a['boundaries']] == [x['count'] for x in b['boundaries']] and a['boundaries'] else 1)" \
    && pass "segment --beats: the Audacity and CSV beats give the same boundaries" || fail "segment --beats forms"
  expect_exit 0 "$DC" eval "$TMP/d.bvh" --truth "$TMP/beats.txt" --bpm 112 --start 2 --method tempo --format json -o "$TMP/ev.json" \
    && python3 -c "
import json, sys
r = json.load(open('$TMP/ev.json'))['results'][0]
sys.exit(0 if r['num_truth'] > 10 and r['scores']['time_0.5s']['precision'] > 0.9 else 1)" && pass "eval --truth reads an Audacity label track as boundary times" \
    || fail "eval --truth audacity: $(head -c 400 "$TMP/err")"
fi
printf 'bar,beat_number\n1,2\n' > "$TMP/nocol.csv"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --beats "$TMP/nocol.csv" && grep -q "nocol.csv:1" "$TMP/err" && grep -q "bar, beat_number" "$TMP/err" \
  && pass "--beats: a CSV with no time column names its columns" || fail "no time column: $(head -c 300 "$TMP/err")"

# Bad input: exit 2 with a message naming the problem; no output file left behind.
expect_exit 2 "$DC" tempo && grep -q "motion file, --audio SONG" "$TMP/err" && pass "no input" || fail "no input"
expect_exit 2 "$DC" tempo "$TMP/d.bvh" --format yaml && grep -q "text, json, csv or audacity" "$TMP/err" && pass "bad format" || fail "bad format"
expect_exit 2 "$DC" tempo "$TMP/missing.bvh" && pass "missing BVH" || fail "missing BVH"
expect_exit 2 "$DC" tempo --audio "$TMP/missing.wav" -o "$TMP/never.json" && grep -q "missing.wav" "$TMP/err" && pass "missing song" || fail "missing song"
[ ! -e "$TMP/never.json" ] && pass "no half-written output" || fail "output written on error"
expect_exit 2 "$DC" tempo "$TMP/d.bvh" --min-bpm 100 --max-bpm 150 && pass "range narrower than an octave" || fail "range check"
finish
