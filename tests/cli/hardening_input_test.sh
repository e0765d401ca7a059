#!/usr/bin/env bash
# Issue 10, input side: every bad value a user or a file can give is refused where it is read,
# with a message naming the option or FILE:LINE:COL and the accepted range, exit 2; nothing hangs,
# allocates without bound or writes memory that was never set. Fixtures are made from the shipped
# example (CMU 05_02: MOTION at line 185, Frames 186, Frame Time 187, rows from 188, 96 channels).
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib.sh"
EX="$SRC/examples/data/cmu_05_02.bvh"
[ "$(sed -n 185p "$EX")" = MOTION ] || { echo "the example file changed; update this test" >&2; exit 1; }

# refused WANT_IN_STDERR cmd...: exit 2, the phrase in the message, nothing on stdout.
refused() {
  local want=$1; shift
  if expect_exit 2 timeout 60 "$@"; then
    if ! grep -Fq -- "$want" "$TMP/err"; then fail "$*: want '$want' in: $(head -c 300 "$TMP/err")"; return 1; fi
    pass "$(echo "$*" | sed "s|$TMP/||g; s|$DC|dancecut|") -> $(head -c 150 "$TMP/err")"
  fi
}

# Item 1: a value whose fixed text is longer than any buffer: every CSV cell a number or empty.
sed '188s/^\([^ ]*\) [^ ]*/\1 1e70/' "$EX" > "$TMP/big.bvh"
if expect_exit 0 "$DC" features "$TMP/big.bvh" --csv -o "$TMP/big.csv"; then
  if [ "$(tr -d '\000' < "$TMP/big.csv" | wc -c)" -ne "$(wc -c < "$TMP/big.csv")" ]; then
    fail "features --csv wrote NUL bytes for a 1e70 value"
  elif ! tail -n +2 "$TMP/big.csv" | awk -F, '{for (i = 1; i <= NF; i++) if ($i !~ /^(-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?)?$/) {print NR": "$i; exit 1}}'; then
    fail "features --csv has a cell that is neither a number nor empty"
  else
    pass "features --csv with a 1e70 value: every cell a number or empty"
  fi
fi

# Item 2: Frame Time outside 1/2000 .. 2 s, refused at its line and column, with the range.
for ft in 1e300 1000000 1e-9 0.0004 2.5; do
  sed "187s/.0083333/$ft/" "$EX" > "$TMP/ft_$ft.bvh"
  refused "$TMP/ft_$ft.bvh:187:13: Frame Time '$ft' s" "$DC" segment "$TMP/ft_$ft.bvh" --format json
  grep -Fq "outside 0.0005 to 2 s" "$TMP/err" || fail "Frame Time $ft: the range is not in the message"
done
sed "187s/.0083333/0.0005/" "$EX" > "$TMP/ft_edge.bvh"
expect_exit 0 "$DC" info "$TMP/ft_edge.bvh" && pass "Frame Time 0.0005 (2000 fps) is read"
# frames x channels over 2^30 values, refused before allocating.
sed '186s/1124/20000000/' "$EX" > "$TMP/huge_frames.bvh"
refused "$TMP/huge_frames.bvh:186: Frames: 20000000 x 96 channels is more than 1073741824 values" "$DC" info "$TMP/huge_frames.bvh"

# Item 15: any blanks between Frame and Time.
sed '187s/Frame Time:/Frame\tTime:/' "$EX" > "$TMP/tab.bvh"
expect_exit 0 "$DC" info "$TMP/tab.bvh" && pass "Frame<TAB>Time: is read"
sed '187s/Frame Time:/Frame   Time:/' "$EX" > "$TMP/spaces.bvh"
expect_exit 0 "$DC" info "$TMP/spaces.bvh" && pass "Frame   Time: is read"

# Items 3, 4, 11: every option's range, checked where it is parsed, the option named.
refused "--max-bpm is '1e9'; expected a number from 20 to 1000 BPM" "$DC" tempo "$EX" --max-bpm 1e9
refused "--max-bpm is 'inf'; expected a finite number" "$DC" tempo "$EX" --max-bpm inf
refused "--bpm is 'nan'" "$DC" tempo "$EX" --bpm nan
refused "--bpm is '1e9'" "$DC" tempo "$EX" --bpm 1e9
refused "--bpm is 'inf'" "$DC" tempo "$EX" --bpm inf
refused "--bpm is '0'; expected a number from 10 to 1000 BPM" "$DC" segment "$EX" --bpm 0 --start 1
refused "--bpm is '-5'" "$DC" segment "$EX" --bpm -5 --start 1
refused "--start is '-1'; expected a number from 0 to 86400 s" "$DC" segment "$EX" --bpm 120 --start -1
refused "--phrase-offset is '-1'; expected a whole number from 0 to 63 counts" "$DC" segment "$EX" --phrase-offset -1
refused "--phrase is '5'; expected 4 or 8 counts" "$DC" segment "$EX" --bpm 120 --start 1 --phrase 5
refused "--audio-offset is 'nan'" "$DC" segment "$EX" --audio-offset nan
refused "--effort-smoothing is '1e9'; expected a number from 0 to 5 s" "$DC" features "$EX" --effort-smoothing 1e9
refused "--effort-smoothing is 'inf'" "$DC" features "$EX" --effort-smoothing inf
refused "--alpha is '1e999'; expected a finite number" "$DC" segment "$EX" --alpha 1e999
refused "--beta is '0.25x'" "$DC" segment "$EX" --beta 0.25x
refused "--to-frame is '-5'" "$DC" trim "$EX" --from-frame 0 --to-frame -5 -o "$TMP/t.bvh"
refused "--from-frame is '1.5'; expected a whole number" "$DC" trim "$EX" --from-frame 1.5 -o "$TMP/t.bvh"
refused "--pad is '-1'" "$DC" cut "$EX" -o "$TMP/clips" --pad -1
refused "--width is '1e9'" "$DC" plot "$EX" -o "$TMP/p.svg" --width 1e9
refused "--threads is '100000'" "$DC" info "$EX" --threads 100000
refused "--phrases is '100000'" "$DC" synth -o "$TMP/s.bvh" --phrases 100000
refused "--fps is 'nan'" "$DC" synth -o "$TMP/s.bvh" --fps nan
[ -e "$TMP/t.bvh" ] && fail "trim wrote a file after a refused option"
# The ranges are in --help (and so in docs/cli.md).
"$DC" segment --help | grep -Fq -- "[from 10 to 1000 BPM]" && pass "--help shows --bpm's range" || fail "--help lacks --bpm's range"

# Item 14: an unknown command names the word and the closest command.
refused "unknown command 'frobnicate'" "$DC" frobnicate
refused "unknown command 'segmnt'; did you mean 'segment'?" "$DC" segmnt "$EX"

# Item 16: a duplicated joint name is refused at its line; a --joints entry naming no joint too.
sed '10s/JOINT LeftUpLeg/JOINT LHipJoint/' "$EX" > "$TMP/dup.bvh"
refused "$TMP/dup.bvh:10:9: joint name 'LHipJoint' is already used at line 6" "$DC" info "$TMP/dup.bvh"
echo '{"left_elbow": "NoSuchJoint"}' > "$TMP/map.json"
refused "--joints mapping gives left_elbow = \"NoSuchJoint\", but the file has no joint of that name" \
  "$DC" segment "$EX" --bpm 120 --start 1 --joints "$TMP/map.json"
refused "$EX: the --joints mapping" "$DC" info "$EX" --joints "$TMP/map.json"

# Item 19: a joint name over 1024 bytes is refused at its line (a 10 MB name, quickly).
{ head -n 1 "$EX"; printf 'ROOT '; head -c 10000000 /dev/zero | tr '\0' a; echo; tail -n +3 "$EX"; } > "$TMP/longname.bvh"
refused "$TMP/longname.bvh:2:6: joint name of 10000000 bytes" "$DC" info "$TMP/longname.bvh"

# Items 18 and 20: a 10,000-deep chain. The missing-roles message stays short; trim's output is
# not a tab per level (it was 252 MB for a 1.9 MB file).
awk 'BEGIN { n = 10000; print "HIERARCHY"; print "ROOT J0"; print "{"; print "OFFSET 0 0 0"; print "CHANNELS 3 Zrotation Xrotation Yrotation";
  for (i = 1; i < n; i++) { print "JOINT J" i; print "{"; print "OFFSET 0 1 0"; print "CHANNELS 3 Zrotation Xrotation Yrotation" }
  print "End Site"; print "{"; print "OFFSET 0 1 0"; print "}"; for (i = 0; i < n; i++) print "}";
  print "MOTION"; print "Frames: 2"; print "Frame Time: 0.04";
  for (f = 0; f < 2; f++) { s = ""; for (i = 0; i < 3 * n; i++) s = s "0 "; print s } }' > "$TMP/deep.bvh"
if expect_exit 2 "$DC" segment "$TMP/deep.bvh" --bpm 120 --start 0; then
  len=$(wc -c < "$TMP/err")
  [ "$len" -lt 4000 ] && pass "missing roles of a 10,000-joint skeleton: a $len-byte message" || fail "missing-roles message is $len bytes"
  grep -Fq "and 9960 more" "$TMP/err" || fail "the capped list does not say how many joints it left out: $(head -c 300 "$TMP/err")"
fi
if expect_exit 0 "$DC" trim "$TMP/deep.bvh" --from-frame 0 -o "$TMP/deep_trim.bvh"; then
  in=$(wc -c < "$TMP/deep.bvh"); out=$(wc -c < "$TMP/deep_trim.bvh")
  [ "$out" -lt $((in * 3)) ] && pass "trim of a 10,000-deep chain: $in -> $out bytes" || fail "trim of a deep chain wrote $out bytes for $in"
  expect_exit 0 "$DC" info "$TMP/deep_trim.bvh" && pass "the trimmed deep chain reads back"
fi

# Item 17: refusals name the file.
awk 'NR < 188 {print} NR == 188 {for (i = 0; i < 1124; i++) print}' "$EX" > "$TMP/still.bvh"
refused "$TMP/still.bvh" "$DC" tempo "$TMP/still.bvh"
# A skeleton that is no body (renamed feet are found by structure now): the refusal names the file.
{ printf 'HIERARCHY\nROOT s0\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n JOINT s1\n {\n  OFFSET 0 0 10\n  CHANNELS 1 Yrotation\n  End Site\n  {\n   OFFSET 0 0 5\n  }\n }\n}\nMOTION\nFrames: 400\nFrame Time: 0.025\n'
  for i in $(seq 400); do echo "0 0 $((i % 7)) $((i % 30))"; done; } > "$TMP/noroles.bvh"
refused "$TMP/noroles.bvh:" "$DC" tempo "$TMP/noroles.bvh"
if command -v python3 > /dev/null; then
  for v in inf nan; do
    python3 - "$TMP/$v.wav" "$v" <<'PY'
import struct, sys, math
rate, n = 8000, 8000 * 4
s = [0.3 * math.sin(2 * math.pi * 440 * i / rate) for i in range(n)]
s[rate] = float(sys.argv[2])
data = struct.pack('<%df' % n, *s)
fmt = struct.pack('<HHIIHH', 3, 1, rate, rate * 4, 4, 32)
with open(sys.argv[1], 'wb') as f:
    f.write(b'RIFF' + struct.pack('<I', 4 + 8 + len(fmt) + 8 + len(data)) + b'WAVE')
    f.write(b'fmt ' + struct.pack('<I', len(fmt)) + fmt + b'data' + struct.pack('<I', len(data)) + data)
PY
    refused "$TMP/$v.wav: sample 8000 (at 1.000 s) is not a finite number" "$DC" tempo --audio "$TMP/$v.wav"
  done
fi
finish
