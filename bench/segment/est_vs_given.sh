#!/usr/bin/env bash
# `dancecut segment` with no tempo against the same call given the true tempo, on synthetic dances
# with known units (the tempo issue: "dancecut segment with no tempo given, compared with the same
# call given the true tempo").
#
#   bench/segment/est_vs_given.sh [path/to/dancecut] [SEEDS] [JITTER_DEG] [WOBBLE_BEATS]
#
# For every tempo 70..180 BPM (step 10) x 30/40/60/120 fps x SEEDS seeds (default 1): a synthetic
# dance of 4 phrases, count 0 at 2 s (dancecut synth, noise as given: default jitter 1 deg, wobble
# 0.05 beat), then `segment --bpm B --start 2` (given) and `segment` (estimated). Scores, boundary
# times against the truth's, one-to-one within 1/4 of the true beat, first and last count left out:
#   given F1, estimated F1, and agree = the estimated boundaries' F1 against the given ones.
# A row is marked when the estimate loses more than 0.05 of F1 against the given tempo.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dc=${1:-$here/build/dancecut}
seeds=${2:-1}
jitter=${3:-1}
wobble=${4:-0.05}
[[ -x "$dc" ]] || { echo "est_vs_given.sh: no dancecut binary at $dc (build first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows="$work/rows.txt"
: > "$rows"
for fps in 30 40 60 120; do
  for bpm in 70 80 90 100 110 120 130 140 150 160 170 180; do
    for ((k = 0; k < seeds; ++k)); do
      seed=$(( (bpm + fps + 11 * k) % 97 + 1 ))
      d="$work/d_${bpm}_${fps}_${seed}"
      "$dc" synth -q -o "$d.bvh" --bpm "$bpm" --fps "$fps" --phrases 4 --seed "$seed" \
        --jitter "$jitter" --wobble "$wobble" --start 2 --truth-times "$d.times.txt"
      "$dc" segment "$d.bvh" --bpm "$bpm" --start 2 --format json -o "$d.given.json"
      "$dc" segment "$d.bvh" --format json -o "$d.est.json"
      echo "$bpm $fps $seed $d" >> "$rows"
    done
  done
done
python3 - "$rows" <<'PY'
import json, sys

def f1(pred, truth, tol):
    # one-to-one greedy matching by nearest distance within tol (both lists sorted)
    pairs = sorted((abs(p - t), i, j) for i, p in enumerate(pred) for j, t in enumerate(truth) if abs(p - t) <= tol)
    used_p, used_t, hits = set(), set(), 0
    for _, i, j in pairs:
        if i in used_p or j in used_t:
            continue
        used_p.add(i); used_t.add(j); hits += 1
    if not pred and not truth:
        return 1.0
    p = hits / len(pred) if pred else 0.0
    r = hits / len(truth) if truth else 0.0
    return 0.0 if p + r == 0 else 2 * p * r / (p + r)

def inner(times, lo, hi, tol):
    return [t for t in times if lo + tol < t < hi - tol]

print("| BPM | fps | seed | est BPM | given F1 | estimated F1 | agree F1 | |")
print("|---|---|---|---|---|---|---|---|")
n = worse = 0
sg = se = sa = 0.0
for line in open(sys.argv[1]):
    bpm, fps, seed, d = line.split()
    beat = 60.0 / float(bpm)
    tol = beat / 4
    truth = [float(x.split("#")[0].strip().rstrip("s")) for x in open(d + ".times.txt") if x.split("#")[0].strip()]
    lo, hi = min(truth), max(truth)  # first and last count: every segmentation has them
    truth = inner(truth, lo, hi, tol)
    g = json.load(open(d + ".given.json"))
    e = json.load(open(d + ".est.json"))
    gt = inner([b["time_s"] for b in g["boundaries"]], lo, hi, tol)
    et = inner([b["time_s"] for b in e["boundaries"]], lo, hi, tol)
    fg, fe, fa = f1(gt, truth, tol), f1(et, truth, tol), f1(et, gt, tol)
    mark = "LOSS" if fe < fg - 0.05 else ""
    n += 1; worse += mark != ""; sg += fg; se += fe; sa += fa
    print(f"| {bpm} | {fps} | {seed} | {e['tempo']['bpm']:.2f} | {fg:.3f} | {fe:.3f} | {fa:.3f} | {mark} |")
print()
print(f"Summary over {n} dances: mean F1 given {sg / n:.3f}, estimated {se / n:.3f}; "
      f"estimated vs given agreement {sa / n:.3f}; estimate loses > 0.05 F1 on {worse} of {n}")
PY
