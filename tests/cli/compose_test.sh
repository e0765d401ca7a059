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
