#!/usr/bin/env bash
# dancecut eval's precision / recall / F1 cross-checked against mir_eval.segment.detection (Raffel et
# al. 2014, Debian's python3-mir-eval) on synthetic dances: the time windows directly, and the
# count tolerances as windows at a constant tempo (exact count = a quarter beat, +-1 count = 1.001
# beats: at exactly one beat, neighbours one beat apart fall on either side of mir_eval's window by
# rounding; 0.1 % more is still far from the next count). Skips (exit 77) when no python3 with mir_eval is installed (scripts/setup.sh installs it).
. "$(dirname "$0")/lib.sh"
PY=""
for p in python3 /usr/bin/python3; do
  if command -v "$p" > /dev/null 2>&1 && "$p" -c "import mir_eval" > /dev/null 2>&1; then PY=$p; break; fi
done
[ -n "$PY" ] || { echo "skip: no python3 with mir_eval (Debian: apt-get install python3-mir-eval; scripts/setup.sh does)"; exit 77; }

for seed in 2 7 11; do
  bpm=$((110 + seed * 3))
  "$DC" synth -q -o "$TMP/d$seed.bvh" --seed "$seed" --bpm "$bpm" --start 1.25 --phrases 4 --jitter 2 --wobble 0.1 \
    || { fail "synth $seed"; continue; }
  for m in okada2015 dancecut shiratori; do
    "$DC" segment "$TMP/d$seed.bvh" --bpm "$bpm" --start 1.25 --method "$m" --format json -o "$TMP/p.json" || { fail "segment"; continue; }
    "$DC" eval --truth "$TMP/d$seed.truth.txt" "$TMP/p.json" --no-trim --format json -o "$TMP/e.json" || { fail "eval"; continue; }
    "$PY" - "$TMP/p.json" "$TMP/d$seed.truth.txt" "$TMP/e.json" "$bpm" <<'PY' && pass "seed $seed $m: eval = mir_eval" || fail "seed $seed $m: eval differs from mir_eval"
import json, sys
import numpy as np
import mir_eval
pred = json.load(open(sys.argv[1]))
times = pred["tempo"]["count_times_s"]
truth = sorted({int(l.split("#")[0]) for l in open(sys.argv[2]) if l.split("#")[0].strip()})
ev = json.load(open(sys.argv[3]))["results"][0]["scores"]
beat = 60.0 / float(sys.argv[4])
def intervals(ts):
    ts = np.array(sorted(ts))
    return np.stack([ts[:-1], ts[1:]], axis=1)
ref = intervals([times[c] for c in truth])
est = intervals([b["time_s"] for b in pred["boundaries"]])
for name, window in [("time_0.5s", 0.5), ("time_3s", 3.0), ("count_exact", 0.25 * beat), ("count_pm1", beat * 1.001)]:
    p, r, f = mir_eval.segment.detection(ref, est, window=window, trim=False)
    d = ev[name]
    assert abs(p - d["precision"]) < 1e-9 and abs(r - d["recall"]) < 1e-9 and abs(f - d["f1"]) < 1e-9, (name, (p, r, f), d)
PY
  done
done
finish
