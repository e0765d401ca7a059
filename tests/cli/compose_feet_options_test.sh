#!/usr/bin/env bash
# dancecut compose's feet options reach the plan's parameters (and score's --no-takeoff-on-lift its own): --contact-ease (beats, 0..2),
# --no-keep-slide-speed, --no-takeoff-on-lift, and their defaults (0.25 beat, on, on; rhythm_weight
# 0.01); a --contact-ease out of range or not a number is refused naming the option and its range,
# exit 2, nothing written.
source "$(dirname "$0")/lib.sh" "$@"
command -v python3 > /dev/null || { echo "skip: python3 absent (plan checks)"; exit 77; }
cd "$TMP" || exit 1
"$DC" synth -q -o t.bvh --phrases 2 --bpm 120 --fps 60 --start 1.5 --seed 3 || { fail "synth"; finish; }
param() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['parameters'][sys.argv[2]])" "$@"; }
base=(t.bvh --bpm 120 --start 1.5 --target-bpm 100 --counts 16 -q)

if expect_exit 0 "$DC" compose "${base[@]}" -o d.bvh --plan d.json; then
  [ "$(param d.json contact_ease_beats)" = 0.25 ] && [ "$(param d.json keep_slide_speed)" = True ] \
    && [ "$(param d.json takeoff_on_lift)" = True ] && [ "$(param d.json rhythm_weight)" = 0.01 ] \
    && pass "defaults in the plan: ease 0.25 beat, slides at the take's speed, take-off on lift, rhythm weight 0.01" \
    || fail "defaults: $(python3 -c "import json; print(json.load(open('d.json'))['parameters'])")"
fi
if expect_exit 0 "$DC" compose "${base[@]}" -o o.bvh --plan o.json --contact-ease 0.5 --no-keep-slide-speed --no-takeoff-on-lift; then
  [ "$(param o.json contact_ease_beats)" = 0.5 ] && [ "$(param o.json keep_slide_speed)" = False ] \
    && [ "$(param o.json takeoff_on_lift)" = False ] && pass "the flags reach the plan's parameters" \
    || fail "flags: $(python3 -c "import json; print(json.load(open('o.json'))['parameters'])")"
  cmp -s d.bvh o.bvh && fail "the flags changed nothing in the dance" || pass "the flags change the dance"
fi
expect_exit 0 "$DC" compose "${base[@]}" -o z.bvh --contact-ease 0 && pass "--contact-ease 0 (off) is accepted" || fail "--contact-ease 0"
for bad in 2.5 -0.1 abc; do
  expect_exit 2 "$DC" compose "${base[@]}" -o bad.bvh --plan bad.json --contact-ease "$bad" \
    && grep -q -- "--contact-ease" "$TMP/err" && grep -q "from 0 to 2 beats" "$TMP/err" && [ ! -e bad.bvh ] && [ ! -e bad.json ] \
    && pass "--contact-ease $bad refused, its range named, nothing written" || fail "--contact-ease $bad: $(cat "$TMP/err")"
done
# dancecut score scores the contacts the same way (take-off on lift) unless told otherwise; the
# parameter says which, and the paper's rules alone read a slowed step's swing as planted.
if expect_exit 0 "$DC" score d.bvh --bpm 100 --start 1 --format json -o s.json \
  && expect_exit 0 "$DC" score d.bvh --bpm 100 --start 1 --format json -o p.json --no-takeoff-on-lift; then
  [ "$(param s.json takeoff_on_lift)" = True ] && [ "$(param p.json takeoff_on_lift)" = False ] \
    && pass "score: take-off on lift by default, --no-takeoff-on-lift in its parameters" \
    || fail "score parameters: $(param s.json takeoff_on_lift) / $(param p.json takeoff_on_lift)"
fi
# --velocity-weight (the join cost's velocity term, s^2) reaches the plan; out of range refused.
if expect_exit 0 "$DC" compose "${base[@]}" -o v.bvh --plan v.json --velocity-weight 0.01; then
  [ "$(param v.json velocity_weight_s2)" = 0.01 ] && [ "$(param d.json velocity_weight_s2)" = 0.0 ] \
    && pass "--velocity-weight reaches the plan (default 0)" || fail "velocity_weight_s2: $(param v.json velocity_weight_s2)"
fi
expect_exit 2 "$DC" compose "${base[@]}" -o bad.bvh --velocity-weight -1 && [ ! -e bad.bvh ] \
  && pass "--velocity-weight -1 refused, nothing written" || fail "--velocity-weight -1: $(cat "$TMP/err")"
finish
