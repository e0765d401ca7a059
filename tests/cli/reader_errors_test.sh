#!/usr/bin/env bash
# Malformed BVH files of every kind the reader must refuse, made from the shipped example: each
# gives exit 2 and "dancecut: error: FILE:LINE[:COLUMN]: message" on stderr, none a crash.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib.sh"
EX="$SRC/examples/data/cmu_05_02.bvh"
# The example: HIERARCHY at line 1, MOTION at 185, Frames 186, Frame Time 187, rows 188-1311.
[ "$(sed -n 185p "$EX")" = MOTION ] || { echo "the example file changed; update this test" >&2; exit 1; }

# bad NAME EXPECTED_LOCATION PHRASE: runs info on $TMP/NAME.bvh.
bad() {
  local f="$TMP/$1.bvh"
  if expect_exit 2 "$DC" info "$f"; then
    if ! grep -Fq "dancecut: error: $f:$2" "$TMP/err"; then fail "$1: want $f:$2 in: $(cat "$TMP/err")"; return; fi
    if ! grep -Fq -- "$3" "$TMP/err"; then fail "$1: want '$3' in: $(cat "$TMP/err")"; return; fi
    [ -s "$TMP/out" ] && { fail "$1: output on stdout"; return; }
    pass "$1: $(head -c 160 "$TMP/err")"
  fi
}

head -n 100 "$EX" > "$TMP/truncated_hierarchy.bvh"
bad truncated_hierarchy "100:" "truncated hierarchy"

sed '185i }' "$EX" > "$TMP/extra_brace.bvh"
bad extra_brace "185:1:" "unbalanced braces"

sed '184d' "$EX" > "$TMP/missing_brace.bvh"
bad missing_brace "184:1:" "unbalanced braces"

sed '9s/Yrotation/Yrotaton/' "$EX" > "$TMP/unknown_channel.bvh"
bad unknown_channel "9:" "unknown channel 'Yrotaton'"

sed '5s/CHANNELS 6/CHANNELS 5/' "$EX" > "$TMP/channels_count.bvh"
bad channels_count "5:" "CHANNELS says 5 but lists 6"

sed '186s/1124/1125/' "$EX" > "$TMP/frames_more.bvh"
bad frames_more "186:" "Frames: 1125 but the MOTION block has 1124 row"

sed '186s/1124/1000/' "$EX" > "$TMP/frames_fewer.bvh"
bad frames_fewer "186:" "Frames: 1000 but the MOTION block has 1124 row"

sed '500s/ [^ ]*[ ]*$//' "$EX" > "$TMP/short_row.bvh"
bad short_row "500:" "frame 312 has 95 value(s), expected 96"

sed '700s/$/ 0.5/' "$EX" > "$TMP/long_row.bvh"
bad long_row "700:" "frame 512 has 97 value(s), expected 96"

sed '900s/^[^ ]*/nan/' "$EX" > "$TMP/nan.bvh"
bad nan "900:1:" "not a finite number"

sed '901s/ [^ ]*/ -inf/' "$EX" > "$TMP/inf.bvh"
bad inf "901:" "not a finite number"

sed '187s/.0083333/0/' "$EX" > "$TMP/frame_time_zero.bvh"
bad frame_time_zero "187:13:" "Frame Time must be a positive number"

sed '187s/.0083333/-0.01/' "$EX" > "$TMP/frame_time_negative.bvh"
bad frame_time_negative "187:13:" "Frame Time must be a positive number"

: > "$TMP/empty.bvh"
bad empty "1:" "empty file"

head -c 4096 "$DC" > "$TMP/binary.bvh"
bad binary "1:" "expected 'HIERARCHY'"

{ head -n 600 "$EX"; head -c 300 "$DC"; echo; tail -n +601 "$EX"; } > "$TMP/junk_in_motion.bvh"
bad junk_in_motion "601:" "expected a number"

# Cut anywhere: always a clean error, never a crash or a hang.
size=$(stat -c %s "$EX")
crashes=0
for cut in 1 7 20 64 200 1000 3000 5000 6000 8000 20000 100000 400000 $((size - 50)) $((size - 9)); do
  head -c "$cut" "$EX" > "$TMP/cut.bvh"
  timeout 20 "$DC" info "$TMP/cut.bvh" > /dev/null 2> "$TMP/err"
  rc=$?
  if [ $rc -ne 2 ] || ! grep -q "cut.bvh:[0-9]" "$TMP/err"; then
    fail "cut at byte $cut: exit $rc, $(head -c 200 "$TMP/err")"; crashes=$((crashes + 1))
  fi
done
[ $crashes -eq 0 ] && pass "cut at 15 byte offsets"

# The same file with CRLF line ends and a BOM still reads, with the same frames.
{ printf '\xef\xbb\xbf'; sed 's/$/\r/' "$EX"; } > "$TMP/crlf.bvh"
if expect_exit 0 "$DC" info "$TMP/crlf.bvh"; then
  grep -Eq "frames +1124 at" "$TMP/out" && pass "CRLF + BOM" || fail "CRLF + BOM: $(grep frames "$TMP/out")"
fi

finish
