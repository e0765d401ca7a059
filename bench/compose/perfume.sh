#!/usr/bin/env bash
# bench/compose/perfume.sh: docs/compose.md's Perfume table ("Motion beats on the Perfume takes").
# The three Perfume takes (not in the repository) composed to 64 counts at 110 and 124 BPM from
# 1 s, seeds 1-6; each dance scored by `dancecut score` against the target's counts (the plan's
# join times as joins) and its tempo read by `dancecut tempo` from the motion alone.
# usage: bench/compose/perfume.sh DANCECUT OUTDIR [extra compose options...]
#   PERFUME=folder of aachan.bvh, kashiyuka.bvh, nocchi.bvh (default ../shared/data/perfume from
#   the repository); TAKE_TEMPO=the takes' tempo options (default "--bpm 130 --start 2.8", the
#   hand-set grid; " " to estimate each take's); COMPOSE_BENCH=path of compose_bench also prints each
#   tempo's toe slide of the dances' units as danced in their takes (the plans' source frames, the
#   score's contacts: `compose_bench toeslide`) beside the dances'. Needs /usr/bin/python3.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
D=$1; W=$2; shift 2
P=${PERFUME:-$here/../../../shared/data/perfume}
mkdir -p "$W"
BPMS=${BPMS:-110 124}
SEEDS=${SEEDS:-1 2 3 4 5 6}
for bpm in $BPMS; do
  for seed in $SEEDS; do
    # shellcheck disable=SC2086
    "$D" compose "$P/aachan.bvh" "$P/kashiyuka.bvh" "$P/nocchi.bvh" ${TAKE_TEMPO---bpm 130 --start 2.8} \
      --target-bpm $bpm --counts 64 --target-start 1 --seed $seed -o "$W/pc$bpm-$seed.bvh" \
      --plan "$W/pc$bpm-$seed.json" -q "$@"
    /usr/bin/python3 -c "import json,sys;print('\n'.join(map(str,json.load(open(sys.argv[1]))['join_times_s'])))" \
      "$W/pc$bpm-$seed.json" > "$W/j$bpm-$seed.txt"
    "$D" score "$W/pc$bpm-$seed.bvh" --bpm $bpm --start 1 --joins "$W/j$bpm-$seed.txt" --format json > "$W/s$bpm-$seed.json"
    "$D" tempo "$W/pc$bpm-$seed.bvh" --format json > "$W/t$bpm-$seed.json" 2> /dev/null || true
  done
done
/usr/bin/python3 - "$W" "$BPMS" "$SEEDS" <<'PY'
import json, os, sys
W = sys.argv[1]
seeds = [int(x) for x in sys.argv[3].split()]
n = len(seeds)
for bpm in [int(x) for x in sys.argv[2].split()]:
    s = [json.load(open(f"{W}/s{bpm}-{k}.json")) for k in seeds]
    t = []
    for k in seeds:
        try:
            j = json.load(open(f"{W}/t{bpm}-{k}.json"))
            t.append((j['bpm'], (j['count0_s'] - 1.0) / (60.0 / bpm)))
        except Exception:
            t.append((float('nan'), float('nan')))
    col = lambda key: [x[key] for x in s]
    ba, seam = col('beat_align_score'), col('seam_jerk_ratio')
    slide, pfc = col('toe_slide_leg_per_s'), col('physical_foot_contact_leg2_per_s2')
    ok = sum(1 for b, c in t if abs(b - bpm) <= 1 and abs(c) <= 0.25)
    bpm_ok = sum(1 for b, c in t if abs(b - bpm) <= 1)
    print(f"{bpm} BPM: Beat Align {sum(ba)/n:.3f} (lowest {min(ba):.3f}) | seam {sum(seam)/n:.2f} (largest {max(seam):.2f})"
          f" | toe slide {sum(slide)/n:.3f} (largest {max(slide):.3f}) | PFC {sum(pfc)/n:.4f}"
          f" | tempo within 1 BPM {bpm_ok}/{n}, and count 0 within 1/4 beat {ok}/{n}")
    print("  tempo (count 0, beats from the target's):", " ".join(f"{b:.2f}({c:+.2f})" for b, c in t))
    print("  Beat Align:", " ".join(f"{x:.3f}" for x in ba), "| seam:", " ".join(f"{x:.2f}" for x in seam))
PY
if [[ -n ${COMPOSE_BENCH:-} ]]; then
  /usr/bin/python3 - "$W" "$BPMS" "$SEEDS" "$COMPOSE_BENCH" <<'PY'
import json, subprocess, sys
W, bpms, seeds, cb = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4]
cache = {}
def slide(f, a=0, b=10**9):  # (sum of planted toe speeds, planted frames)
    if (f, a, b) not in cache:
        o = subprocess.run([cb, 'toeslide', f, str(a), str(b)], capture_output=True, text=True, check=True).stdout.split()
        cache[(f, a, b)] = (float(o[0]), int(o[1]))
    return cache[(f, a, b)]
for bpm in bpms:
    units, dances = [], []
    for k in seeds:
        s = n = 0.0
        for slot in json.load(open(f"{W}/pc{bpm}-{k}.json"))['slots']:
            x, y = slide(slot['take'], *slot['source_frames'])
            s, n = s + x, n + y
        units.append(s / n)
        d = slide(f"{W}/pc{bpm}-{k}.bvh")
        dances.append(d[0] / d[1])
    u, c = sum(units) / len(units), sum(dances) / len(dances)
    print(f"{bpm} BPM: toe slide {c:.3f}, its units as danced in their takes {u:.3f} ({100 * (c / u - 1):+.0f} %)")
PY
fi
