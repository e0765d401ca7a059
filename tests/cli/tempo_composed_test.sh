#!/bin/bash
# dancecut tempo on dances composed from the Perfume takes (issue 14: the target tempo within
# 1 BPM, count 0 within 1/4 beat). Five of the tuning dances of docs/tempo.md ("Composed dances"),
# which the summed salience alone read at 0.8x the target (or the feet doubled to 167 BPM); a floor
# of 4 of 5 so that a change in compose's choices does not fail it on one dance. Needs the shared
# Perfume takes (skips without them).
source "$(dirname "$0")/lib.sh"
need_shared perfume/aachan.bvh
P=$SHARED/perfume
ok=0
for case in 110:1 110:2 124:2 100:8 116:9; do
  bpm=${case%:*} seed=${case#*:}
  if ! expect_exit 0 "$DC" compose "$P/aachan.bvh" "$P/kashiyuka.bvh" "$P/nocchi.bvh" --bpm 130 --start 2.8 \
    --target-bpm "$bpm" --counts 64 --target-start 1 --seed "$seed" -o "$TMP/c.bvh" -q; then
    fail "compose at $bpm BPM, seed $seed"
    continue
  fi
  expect_exit 0 "$DC" tempo "$TMP/c.bvh" --format json -o "$TMP/t.json" || { fail "tempo at $bpm BPM, seed $seed"; continue; }
  read -r got c0 < <(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['bpm'], (d['count0_s'] - 1.0) * float(sys.argv[2]) / 60.0)" "$TMP/t.json" "$bpm")
  if python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) <= 1 and abs(float(sys.argv[3])) <= 0.25 else 1)" "$got" "$bpm" "$c0"; then
    ok=$((ok + 1))
  else
    echo "note: $bpm BPM seed $seed read $got BPM, count 0 $c0 beats off"
  fi
done
[ "$ok" -ge 4 ] && pass "composed dances: $ok of 5 at the target tempo and count 0" || fail "composed dances: only $ok of 5 at the target tempo and count 0"
finish
