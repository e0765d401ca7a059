#!/bin/bash
# Motion tempo on real takes time-stretched to other tempi: every take of known tempo is played
# faster or slower by dividing its BVH "Frame Time" by (target BPM / take BPM) (the frames are
# kept, so the frame rate scales with the tempo), then `dancecut tempo --format json` reads it.
# The truth is the take's tempo times the stretch. Two binaries run side by side (old, then new,
# per file) so that both see the same files and the same machine load.
#
#   bench/tempo/stretch_takes.sh NEW_DANCECUT [OLD_DANCECUT] [BPM list] [TAKE ...]
#
# BPM list: comma-separated targets (default 90,100,110,120,130,140,150,155,160,165,170).
# TAKE: NAME=PATH@BPM (default: the Perfume trio and the Bandai Namco dance-short take from
# ../shared/data, all at 130 BPM; see docs/tempo.md for where that tempo comes from).
# Prints one markdown row per take and target: estimated BPM and error (%) of each binary, and a
# summary per binary: within 2 % (octave right), within 0.5 %, mean |error| of those within 2 %.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
NEW=${1:?usage: stretch_takes.sh NEW_DANCECUT [OLD_DANCECUT] [BPM list] [TAKE ...]}
OLD=${2:-}
TARGETS=${3:-90,100,110,120,130,140,150,155,160,165,170}
shift $(($# >= 3 ? 3 : $#))
DATA=$SRC/../shared/data
TAKES=("$@")
if [ ${#TAKES[@]} -eq 0 ]; then
  TAKES=("aachan=$DATA/perfume/aachan.bvh@130" "kashiyuka=$DATA/perfume/kashiyuka.bvh@130"
    "nocchi=$DATA/perfume/nocchi.bvh@130" "bandai=$DATA/bandai_namco/dataset-1_dance-short_normal_001.bvh@130")
fi
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
ROWS=$WORK/rows.txt
: > "$ROWS"
for take in "${TAKES[@]}"; do
  name=${take%%=*}
  rest=${take#*=}
  path=${rest%@*}
  bpm=${rest##*@}
  [ -r "$path" ] || { echo "stretch_takes.sh: cannot read $path (skipped)" >&2; continue; }
  for target in ${TARGETS//,/ }; do
    f="$WORK/${name}_$target.bvh"
    awk -v s="$(awk -v a="$target" -v b="$bpm" 'BEGIN{printf "%.12f", a / b}')" \
      '{ sub(/\r$/, "") } !done && /^[ \t]*Frame Time:/ { printf "Frame Time: %.12f\n", $3 / s; done = 1; next } { print }' \
      "$path" > "$f"
    new_bpm=$("$NEW" tempo "$f" --format json 2> /dev/null | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["bpm"])' || echo nan)
    old_bpm=nan
    if [ -n "$OLD" ]; then
      old_bpm=$("$OLD" tempo "$f" --format json 2> /dev/null | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["bpm"])' || echo nan)
    fi
    echo "$name $target $old_bpm $new_bpm" >> "$ROWS"
    rm -f "$f"
  done
done
/usr/bin/python3 - "$ROWS" "${OLD:+yes}" <<'PY'
import math, sys
rows = [l.split() for l in open(sys.argv[1])]
have_old = len(sys.argv) > 2 and sys.argv[2] == "yes"
print("| take | true BPM | old BPM | old error % | new BPM | new error % |" if have_old else "| take | true BPM | BPM | error % |")
print("|---|---|---|---|---|---|" if have_old else "|---|---|---|---|")
err = {"old": [], "new": []}
for name, target, old, new in rows:
    t = float(target)
    cells = [name, target]
    for key, v in (("old", old), ("new", new)):
        if key == "old" and not have_old:
            continue
        b = float(v)
        e = (b / t - 1.0) * 100.0 if not math.isnan(b) else float("nan")
        err[key].append(e)
        cells += [f"{b:.2f}", f"{e:+.2f}" + ("" if abs(e) <= 2.0 else " **x**")]
    print("| " + " | ".join(cells) + " |")
print()
for key in (("old", "new") if have_old else ("new",)):
    es = err[key]
    ok = [abs(e) for e in es if abs(e) <= 2.0]
    fine = sum(1 for e in es if abs(e) <= 0.5)
    mean = sum(ok) / len(ok) if ok else float("nan")
    print(f"{key}: within 2 % on {len(ok)} of {len(es)}, within 0.5 % on {fine}, mean |error| of those within 2 %: {mean:.2f} %")
PY
