#!/usr/bin/env bash
# dancecut trim: a range of frames as a valid BVH that reads back value by value; bad ranges exit
# 2 and leave no file (and no half-written or temporary file) behind.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib.sh"
EX="$SRC/examples/data/cmu_05_02.bvh"
N=$(awk 'toupper($1) == "FRAMES:" { print $2; exit }' "$EX" | tr -d '\r')

# compare_rows IN OUT FIRST COUNT: rows FIRST..FIRST+COUNT-1 of IN equal the rows of OUT, as
# numbers (an independent reader: awk's strtod), and OUT's hierarchy is IN's.
compare_rows() {
  awk -v first="$3" -v count="$4" '
    function isnum(t) { return t ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
    FNR == 1 { file++; state = 0; sub(/^\xef\xbb\xbf/, "") }
    { sub(/\r$/, "") }
    state == 2 && NF > 0 { row[file]++; if (file == 1) { if (row[1] > first && row[1] <= first + count) a[row[1] - first] = $0 } else b[row[2]] = $0; next }
    state == 1 && toupper($1) == "FRAME" { state = 2; next }
    state == 0 && toupper($1) == "MOTION" { state = 1; next }
    state == 0 && NF > 0 { gsub(/[ \t\r]+/, " "); sub(/^ /, ""); sub(/ $/, ""); h[file] = h[file] " " $0; next }
    END {
      if (row[2] != count) { print "output has " row[2] " rows, want " count; exit 1 }
      for (r = 1; r <= count; r++) {
        na = split(a[r], x); nb = split(b[r], y)
        if (na != nb) { print "row " r ": " na " vs " nb " values"; exit 1 }
        for (i = 1; i <= na; i++) if (x[i] + 0 != y[i] + 0) { print "row " r " value " i ": " x[i] " vs " y[i]; exit 1 }
      }
      # The hierarchy: the same tokens up to number spelling (OFFSET 0.00000 vs 0).
      na = split(h[1], x, " "); nb = split(h[2], y, " ")
      if (na != nb) { print "hierarchy differs in length"; exit 1 }
      for (i = 1; i <= na; i++) if (x[i] != y[i] && !(isnum(x[i]) && isnum(y[i]) && x[i] + 0 == y[i] + 0)) { print "hierarchy token " i ": " x[i] " vs " y[i]; exit 1 }
    }' "$1" "$2"
}

expect_exit 0 "$DC" trim --help && grep -q -- "--from-frame" "$TMP/out" && pass "trim --help"

if expect_exit 0 "$DC" trim "$EX" --from-frame 100 --to-frame 350 -o "$TMP/clip.bvh"; then
  msg=$(compare_rows "$EX" "$TMP/clip.bvh" 100 250) && pass "range 100..350 reads back" || fail "range 100..350: $msg"
  "$DC" info "$TMP/clip.bvh" > "$TMP/info" 2>&1 || fail "the clip does not read: $(cat "$TMP/info")"
  grep -Eq "frames +250 at 0.008333" "$TMP/info" || fail "clip info: $(grep frames "$TMP/info")"
fi
# The whole file, value by value; --to-frame defaults to the end.
if expect_exit 0 "$DC" trim "$EX" --from-frame 0 -o "$TMP/all.bvh"; then
  msg=$(compare_rows "$EX" "$TMP/all.bvh" 0 "$N") && pass "whole file reads back" || fail "whole file: $msg"
fi
# A trim of a trim.
if expect_exit 0 "$DC" trim "$TMP/clip.bvh" --from-frame 249 --to-frame 250 -o "$TMP/one.bvh"; then
  msg=$(compare_rows "$EX" "$TMP/one.bvh" 349 1) && pass "single last frame" || fail "single frame: $msg"
fi
# The fixtures with 6 channels on every joint, CRLF and a BOM.
for f in bandai_namco_like mixamo_like; do
  if expect_exit 0 "$DC" trim "$SRC/tests/unit/data/$f.bvh" --from-frame 1 --to-frame 3 -o "$TMP/$f.bvh"; then
    msg=$(compare_rows "$SRC/tests/unit/data/$f.bvh" "$TMP/$f.bvh" 1 2) && pass "$f" || fail "$f: $msg"
  fi
done

# Bad ranges: exit 2, a message that says the valid range, no output file.
for range in "10 5" "5 5" "0 $((N + 1))" "$N $((N + 1))" "-1 10" "2000 2001"; do
  set -- $range
  rm -f "$TMP/bad.bvh"
  if expect_exit 2 "$DC" trim "$EX" --from-frame "$1" --to-frame "$2" -o "$TMP/bad.bvh"; then
    # A negative frame is refused by the option parser, naming the option; the others by trim.
    if [ "$1" -lt 0 ]; then want="--from-frame is '$1'; expected a whole number from 0"; else want="0 <= A < B <= $N"; fi
    grep -Fq -- "$want" "$TMP/err" || fail "range $range: message $(cat "$TMP/err")"
    [ -e "$TMP/bad.bvh" ] && fail "range $range left an output file"
  fi
done
pass "bad ranges"
# An existing output is not touched by a failed trim.
cp "$TMP/one.bvh" "$TMP/keep.bvh"
expect_exit 2 "$DC" trim "$EX" --from-frame 50 --to-frame 10 -o "$TMP/keep.bvh"
cmp -s "$TMP/one.bvh" "$TMP/keep.bvh" && pass "existing output kept" || fail "a failed trim changed the existing output"
# Bad input and bad output folder.
printf 'HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n}\nMOTION\nFrames: 3\nFrame Time: 0.1\n1\n2\n' > "$TMP/short.bvh"
if expect_exit 2 "$DC" trim "$TMP/short.bvh" --from-frame 0 --to-frame 1 -o "$TMP/x.bvh"; then
  grep -q "short.bvh:8:" "$TMP/err" && pass "bad input: file:line" || fail "bad input message: $(cat "$TMP/err")"
  [ -e "$TMP/x.bvh" ] && fail "bad input left an output file"
fi
if expect_exit 2 "$DC" trim "$EX" --from-frame 0 --to-frame 1 -o "$TMP/no/such/dir/x.bvh"; then
  grep -q "no/such/dir/x.bvh" "$TMP/err" && pass "missing output folder" || fail "output folder message: $(cat "$TMP/err")"
fi
expect_exit 2 "$DC" trim "$EX" --from-frame 0 && pass "missing -o is a usage error"
# No temporary files left anywhere in the output folder.
left=$(find "$TMP" -name '.*tmp*' | head -3)
[ -z "$left" ] && pass "no temporary files" || fail "temporary files left: $left"

finish
