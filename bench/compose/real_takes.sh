#!/usr/bin/env bash
# bench/compose/real_takes.sh: docs/compose.md's "Seams on real takes" table.
# Real captures never used to choose compose's settings: the Bandai Namco take (one dancer, 30 fps)
# and the four CMU modern-dance takes of subject 05 (120 fps, composed together; no clear beat, so
# their tempo is low-confidence and `dancecut tempo` is not expected to recover the target). Each
# is composed to 64 counts at 110 and 124 BPM from 1 s, seeds 1-3 (the takes on their estimated
# grids); each dance is scored with `dancecut score --bpm B --start 1 --joins` (the plan's join
# times) and its tempo read by `dancecut tempo` from the motion alone. The sources are scored on
# their estimated beats with their own unit starts (`dancecut segment`) as the joins.
# usage: bench/compose/real_takes.sh DANCECUT OUTDIR [extra compose options...]
#   BANDAI=the Bandai Namco take (default ../shared/data/bandai_namco/dataset-1_dance-short_normal_001.bvh
#   from the repository), CMU=folder of 05_02.bvh 05_06.bvh 05_12.bvh 05_18.bvh (default
#   ../shared/data/cmu_dance). A set whose files are absent is skipped with a note. Needs
#   /usr/bin/python3. The data is not redistributable (Bandai Namco: CC BY-NC): nothing of OUTDIR
#   goes into the repository.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
D=$1; W=$2; shift 2
BANDAI=${BANDAI:-$here/../../../shared/data/bandai_namco/dataset-1_dance-short_normal_001.bvh}
CMU=${CMU:-$here/../../../shared/data/cmu_dance}
mkdir -p "$W"
joins_of_plan() {
  /usr/bin/python3 -c "import json,sys;print('\n'.join(map(str,json.load(open(sys.argv[1]))['join_times_s'])))" "$1"
}
unit_starts() {  # the take's own unit starts after the first, from `dancecut segment`
  "$D" segment "$1" --format json 2> /dev/null |
    /usr/bin/python3 -c "import json,sys;print('\n'.join(str(s['start_s']) for s in json.load(sys.stdin)['segments'][1:]))"
}
run_set() {  # NAME TAKE...
  local name=$1; shift
  local k=0
  for t in "$@"; do
    k=$((k + 1))
    unit_starts "$t" > "$W/$name-src$k-joins.txt"
    "$D" score "$t" --joins "$W/$name-src$k-joins.txt" --format json > "$W/$name-src$k.json" 2> /dev/null
  done
  for bpm in 110 124; do
    for seed in 1 2 3; do
      local o="$W/$name$bpm-$seed"
      "$D" compose "$@" --target-bpm $bpm --counts 64 --target-start 1 --seed $seed -o "$o.bvh" --plan "$o.plan.json" \
        -q "${extra[@]}" 2> "$o.err" || { echo "real_takes.sh: compose failed ($o): $(cat "$o.err")" >&2; exit 1; }
      joins_of_plan "$o.plan.json" > "$o.joins.txt"
      "$D" score "$o.bvh" --bpm $bpm --start 1 --joins "$o.joins.txt" --format json > "$o.score.json"
      "$D" tempo "$o.bvh" --format json > "$o.tempo.json" 2> /dev/null || true
    done
  done
  /usr/bin/python3 - "$W" "$name" "$@" << 'PY'
import json, os, sys
W, name, takes = sys.argv[1], sys.argv[2], sys.argv[3:]
def cells(s):
    return (s['beat_align_score'], s['toe_slide_leg_per_s'], s['physical_foot_contact_leg2_per_s2'],
            s['seam_jerk_ratio'])
src = [cells(json.load(open(f"{W}/{name}-src{k}.json"))) for k in range(1, len(takes) + 1)]
label = " / ".join(os.path.basename(t) for t in takes)
j = lambda i, f: " / ".join(f % x[i] for x in src)
print(f"| {name} sources ({label}; estimated beats, own unit starts) | {j(0, '%.3f')} | {j(1, '%.3f')} | "
      f"{j(2, '%.3f')} | {j(3, '%.2f')} | |")
for bpm in (110, 124):
    rows, tempo = [], []
    for seed in (1, 2, 3):
        rows.append(cells(json.load(open(f"{W}/{name}{bpm}-{seed}.score.json"))))
        try:
            t = json.load(open(f"{W}/{name}{bpm}-{seed}.tempo.json"))
            tempo.append((t['bpm'], (t['count0_s'] - 1.0) / (60.0 / bpm)))
        except Exception:
            tempo.append((float('nan'), float('nan')))
    ok = sum(1 for b, c in tempo if abs(b - bpm) <= 1 and abs(c) <= 0.25)
    per = lambda i, f: " / ".join(f % r[i] for r in rows)
    print(f"| {name} compose {bpm} BPM, seeds 1 / 2 / 3 | {per(0, '%.3f')} | {per(1, '%.3f')} | {per(2, '%.3f')} | "
          f"{per(3, '%.2f')} | {ok} / 3 ({', '.join('%.1f' % b for b, _ in tempo)}) |")
PY
}
extra=("$@")
echo "| dance | Beat Align | toe slide leg/s | PFC leg²/s² | seam ratio | tempo ok (BPM read) |"
echo "|---|---|---|---|---|---|"
if [[ -f $BANDAI ]]; then
  run_set bandai "$BANDAI"
else
  echo "(skipped: no Bandai Namco take at $BANDAI; set BANDAI=)" >&2
fi
cmu=("$CMU/05_02.bvh" "$CMU/05_06.bvh" "$CMU/05_12.bvh" "$CMU/05_18.bvh")
if [[ -f ${cmu[0]} && -f ${cmu[1]} && -f ${cmu[2]} && -f ${cmu[3]} ]]; then
  run_set cmu "${cmu[@]}"
else
  echo "(skipped: the CMU takes 05_02, 05_06, 05_12, 05_18 are not all in $CMU; set CMU=)" >&2
fi
