#!/usr/bin/env bash
# Headers and channels that lie (issue 11): a wrong frame rate warned about and fixed with --fps on
# any command; odd channels and line endings stated by info; --bpm without --start keeps the tempo.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib.sh"
EX="$SRC/examples/data/cmu_05_02.bvh"
have_python=0; command -v python3 > /dev/null && have_python=1
json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
near() { python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) <= float(sys.argv[3]) else 1)" "$@"; }

# The example at its own 120 fps: no warning.
if expect_exit 0 "$DC" info "$EX"; then
  grep -q "probably wrong" "$TMP/out" "$TMP/err" && fail "the example's frame rate is called wrong: $(cat "$TMP/err")"
  grep -q "speeds        feet" "$TMP/out" && pass "speeds reported" || fail "no speeds line: $(cat "$TMP/out")"
fi
# The same frames declared at 480 fps (feet 5.6 body heights/s, over the 4.5 limit; the centre
# falls at 3.9 g, over 1.8): warned on stderr, in info and with the way out.
sed 's/^Frame Time: .*/Frame Time: 0.00208333/' "$EX" > "$TMP/fast.bvh"
if expect_exit 0 "$DC" info "$TMP/fast.bvh"; then
  grep -q "probably wrong" "$TMP/err" && grep -q -- "--fps" "$TMP/err" && pass "wrong frame rate warned on stderr" \
    || fail "no frame-rate warning: $(cat "$TMP/err")"
  grep -q "WARNING" "$TMP/out" && pass "info shows the warning" || fail "info does not show the warning"
fi
if [ $have_python = 1 ] && expect_exit 0 "$DC" info --json "$TMP/fast.bvh"; then
  [ "$(json "$TMP/out" "d['frame_rate']['suspicious']")" = True ] && pass "info --json: suspicious" || fail "frame_rate: $(json "$TMP/out" "d['frame_rate']")"
  # Half the header's rate is offered (both measures are inside their limits there: feet 2.8,
  # fall 1.0 g), the commonest mistake being a doubled rate.
  near "$(json "$TMP/out" "d['frame_rate']['likely_fps']")" 240 1e-9 && pass "likely 240 fps" || fail "likely fps $(json "$TMP/out" "d['frame_rate']['likely_fps']")"
  [ "$(json "$TMP/out" "d['frame_rate']['centre_fall_p99_g'] > d['frame_rate']['centre_fall_limit_g']")" = True ] \
    && pass "the centre falls faster than the limit" || fail "fall: $(json "$TMP/out" "d['frame_rate']")"
fi
# --fps fixes it, before or after the subcommand, and reaches the JSON.
if [ $have_python = 1 ] && expect_exit 0 "$DC" info --json "$TMP/fast.bvh" --fps 120; then
  near "$(json "$TMP/out" "d['fps']")" 120 1e-9 && [ "$(json "$TMP/out" "d['frame_rate']['source']")" = --fps ] \
    && pass "--fps after the subcommand" || fail "--fps: $(json "$TMP/out" "d['frame_rate']")"
  grep -q "probably wrong" "$TMP/err" && fail "warning despite --fps"
fi
if [ $have_python = 1 ] && expect_exit 0 "$DC" --fps 120 info --json "$TMP/fast.bvh"; then
  near "$(json "$TMP/out" "d['duration_s']")" "$(json "$TMP/out" "(d['frames'] - 1) / 120")" 1e-9 && pass "--fps before the subcommand" \
    || fail "--fps before: duration $(json "$TMP/out" "d['duration_s']")"
fi
expect_exit 2 "$DC" info --fps 0 "$EX" && pass "--fps 0 refused"
expect_exit 2 "$DC" info --fps -5 "$EX" && pass "--fps < 0 refused"
# trim writes the overridden frame time.
if expect_exit 0 "$DC" trim "$TMP/fast.bvh" --fps 120 --from-frame 0 --to-frame 10 -o "$TMP/t.bvh"; then
  grep -Eq "^Frame Time: 0\.00833" "$TMP/t.bvh" && pass "trim keeps --fps" || fail "trim frame time: $(grep "Frame Time" "$TMP/t.bvh")"
fi
# segment warns in its JSON (the take lasts 3.1 s at the header's rate: count 0 at 0.5 s).
if [ $have_python = 1 ] && expect_exit 0 "$DC" segment "$TMP/fast.bvh" --bpm 130 --start 0.5 --format json -o "$TMP/s.json"; then
  python3 -c "import json,sys; w=json.load(open(sys.argv[1]))['input'].get('warnings', []); sys.exit(0 if any('probably wrong' in x for x in w) else 1)" "$TMP/s.json" \
    && pass "segment JSON carries the warning" || fail "segment JSON: no warning"
fi

# Odd channels and line endings, stated by info.
printf 'HIERARCHY\r\nROOT hip\r\n{\r\n OFFSET 0 0 0\r\n CHANNELS 3 Zrotation Xrotation Yrotation\r\n JOINT chest\r\n {\r\n  OFFSET 0 30 0\r\n  CHANNELS 3 Zrotation Xrotation Yrotation\r\n  JOINT head\r\n  {\r\n   OFFSET 0 30 0\r\n   CHANNELS 3 Zrotation Xrotation Yrotation\r\n  }\r\n }\r\n}\r\nMOTION\r\nFrames: 2\r\nFrame Time: 0.04\r\n0 0 0 0 0 0 0 0 0\r\n10 0 0 0 0 0 0 0 0\r\n' > "$TMP/pirouette.bvh"
if expect_exit 0 "$DC" info "$TMP/pirouette.bvh"; then
  grep -q "CRLF" "$TMP/out" && grep -q "rotation channels only" "$TMP/out" && grep -q "no End Site" "$TMP/out" \
    && pass "CRLF, rotation-only root, leaf joint stated" || fail "assumptions: $(grep assumes "$TMP/out")"
fi
if expect_exit 0 "$DC" info "$SRC/tests/unit/data/custom_zup_inch.bvh"; then
  grep -q "up axis z and unit inch" "$TMP/out" && pass "Z up in inches stated" || fail "Z-up assumption: $(grep assumes "$TMP/out")"
fi
if [ -n "$SHARED" ] && [ -e "$SHARED/bandai_namco/dataset-1_dance-short_normal_001.bvh" ] && [ $have_python = 1 ]; then
  if expect_exit 0 "$DC" info --json "$SHARED/bandai_namco/dataset-1_dance-short_normal_001.bvh"; then
    # 22 joints carry 6 channels: the ground root (the take's translation, not checked), Hips
    # (animated: the body's own motion over the root) and 20 that repeat their OFFSET.
    [ "$(json "$TMP/out" "sum(1 for p in d['position_channels'] if p['holds'] == 'offset_copy')")" = 20 ] \
      && [ "$(json "$TMP/out" "[p['joint'] for p in d['position_channels'] if p['holds'] != 'offset_copy']")" = "['Hips']" ] \
      && pass "Bandai Namco: 20 joints repeat their OFFSET, Hips is animated" || fail "position channels: $(json "$TMP/out" "d['position_channels']")"
  fi
fi

# --bpm without --start keeps the tempo given (the start is estimated).
if [ $have_python = 1 ] && expect_exit 0 "$DC" tempo "$EX" --bpm 130 --format json -o "$TMP/t.json"; then
  near "$(json "$TMP/t.json" "d['bpm']")" 130 1e-6 && pass "tempo --bpm 130 keeps 130" || fail "tempo --bpm 130 gave $(json "$TMP/t.json" "d['bpm']")"
fi
if [ $have_python = 1 ] && expect_exit 0 "$DC" segment "$EX" --bpm 130 --format json -o "$TMP/g.json"; then
  near "$(json "$TMP/g.json" "d['tempo']['mean_bpm']")" 130 0.05 && pass "segment --bpm 130: mean 130" \
    || fail "segment --bpm 130: mean_bpm $(json "$TMP/g.json" "d['tempo']['mean_bpm']")"
fi
# An unsure tempo says so, with what to do.
if expect_exit 0 "$DC" tempo "$EX"; then
  if grep -q "unsure" "$TMP/err"; then
    grep -q -- "--bpm" "$TMP/err" && grep -q -- "--audio" "$TMP/err" && pass "unsure tempo: says what to do" || fail "unsure message: $(cat "$TMP/err")"
  else
    echo "note: the example's tempo is not unsure here: $(head -1 "$TMP/out")"
  fi
fi
finish
