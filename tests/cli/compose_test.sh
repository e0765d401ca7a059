#!/usr/bin/env bash
# dancecut compose from takes and from a library (--db): the dance reads back and lasts the target,
# the plan names each unit's library segment, --take and --exclude-segment hold, the same seed
# gives the same dance, and wrong uses (both sources, a changed take, no library) are refused.
source "$(dirname "$0")/lib.sh" "$@"
command -v python3 > /dev/null || { echo "skip: python3 absent (plan checks)"; exit 77; }
cd "$TMP" || exit 1
mkdir lib
for i in 0 1 2; do
  "$DC" synth -q -o "lib/t$i.bvh" --phrases 3 --bpm $((110 + 10 * i)) --fps 60 --start 1.5 --seed $((i + 3)) \
    || { fail "synth"; finish; }
done
printf 'path,bpm,start\nt0.bvh,110,1.5\nt1.bvh,120,1.5\nt2.bvh,130,1.5\n' > lib/takes.csv
"$DC" index lib --db lib.sqlite --manifest lib/takes.csv -q || { fail "index"; finish; }
plan() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

# From the library: 32 counts at 125 BPM from 1 s, every slot a library segment of a library take.
if expect_exit 0 "$DC" compose --db lib.sqlite --target-bpm 125 --counts 32 --target-start 1 -o new.bvh --plan plan.json -q; then
  [ "$(plan plan.json "sum(s['counts'] for s in j['slots'])")" = 32 ] && pass "the units tile the 32 counts" || fail "counts: $(plan plan.json "[s['counts'] for s in j['slots']]")"
  ids=$(sqlite3 lib.sqlite "SELECT group_concat(id) FROM segments" 2>/dev/null || echo "")
  plan plan.json "all('library_segment' in s for s in j['slots'])" | grep -q True && pass "every slot names its library segment" || fail "no library_segment"
  [ -z "$ids" ] || plan plan.json "all(str(s['library_segment']) in '$ids'.split(',') for s in j['slots'])" | grep -q True \
    && pass "the library segments exist" || fail "unknown segment ids"
  "$DC" info --json new.bvh > info.json && python3 - info.json <<'PY' && pass "the dance reads back and lasts count 0 + 32 counts at 125 BPM" || fail "duration: $(head -c 300 info.json)"
import json, sys
d = json.load(open(sys.argv[1]))
want = 1.0 + 32 * 60 / 125
assert abs(d["duration_s"] - want) < 0.6, (d["duration_s"], want)
PY
fi
# The composed dance carries the target's rhythm: dancecut tempo recovers 125 BPM within 1 BPM
# and count 0 (1 s) within a quarter beat.
if expect_exit 0 "$DC" tempo new.bvh --format json -o tempo.json; then
  plan tempo.json "abs(j['bpm'] - 125) <= 1 and abs(((j['count0_s'] - 1.0) / 0.48 + 0.5) % 1 - 0.5) <= 0.25" | grep -q True \
    && pass "tempo of the composed dance: the target's" || fail "tempo: $(plan tempo.json "(j['bpm'], j['count0_s'])")"
fi
# The same seed, the same dance.
expect_exit 0 "$DC" compose --db lib.sqlite --target-bpm 125 --counts 32 --target-start 1 -o again.bvh -q \
  && cmp -s new.bvh again.bvh && pass "the same seed gives the same dance" || fail "seeded compose differs"
# --take: only that take's units; --exclude-segment: never those.
if expect_exit 0 "$DC" compose --db lib.sqlite --take lib/t1.bvh --target-bpm 125 --counts 16 -o t1only.bvh --plan t1.json -q; then
  [ "$(plan t1.json "sorted(set(s['take'] for s in j['slots']))")" = "['lib/t1.bvh']" ] && pass "--take keeps to that take" \
    || fail "--take: $(plan t1.json "[s['take'] for s in j['slots']]")"
fi
used=$(plan plan.json "' '.join(str(s['library_segment']) for s in j['slots'])")
args=(); for u in $used; do args+=(--exclude-segment "$u"); done
if expect_exit 0 "$DC" compose --db lib.sqlite --target-bpm 125 --counts 32 -o other.bvh --plan other.json -q "${args[@]}"; then
  plan other.json "not set(s['library_segment'] for s in j['slots']) & set(int(u) for u in '$used'.split())" | grep -q True \
    && pass "excluded library segments never appear" || fail "excluded units used: $(plan other.json "[s['library_segment'] for s in j['slots']]")"
fi
# From takes, as before: no library_segment in the plan.
expect_exit 0 "$DC" compose lib/t0.bvh lib/t1.bvh --bpm 120 --start 1.5 --target-bpm 120 --counts 16 -o fromtakes.bvh --plan ft.json -q \
  && plan ft.json "any('library_segment' in s for s in j['slots'])" | grep -q False && pass "compose from takes" || fail "compose from takes"

# Mirrored units: the plan marks them, --no-mirror leaves them out.
if expect_exit 0 "$DC" compose --db lib.sqlite --target-bpm 125 --counts 64 -o m.bvh --plan m.json -q; then
  [ "$(plan m.json "j['parameters']['mirror']")" = True ] && pass "mirroring is on by default (in the parameters)" || fail "mirror parameter"
  plan m.json "all(isinstance(s['mirrored'], bool) for s in j['slots'])" | grep -q True && pass "every slot says whether it is mirrored" \
    || fail "mirrored field"
fi
expect_exit 0 "$DC" compose --db lib.sqlite --target-bpm 125 --counts 64 -o nm.bvh --plan nm.json -q --no-mirror \
  && plan nm.json "not any(s['mirrored'] for s in j['slots']) and not j['parameters']['mirror']" | grep -q True \
  && pass "--no-mirror: no mirrored unit" || fail "--no-mirror"

# A song whose phrases go A B A B (tones per beat, 120 BPM, count 0 at 1 s): with --repeat-structure
# phrases 3 and 4 dance the units of 1 and 2; the viewer page shows the song and the units.
/usr/bin/python3 - song.wav <<'PY'
import sys, wave, numpy as np
sr = 22050
A = [440, 550, 660, 440, 880, 660, 550, 440]; B = [300, 300, 1200, 1200, 300, 1200, 300, 1200]
out = [np.zeros(sr)]
rng = np.random.default_rng(1)
for ph in (A, B, A, B):
    for f in ph:
        t = np.arange(int(0.5 * sr)) / sr
        out.append(0.5 * np.exp(-8 * t) * np.sin(2 * np.pi * f * t) + 0.01 * rng.standard_normal(t.size))
out.append(np.zeros(sr))
x = (np.clip(np.concatenate(out), -1, 1) * 32000).astype('<i2')
w = wave.open(sys.argv[1], 'wb'); w.setnchannels(1); w.setsampwidth(2); w.setframerate(sr); w.writeframes(x.tobytes()); w.close()
PY
if expect_exit 0 "$DC" compose --db lib.sqlite --song song.wav --repeat-structure -o rs.bvh --plan rs.json --view rs.html -q; then
  [ "$(plan rs.json "j['parameters']['repeat_of']")" = "[-1, -1, 0, 1]" ] && pass "the song's repeated phrases are found" \
    || fail "repeat_of: $(plan rs.json "j['parameters']['repeat_of']")"
  plan rs.json "[(s['unit'], s['mirrored'], s['counts']) for s in j['slots'] if s['target_first_count'] // 8 == 2] == [(s['unit'], s['mirrored'], s['counts']) for s in j['slots'] if s['target_first_count'] // 8 == 0]" \
    | grep -q True && pass "a repeated phrase dances the same units" || fail "repeat: $(plan rs.json "[(s['target_first_count'], s['unit']) for s in j['slots']]")"
  /usr/bin/python3 - rs.html rs.json <<'PY' && pass "--view: the page holds the song, the dance and its units as labelled blocks" || fail "--view page"
import base64, json, re, sys
page = open(sys.argv[1]).read()
plan = json.load(open(sys.argv[2]))
m = re.search(r'<script type="application/json" id="dancecut-data">(.*?)</script>', page, re.S)
d = json.loads(m.group(1))
assert d['audio'] and d['audio']['mime'] == 'audio/wav', d.get('audio', {}).keys()
dancer = d['dancers'][0]
segs = dancer['segments']
assert len(segs) == len(plan['slots']), (len(segs), len(plan['slots']))
for s, slot in zip(segs, plan['slots']):
    assert s['start_count'] == slot['target_first_count'] and s['end_count'] == slot['target_first_count'] + slot['counts']
    assert ('segment %d' % slot['library_segment']) in s['label'], s['label']
    assert ('mirrored' in s['label']) == slot['mirrored']
PY
fi
expect_exit 2 "$DC" compose --db lib.sqlite --target-bpm 120 --counts 16 --repeat-structure -o x.bvh && grep -q -- "--song" "$TMP/err" \
  && pass "--repeat-structure without a song is refused" || fail "repeat without song"

# Refusals, each with what to do.
expect_exit 2 "$DC" compose --db lib.sqlite lib/t0.bvh --target-bpm 120 --counts 16 -o x.bvh && grep -q "not both" "$TMP/err" \
  && pass "takes and --db together are refused" || fail "both"
expect_exit 2 "$DC" compose --target-bpm 120 --counts 16 -o x.bvh && grep -q -- "--db" "$TMP/err" && pass "no units refused" || fail "no units"
expect_exit 2 "$DC" compose --db missing.sqlite --target-bpm 120 --counts 16 -o x.bvh && grep -q "no library here" "$TMP/err" \
  && pass "a missing library is refused" || fail "missing library"
expect_exit 2 "$DC" compose --db lib.sqlite --take nope.bvh --target-bpm 120 --counts 16 -o x.bvh && grep -q "has no take" "$TMP/err" \
  && pass "an unknown --take is refused" || fail "unknown take"
echo "" >> lib/t2.bvh
expect_exit 2 "$DC" compose --db lib.sqlite --target-bpm 120 --counts 16 -o x.bvh && grep -q "changed since it was indexed" "$TMP/err" \
  && [ ! -e x.bvh ] && pass "a take changed since indexing is refused, nothing written" || fail "changed take: $(cat "$TMP/err")"
finish
