#!/usr/bin/env bash
# Output safety (issue 10, items 5-10, 12, 13): a folder where a file is expected; interrupts with
# real signals mid-write (the DANCECUT_TEST_WRITE_PAUSE_S hook holds every write after its
# temporary is complete); stale temporaries of a SIGKILLed run; cut as one set; write errors on
# standard output (/dev/full); devices written in place; an output that is an input (hard link,
# symbolic link); 250-character names; a full disk (a small tmpfs, when root); long plots.
source "$(dirname "$0")/lib.sh" "$@"
command -v python3 > /dev/null || { echo "skip: python3 absent"; exit 77; }

"$DC" synth -q -o "$TMP/d.bvh" --phrases 3 --bpm 120 --start 2 --seed 4 --beats-out "$TMP/beats.txt" \
  || { echo "synth failed" >&2; exit 1; }
T="$TMP/d.truth.txt"
G=(--bpm 120 --start 2)

# --- 5: a folder where a file is expected -------------------------------------------------------
mkdir -p "$TMP/dir.json" "$TMP/adir"
check_folder() {  # check_folder LABEL cmd...: exit 2, the message names the folder and says "is a folder"
  local label=$1; shift
  if expect_exit 2 "$@" && grep -q "is a folder" "$TMP/err" && ! grep -q "internal error" "$TMP/err"; then
    pass "folder as $label: exit 2, said"
  else
    fail "folder as $label: $(head -c 300 "$TMP/err")"
  fi
}
check_folder "prediction" "$DC" eval "$TMP/dir.json" --truth "$T"
check_folder "prediction (no extension)" "$DC" eval "$TMP/adir" --truth "$T"
check_folder "--truth" "$DC" eval "$TMP/d.bvh" --truth "$TMP/adir" "${G[@]}"
check_folder "--joints" "$DC" segment "$TMP/d.bvh" "${G[@]}" --joints "$TMP/adir"
check_folder "--beats" "$DC" segment "$TMP/d.bvh" --beats "$TMP/adir"
check_folder "the BVH" "$DC" info "$TMP/adir"

# --- 6: signals during a write --------------------------------------------------------------------
temps_in() { find "$1" -maxdepth 1 -name '.*tmp-dancecut-*' 2> /dev/null | wc -l; }
# A background job of a script starts with SIGINT ignored (bash, without job control); dancecut
# keeps an ignored signal ignored (as under nohup), so the jobs here get the default back.
DEFAULT_SIGNALS=(env --default-signal=INT,TERM,HUP)
# interrupt SIGNAL FOLDER cmd...: runs cmd with writes held, waits until its temporary exists,
# sends SIGNAL; the run must end by that signal and leave no temporary in FOLDER.
interrupt() {
  local sig=$1 folder=$2; shift 2
  DANCECUT_TEST_WRITE_PAUSE_S=20 "${DEFAULT_SIGNALS[@]}" "$@" > /dev/null 2>&1 &
  local pid=$! i
  for i in $(seq 1200); do [ "$(temps_in "$folder")" -gt 0 ] && break; sleep 0.05; done
  [ "$(temps_in "$folder")" -gt 0 ] || { fail "no temporary appeared: $*"; kill -KILL $pid; wait $pid; return 1; }
  kill "-$sig" $pid
  wait $pid
  local rc=$?
  local want=$((128 + $(kill -l "$sig")))
  [ "$rc" -eq "$want" ] || { fail "exit $rc after SIG$sig (want $want): $*"; return 1; }
  [ "$(temps_in "$folder")" -eq 0 ] || { fail "SIG$sig left a temporary: $(ls -a "$folder")"; return 1; }
  return 0
}
mkdir -p "$TMP/sig"
echo old > "$TMP/sig/s.json"
interrupt INT "$TMP/sig" "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/sig/s.json" \
  && [ "$(cat "$TMP/sig/s.json")" = old ] && pass "SIGINT during segment -o: no temporary, target kept"
interrupt TERM "$TMP/sig" "$DC" features "$TMP/d.bvh" --csv -o "$TMP/sig/f.csv" \
  && [ ! -e "$TMP/sig/f.csv" ] && pass "SIGTERM during features: no temporary, no file"
interrupt TERM "$TMP/sig" "$DC" trim "$TMP/d.bvh" --from-frame 0 --to-frame 50 -o "$TMP/sig/t.bvh" \
  && pass "SIGTERM during trim"
interrupt INT "$TMP/sig" "$DC" view "$TMP/d.bvh" "${G[@]}" -o "$TMP/sig/v.html" && pass "SIGINT during view"
interrupt HUP "$TMP/sig" "$DC" plot "$TMP/d.bvh" "${G[@]}" -o "$TMP/sig/p.png" && pass "SIGHUP during plot"

# SIGKILL: the temporary stays; the next write into that folder removes it (its process is gone).
DANCECUT_TEST_WRITE_PAUSE_S=20 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/sig/k.json" &
pid=$!
for i in $(seq 1200); do [ "$(temps_in "$TMP/sig")" -gt 0 ] && break; sleep 0.05; done
kill -KILL $pid; wait $pid 2> /dev/null
n_stale=$(temps_in "$TMP/sig")
touch "$TMP/sig/.notes.tmp-dancecut-x" "$TMP/sig/.mine.tmp-1-2"  # not of our naming: kept
"$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/sig/k.json"
if [ "$n_stale" -eq 1 ] && [ "$(temps_in "$TMP/sig")" -eq 1 ] && [ -e "$TMP/sig/.notes.tmp-dancecut-x" ] \
  && [ -e "$TMP/sig/.mine.tmp-1-2" ] && [ -s "$TMP/sig/k.json" ]; then
  pass "a SIGKILLed run's temporary is removed by the next run; other files kept"
else
  fail "stale: $n_stale before; now $(ls -a "$TMP/sig")"
fi
rm -f "$TMP/sig/.notes.tmp-dancecut-x"

# --- 7: cut as one set ------------------------------------------------------------------------------
listing() { (cd "$1" && find . -type f | sort | xargs sha1sum); }
index_matches() {  # the .bvh files in $1 are exactly those its index.json lists
  python3 - "$1" <<'PY'
import json, os, sys
d = sys.argv[1]
listed = sorted(c['file'] for c in json.load(open(os.path.join(d, 'index.json')))['clips'])
files = sorted(f for f in os.listdir(d) if f.endswith('.bvh'))
assert files == listed, (files, listed)
assert not [f for f in os.listdir(d) if f.startswith('.')], os.listdir(d)
PY
}
C="$TMP/clips"
expect_exit 0 "$DC" cut "$TMP/d.bvh" "${G[@]}" --method tempo -o "$C" || fail "cut tempo"
n_tempo=$(ls "$C"/*.bvh | wc -l)
expect_exit 0 "$DC" cut "$TMP/d.bvh" "${G[@]}" -o "$C" || fail "cut dancecut"
n_cut=$(ls "$C"/*.bvh | wc -l)
index_matches "$C" && [ "$n_tempo" -ne "$n_cut" ] && pass "a second cut leaves exactly its clips ($n_tempo, then $n_cut)" \
  || fail "second cut: $n_tempo then $n_cut"
echo "my notes" > "$C/notes.txt"
listing "$C" > "$TMP/before.txt"
interrupt INT "$C" "$DC" cut "$TMP/d.bvh" "${G[@]}" --method tempo -o "$C" \
  && listing "$C" | cmp -s - "$TMP/before.txt" && pass "an interrupted cut leaves the folder as it was" \
  || fail "interrupted cut changed the folder"
interrupt TERM "$TMP/newclips" "$DC" cut "$TMP/d.bvh" "${G[@]}" -o "$TMP/newclips" \
  && [ ! -e "$TMP/newclips" ] && pass "an interrupted cut into a new folder leaves no folder"
expect_exit 0 "$DC" cut "$TMP/d.bvh" "${G[@]}" --method tempo -o "$C" \
  && index_matches "$C" && [ "$(cat "$C/notes.txt")" = "my notes" ] && pass "a cut keeps files that are not its own" \
  || fail "cut over notes.txt"
first=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['clips'][0]['file'])" "$C/index.json")
python3 - "$C/index.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); j['clips'] = j['clips'][1:]; json.dump(j, open(sys.argv[1], 'w'))
PY
listing "$C" > "$TMP/before.txt"
if expect_exit 2 "$DC" cut "$TMP/d.bvh" "${G[@]}" --method tempo -o "$C" && grep -q "not listed" "$TMP/err" \
  && listing "$C" | cmp -s - "$TMP/before.txt"; then
  pass "a clip name taken by a file no index lists is refused, nothing changed"
else
  fail "unlisted $first: $(head -c 300 "$TMP/err")"
fi
mkdir -p "$TMP/foreign" && echo '{"mine": 1}' > "$TMP/foreign/index.json"
expect_exit 2 "$DC" cut "$TMP/d.bvh" "${G[@]}" -o "$TMP/foreign" && grep -q "not the index of a dancecut cut" "$TMP/err" \
  && [ "$(cat "$TMP/foreign/index.json")" = '{"mine": 1}' ] && pass "a foreign index.json is refused and kept"

# --- 8: write errors on standard output -------------------------------------------------------------
if [ -w /dev/full ]; then
  full() {  # full LABEL cmd...: exit 1 with a message when stdout is /dev/full
    local label=$1; shift
    "$@" > /dev/full 2> "$TMP/err"
    local rc=$?
    [ "$rc" -eq 1 ] && grep -qE "standard output|/dev/stdout: writing failed: No space left" "$TMP/err" && pass "$label > /dev/full: exit 1, said" \
      || fail "$label > /dev/full: exit $rc: $(head -c 200 "$TMP/err")"
  }
  "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/pred.json"
  full segment "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json
  full info "$DC" info "$TMP/d.bvh"
  full features "$DC" features "$TMP/d.bvh" --csv
  full tempo "$DC" tempo "$TMP/d.bvh" --format json
  full "view -o -" "$DC" view "$TMP/d.bvh" "${G[@]}" -o -
  full eval "$DC" eval "$TMP/pred.json" --truth "$T"
  full "segment -o /dev/stdout" "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o /dev/stdout
  expect_exit 1 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o /dev/full \
    && grep -q "No space left" "$TMP/err" && pass "-o /dev/full: exit 1, written in place, said"
fi

# --- 9: devices written in place, never replaced ----------------------------------------------------
# As root, a private null device: a regression must not replace the system's /dev/null.
NULLDEV=/dev/null
[ "$(id -u)" -eq 0 ] && mknod "$TMP/null" c 1 3 2> /dev/null && NULLDEV=$TMP/null
expect_exit 0 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$NULLDEV" && [ -c "$NULLDEV" ] \
  && pass "-o $NULLDEV: written in place, still a device" || fail "-o $NULLDEV: $(ls -l "$NULLDEV")"
"$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o /dev/stdout > "$TMP/via_stdout.json" \
  && cmp -s "$TMP/via_stdout.json" "$TMP/pred.json" && pass "-o /dev/stdout writes standard output"
mkfifo "$TMP/fifo"
(cat "$TMP/fifo" > "$TMP/from_fifo.json") &
reader=$!
expect_exit 0 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/fifo"
wait $reader
[ -p "$TMP/fifo" ] && cmp -s "$TMP/from_fifo.json" "$TMP/pred.json" && pass "-o FIFO: written in place, still a FIFO" \
  || fail "FIFO output"
expect_exit 2 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/adir" && grep -q "is a folder" "$TMP/err" \
  && pass "-o FOLDER refused"

# --- 10: the output is an input -------------------------------------------------------------------
cp "$TMP/d.bvh" "$TMP/in.bvh"
sum=$(sha1sum < "$TMP/in.bvh")
ln "$TMP/in.bvh" "$TMP/hard.json"
ln "$TMP/in.bvh" "$TMP/hard.png"
ln -s "$TMP/in.bvh" "$TMP/soft.json"
same_file() {  # same_file LABEL cmd...: exit 2, "same file as the input", in.bvh unchanged
  local label=$1; shift
  if expect_exit 2 "$@" && grep -q "same file as the input" "$TMP/err" && [ "$(sha1sum < "$TMP/in.bvh")" = "$sum" ]; then
    pass "output = input ($label): refused, input kept"
  else
    fail "output = input ($label): $(head -c 300 "$TMP/err")"
  fi
}
same_file "segment, same name" "$DC" segment "$TMP/in.bvh" "${G[@]}" --format json -o "$TMP/in.bvh"
same_file "segment, hard link" "$DC" segment "$TMP/in.bvh" "${G[@]}" --format json -o "$TMP/hard.json"
same_file "segment, symbolic link" "$DC" segment "$TMP/in.bvh" "${G[@]}" --format json -o "$TMP/soft.json"
same_file "segment, other spelling" "$DC" segment "$TMP/in.bvh" "${G[@]}" --format json -o "$TMP/./adir/../in.bvh"
same_file features "$DC" features "$TMP/in.bvh" --csv -o "$TMP/hard.json"
same_file tempo "$DC" tempo "$TMP/in.bvh" --format json -o "$TMP/in.bvh"
same_file trim "$DC" trim "$TMP/in.bvh" --from-frame 0 --to-frame 10 -o "$TMP/soft.json"
same_file plot "$DC" plot "$TMP/in.bvh" "${G[@]}" -o "$TMP/hard.png"
same_file view "$DC" view "$TMP/in.bvh" "${G[@]}" -o "$TMP/hard.json"
cp "$T" "$TMP/truth.txt"
tsum=$(sha1sum < "$TMP/truth.txt")
expect_exit 2 "$DC" eval "$TMP/pred.json" --truth "$TMP/truth.txt" -o "$TMP/truth.txt" \
  && [ "$(sha1sum < "$TMP/truth.txt")" = "$tsum" ] && pass "eval -o TRUTH refused" || fail "eval -o truth"
expect_exit 2 "$DC" segment "$TMP/d.bvh" --beats "$TMP/beats.txt" -o "$TMP/beats.txt" \
  && pass "segment -o BEATS refused" || fail "segment -o beats"
expect_exit 0 "$DC" segment "$TMP/in.bvh" "${G[@]}" --format json -o "$TMP/other.json" && pass "another output is fine"
[ -L "$TMP/soft.json" ] || fail "the symbolic link was replaced"
ln -s "$TMP/other.json" "$TMP/link_out.json"
expect_exit 0 "$DC" segment "$TMP/in.bvh" "${G[@]}" --format csv -o "$TMP/link_out.json" \
  && [ -L "$TMP/link_out.json" ] && grep -q "^count" "$TMP/other.json" \
  && pass "a symbolic link as -o: its file is replaced, the link kept" || fail "link as output"

# --- 13: long names, messages ---------------------------------------------------------------------
long=$(printf 'n%.0s' $(seq 245)).json  # 250 characters
expect_exit 0 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/$long" && [ -s "$TMP/$long" ] \
  && pass "a 250-character output name works"
long=$(printf 'n%.0s' $(seq 250)).json  # 255 characters
expect_exit 0 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/$long" && [ -s "$TMP/$long" ] \
  && pass "a 255-character output name works"
expect_exit 2 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/no/such/folder/x.json" \
  && grep -q "folder does not exist" "$TMP/err" && pass "a missing folder: exit 2, said"
# The final rename fails (the target became a folder during the write): the message has the reason.
DANCECUT_TEST_WRITE_PAUSE_S=3 "$DC" segment "$TMP/d.bvh" "${G[@]}" --format json -o "$TMP/late" 2> "$TMP/err" &
pid=$!
for i in $(seq 3000); do [ "$(temps_in "$TMP")" -gt 0 ] && break; sleep 0.02; done
mkdir "$TMP/late"
wait $pid
rc=$?
[ "$rc" -ne 0 ] && grep -q "cannot move the finished output into place: Is a directory" "$TMP/err" \
  && ! grep -q "Success" "$TMP/err" && [ "$(temps_in "$TMP")" -eq 0 ] \
  && pass "a failed rename says why (not 'Success'), exit $rc" || fail "rename message: $(cat "$TMP/err")"

# --- full disk: a 256 KiB tmpfs (root only) ---------------------------------------------------------
if [ "$(id -u)" -eq 0 ] && mkdir -p "$TMP/small" && mount -t tmpfs -o size=256k tmpfs "$TMP/small" 2> /dev/null; then
  echo keep > "$TMP/small/v.html"
  expect_exit 1 "$DC" view "$TMP/d.bvh" "${G[@]}" -o "$TMP/small/v.html" && grep -q "disk is full" "$TMP/err" \
    && [ "$(cat "$TMP/small/v.html")" = keep ] && [ "$(temps_in "$TMP/small")" -eq 0 ] \
    && pass "full disk: exit 1, said, target kept, no temporary" || fail "full disk view: $(head -c 300 "$TMP/err")"
  mkdir "$TMP/small/clips" && echo mine > "$TMP/small/clips/notes.txt"
  head -c 150000 /dev/zero > "$TMP/small/filler"
  expect_exit 1 "$DC" cut "$TMP/d.bvh" "${G[@]}" -o "$TMP/small/clips" \
    && [ "$(ls -A "$TMP/small/clips")" = notes.txt ] && pass "full disk during cut: exit 1, folder as it was" \
    || fail "full disk cut: $(ls -A "$TMP/small/clips") $(head -c 300 "$TMP/err")"
  umount "$TMP/small"
else
  echo "skip: full-disk cases need root and tmpfs"
fi

finish
