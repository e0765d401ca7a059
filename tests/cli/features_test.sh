#!/usr/bin/env bash
# dancecut features --csv: every signal column, one row per frame, counts with a tempo.
. "$(dirname "$0")/lib.sh"
"$DC" synth -q -o "$TMP/d.bvh" --seed 2 --bpm 120 --fps 40 --start 1.5 --phrases 2 || { fail "synth"; finish; }
frames=$(awk '/^Frames:/{print $2}' "$TMP/d.bvh")
expect_exit 0 "$DC" features "$TMP/d.bvh" --csv -o "$TMP/f.csv" && pass "features"
head -1 "$TMP/f.csv" > "$TMP/h"
for c in frame time_s analysed left_elbow_deg right_elbow_deg elbow_diff_deg symmetric_raw symmetric \
         left_toe_speed_leg_per_s left_toe_accel_leg_per_s2 left_toe_height_leg left_contact left_landing \
         right_toe_speed_leg_per_s right_toe_accel_leg_per_s2 right_toe_height_leg right_contact right_landing \
         weight_effort_rad_per_s weight_effort_smooth_rad_per_s effort_minimum symmetry_switch left_takeoff right_takeoff; do
  tr ',' '\n' < "$TMP/h" | grep -qx "$c" || fail "column $c missing"
done
pass "columns"
[ "$(($(wc -l < "$TMP/f.csv") - 1))" -eq "$frames" ] && pass "one row per frame" || fail "rows != $frames frames"
# Frame 0 is the T-pose: not analysed, signals empty; every row has as many fields as the header.
awk -F, 'NR==1{n=NF} NR>1 && NF!=n {bad=1} NR==2 && ($3!=0 || $4!="") {bad=1} END{exit bad}' "$TMP/f.csv" \
  && pass "reference pose row and field counts" || fail "reference pose row / field counts"
# Landings exist and sit on planted frames.
awk -F, 'NR>1 && $13==1 && $12!=1 {bad=1} NR>1 && $13==1 {n++} END{exit (bad || n==0)}' "$TMP/f.csv" \
  && pass "left landings are planted" || fail "left landings"
# With a tempo: count and label columns, count 8 labelled 2.1.
expect_exit 0 "$DC" features "$TMP/d.bvh" --csv --bpm 120 --start 1.5 -o "$TMP/g.csv" \
  && awk -F, 'NR>1 && $3==8 && $4=="2.1" {ok=1} END{exit !ok}' "$TMP/g.csv" && pass "counts with --bpm" || fail "counts"
# With a tempo: the pose-trajectory cues on count frames only (blank elsewhere), in leg lengths,
# somewhere above zero (the synthetic dance changes figure inside its phrases).
head -1 "$TMP/g.csv" | tr ',' '\n' | grep -qx arm_shape_change_leg && pass "arm_shape column" || fail "arm_shape column"
awk -F, 'NR==1{for(i=1;i<=NF;i++) if($i=="arm_shape_change_leg") a=i; n=NF}
         NR>1 && NF!=n {bad=1}
         NR>1 && $3=="" && $a!="" {bad=1}
         NR>1 && $3!="" && $a>0.2 {hi=1}
         END{exit (bad || !hi)}' "$TMP/g.csv" && pass "arm_shape on counts" || fail "arm_shape on counts"
expect_exit 2 "$DC" features "$TMP/d.bvh" --csv --symmetry-threshold -5 && grep -q "symmetry" "$TMP/err" && pass "bad threshold"
expect_exit 2 "$DC" features "$TMP/nope.bvh" --csv && pass "missing file"
finish
