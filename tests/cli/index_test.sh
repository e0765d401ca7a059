#!/usr/bin/env bash
# dancecut index / search / library on a folder of synthetic takes: the schema, per-take tempo from
# a manifest, a bad take recorded and the run going on (exit 1), reruns skipping unchanged takes and
# replacing changed ones, --jobs not changing the rows, SIGINT and kill -9 mid-run leaving a file
# that passes PRAGMA integrity_check with whole takes only and resuming, a second writer waiting,
# old or foreign files refused, shards merged into the rows of a one-process index, search and export.
source "$(dirname "$0")/lib.sh" "$@"
command -v sqlite3 > /dev/null || { echo "skip: sqlite3 shell absent (scripts/setup.sh installs it)"; exit 77; }

mkdir -p "$TMP/lib/a" "$TMP/lib/b"
echo "path,bpm,start" > "$TMP/lib/takes.csv"
i=0
for spec in "100 40" "120 60" "135 30" "110 50" "125 40" "140 60"; do
  set -- $spec
  sub=a; [ $((i % 2)) -eq 1 ] && sub=b
  "$DC" synth -q -o "$TMP/lib/$sub/take$i.bvh" --phrases 2 --bpm "$1" --fps "$2" --start 1.5 --seed $((i + 3)) \
    || { echo "synth failed" >&2; exit 1; }
  echo "$sub/take$i.bvh,$1,1.5" >> "$TMP/lib/takes.csv"
  i=$((i + 1))
done
printf 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n' > "$TMP/lib/b/broken.bvh"
q() { sqlite3 "$1" "$2"; }
# The rows that matter, in a stable text form (ids included: they must not depend on --jobs).
dump() {
  sqlite3 "$1" "SELECT id, path, content_hash, frames, bpm, status, parameters_hash FROM takes ORDER BY id;
    SELECT id, take_id, position, start_count, end_count, cues FROM segments ORDER BY id;
    SELECT segment_id, counts, symmetric_share, left_feet, right_feet, travel, hex(pose), hex(first_velocity) FROM descriptors ORDER BY segment_id;"
}
DB="$TMP/one.sqlite"

# 1. A first run: every good take indexed, the broken one recorded, exit 1, a summary.
expect_exit 1 "$DC" index "$TMP/lib" --db "$DB" --manifest "$TMP/lib/takes.csv" --jobs 1
grep -q "indexed 6, replaced 0, unchanged 0, failed 1 of 7 takes" "$TMP/out" && pass "summary counts the takes" || fail "summary: $(cat "$TMP/out")"
grep -q "failed: .*broken.bvh" "$TMP/err" && pass "the failure is listed with its file" || fail "stderr: $(head -c 300 "$TMP/err")"
[ "$(q "$DB" "SELECT value FROM meta WHERE key='schema_version'")" = 2 ] && pass "meta holds the schema version" || fail "meta"
[ "$(q "$DB" "PRAGMA journal_mode")" = wal ] && pass "WAL journal" || fail "journal mode"
[ "$(q "$DB" "SELECT COUNT(*) FROM takes WHERE status='failed' AND path LIKE '%broken.bvh' AND error <> ''")" = 1 ] \
  && pass "the bad take is stored with its message" || fail "bad take row"
[ "$(q "$DB" "SELECT COUNT(*) FROM takes WHERE status='ok' AND tempo_source='manual' AND abs(count0_s - 1.5) < 1e-9")" = 6 ] \
  && pass "the manifest's tempo is used" || fail "manifest tempo: $(q "$DB" "SELECT path, tempo_source, count0_s FROM takes")"
[ "$(q "$DB" "SELECT COUNT(*) FROM segments s JOIN descriptors d ON d.segment_id = s.id")" = "$(q "$DB" "SELECT COUNT(*) FROM segments")" ] \
  && [ "$(q "$DB" "SELECT COUNT(*) FROM segments")" -ge 12 ] && pass "every segment has its descriptors" || fail "descriptor rows"
[ "$(q "$DB" "SELECT COUNT(*) FROM descriptors WHERE length(pose) <> counts * 4 * 30 * 4 OR length(first_pose) <> 120 OR length(left_feet) <> 2 * counts")" = 0 ] \
  && pass "blob and pattern sizes follow the documented layout" || fail "blob sizes"
python3 - "$DB" <<'PY' && pass "readable with Python's sqlite3 alone: poses in leg lengths, mirror exact" || fail "python read"
import sqlite3, struct, sys
db = sqlite3.connect(sys.argv[1])
for counts, pose, mirror in db.execute("SELECT counts, pose, pose_mirror FROM descriptors"):
    p = struct.unpack('<%df' % (len(pose) // 4), pose)
    m = struct.unpack('<%df' % (len(mirror) // 4), mirror)
    assert max(abs(v) for v in p) < 3.0, 'pose not in leg lengths'
    for s in range(0, len(p), 30):
        for j in range(10):
            k = j + 5 if j < 5 else j - 5
            assert m[s + 3 * j] == -p[s + 3 * k] and m[s + 3 * j + 1] == p[s + 3 * k + 1]
PY

# 2. A rerun skips everything unchanged (and still reports the failure).
expect_exit 1 "$DC" index "$TMP/lib" --db "$DB" --manifest "$TMP/lib/takes.csv" --jobs 2
grep -q "indexed 0, replaced 0, unchanged 6, failed 1 of 7" "$TMP/out" && pass "rerun skips unchanged takes" || fail "rerun: $(cat "$TMP/out")"

# A library written before XXH3 holds FNV-1a digits: its unchanged takes stay unchanged.
cp "$DB" "$TMP/fnv.sqlite"
python3 - "$TMP/fnv.sqlite" <<'PY' || fail "rewrite the hashes as FNV-1a"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
for i, path in db.execute("SELECT id, path FROM takes WHERE status = 'ok'").fetchall():
    h = 0xcbf29ce484222325
    for b in open(path, "rb").read():
        h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
    db.execute("UPDATE takes SET content_hash = ? WHERE id = ?", ("%016x" % h, i))
db.commit()
PY
expect_exit 1 "$DC" index "$TMP/lib" --db "$TMP/fnv.sqlite" --manifest "$TMP/lib/takes.csv"
grep -q "indexed 0, replaced 0, unchanged 6, failed 1 of 7" "$TMP/out" && pass "FNV-1a rows of unchanged takes are unchanged" || fail "FNV-1a rerun: $(cat "$TMP/out")"

# 3. --jobs does not change the rows.
expect_exit 1 "$DC" index "$TMP/lib" --db "$TMP/two.sqlite" --manifest "$TMP/lib/takes.csv" --jobs 2 -q
[ "$(dump "$DB")" = "$(dump "$TMP/two.sqlite")" ] && pass "--jobs 2 writes the rows of --jobs 1" || fail "jobs 1 and 2 differ"
[ ! -s "$TMP/out" ] && pass "--quiet prints no summary" || fail "quiet printed: $(head -c 200 "$TMP/out")"

# 4. A changed file replaces its take's rows; changed parameters replace all.
old_id=$(q "$DB" "SELECT id FROM takes WHERE path LIKE '%take2.bvh'")
"$DC" synth -q -o "$TMP/lib/a/take2.bvh" --phrases 3 --bpm 135 --fps 30 --start 1.5 --seed 99
expect_exit 1 "$DC" index "$TMP/lib" --db "$DB" --manifest "$TMP/lib/takes.csv" -q
[ "$(q "$DB" "SELECT COUNT(*) FROM takes WHERE id = $old_id AND num_counts = 25")" = 1 ] \
  && [ "$(q "$DB" "SELECT COUNT(*) FROM segments WHERE take_id = $old_id AND end_count > 16")" -ge 1 ] \
  && pass "a changed file replaces its take (same id, new segments)" || fail "changed file"
[ "$(q "$DB" "SELECT COUNT(*) FROM segments WHERE take_id NOT IN (SELECT id FROM takes)")" = 0 ] && pass "no orphan segments" || fail "orphans"
expect_exit 1 "$DC" index "$TMP/lib" --db "$DB" --manifest "$TMP/lib/takes.csv" --symmetry-threshold 25
grep -q "replaced 6" "$TMP/out" && pass "changed parameters redo the takes" || fail "parameters: $(cat "$TMP/out")"
rm "$TMP/lib/b/broken.bvh"

# 5. Interrupted runs: SIGINT stops cleanly between takes, kill -9 anywhere; both leave whole takes only.
mkdir -p "$TMP/big"
echo "path,bpm,start" > "$TMP/big/takes.csv"
for s in $(seq 1 12); do
  "$DC" synth -q -o "$TMP/big/t$s.bvh" --phrases 12 --bpm 120 --fps 100 --start 1.5 --seed "$s"
  echo "t$s.bvh,120,1.5" >> "$TMP/big/takes.csv"
done
whole_takes() {  # every ok take: segments 0..n-1 covering counts 0..num_counts-1, each with descriptors
  [ "$(sqlite3 "$1" "PRAGMA integrity_check")" = ok ] || { echo "integrity"; return 1; }
  sqlite3 "$1" "SELECT t.path FROM takes t WHERE t.status = 'ok' AND (
      (SELECT COUNT(*) FROM segments s WHERE s.take_id = t.id) <> (SELECT MAX(position) + 1 FROM segments s WHERE s.take_id = t.id)
      OR (SELECT MIN(start_count) FROM segments s WHERE s.take_id = t.id) <> 0
      OR (SELECT MAX(end_count) FROM segments s WHERE s.take_id = t.id) <> t.num_counts - 1
      OR (SELECT COUNT(*) FROM segments s JOIN descriptors d ON d.segment_id = s.id WHERE s.take_id = t.id)
         <> (SELECT COUNT(*) FROM segments s WHERE s.take_id = t.id))" | grep -q . && { echo "partial take"; return 1; }
  return 0
}
"$DC" index "$TMP/big" --db "$TMP/full.sqlite" --manifest "$TMP/big/takes.csv" -q --jobs 2 || fail "full index"
for sig in INT KILL; do
  K="$TMP/kill_$sig.sqlite"
  # The signal must land mid-run: a run that finished before it (a fast machine, a slow poll) is
  # started again from scratch, up to three times.
  for attempt in 1 2 3; do
    rm -f "$K" "$K-wal" "$K-shm"
    "$DC" index "$TMP/big" --db "$K" --manifest "$TMP/big/takes.csv" --jobs 1 > "$TMP/kill_out" 2>&1 &
    pid=$!
    for _ in $(seq 1 400); do  # until a few takes are in
      n=$(sqlite3 "$K" "SELECT COUNT(*) FROM takes" 2> /dev/null || echo 0)
      [ "${n:-0}" -ge 2 ] && break
      sleep 0.01
    done
    killed=0
    kill -$sig $pid 2> /dev/null && killed=1
    wait $pid
    rc=$?
    [ $killed -eq 1 ] && [ "$(q "$K" "SELECT COUNT(*) FROM takes")" -lt 12 ] && break
  done
  n=$(q "$K" "SELECT COUNT(*) FROM takes")
  if [ "$sig" = INT ]; then
    [ $rc -eq 130 ] && grep -q "interrupted: .*run the same command again" "$TMP/kill_out" && pass "SIGINT: exit 130 and a resume hint" \
      || fail "SIGINT exit $rc: $(cat "$TMP/kill_out")"
  fi
  err=$(whole_takes "$K") && pass "after SIG$sig ($n of 12 takes in): integrity ok, whole takes only" || fail "after SIG$sig: $err"
  expect_exit 0 "$DC" index "$TMP/big" --db "$K" --manifest "$TMP/big/takes.csv" --jobs 2
  grep -q "unchanged $n," "$TMP/out" && [ "$(dump "$K")" = "$(dump "$TMP/full.sqlite")" ] \
    && pass "after SIG$sig the rerun resumes to the rows of an uninterrupted index" || fail "resume after $sig: $(cat "$TMP/out")"
done

# 6. A second writer on the same file waits for the first; the file stays whole.
rm -f "$TMP/conc.sqlite"*
"$DC" index "$TMP/big" --db "$TMP/conc.sqlite" --manifest "$TMP/big/takes.csv" -q --jobs 1 & p1=$!
"$DC" index "$TMP/big" --db "$TMP/conc.sqlite" --manifest "$TMP/big/takes.csv" -q --jobs 1 & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
[ $r1 -eq 0 ] && [ $r2 -eq 0 ] && whole_takes "$TMP/conc.sqlite" > /dev/null && [ "$(q "$TMP/conc.sqlite" "SELECT COUNT(*) FROM takes")" = 12 ] \
  && pass "two writers at once: both finish, 12 whole takes" || fail "two writers: $r1 $r2"

# 7. Shards merged give the rows of one process; different parameters are refused.
for s in 0 1 2; do
  "$DC" index "$TMP/big" --db "$TMP/shard$s.sqlite" --manifest "$TMP/big/takes.csv" --shard $s/3 -q || fail "shard $s"
done
[ "$(q "$TMP/shard1.sqlite" "SELECT COUNT(*) FROM takes")" = 4 ] && pass "--shard 1/3 indexes a third" || fail "shard size"
expect_exit 0 "$DC" index --merge "$TMP/shard0.sqlite" "$TMP/shard1.sqlite" "$TMP/shard2.sqlite" --db "$TMP/merged.sqlite" \
  && [ "$(dump "$TMP/merged.sqlite")" = "$(dump "$TMP/full.sqlite")" ] && pass "3 shards merged = one-process rows" || fail "merge rows"
"$DC" index "$TMP/big/t1.bvh" --db "$TMP/other.sqlite" --bpm 120 --start 1.5 --alpha 0.3 -q
expect_exit 2 "$DC" index --merge "$TMP/shard0.sqlite" "$TMP/other.sqlite" --db "$TMP/bad_merge.sqlite" \
  && grep -q "different parameters" "$TMP/err" && pass "merging different parameters is refused" || fail "merge refusal"
expect_exit 2 "$DC" index "$TMP/big" --db "$TMP/x.sqlite" --shard 3/3 && grep -q "0 <= I < N" "$TMP/err" && pass "bad --shard refused" || fail "--shard 3/3"

# 8. Old, foreign and non-SQLite files are refused with what to do.
cp "$DB" "$TMP/future.sqlite"; q "$TMP/future.sqlite" "UPDATE meta SET value = '99' WHERE key = 'schema_version'"
expect_exit 2 "$DC" index "$TMP/lib" --db "$TMP/future.sqlite" && grep -q "schema version 99, this dancecut reads versions 1 to 2" "$TMP/err" \
  && pass "another schema version is refused" || fail "schema refusal: $(cat "$TMP/err")"
q "$TMP/foreign.sqlite" "CREATE TABLE t(x)"
expect_exit 2 "$DC" search --db "$TMP/foreign.sqlite" --segment 1 && grep -q "no dancecut library" "$TMP/err" && pass "a foreign SQLite file is refused" || fail "foreign"
echo "not a database at all, just text that is long enough to have a header" > "$TMP/text.sqlite"
expect_exit 2 "$DC" library list --db "$TMP/text.sqlite" && grep -q "not an SQLite file" "$TMP/err" && pass "a text file is refused" || fail "text db: $(cat "$TMP/err")"
expect_exit 2 "$DC" library list --db "$TMP/missing.sqlite" && grep -q "no library here" "$TMP/err" && pass "a missing library is refused" || fail "missing"

# 9. search, library list/show/export.
F="$TMP/full.sqlite"
seg=$(q "$F" "SELECT id FROM segments WHERE counts = 4 ORDER BY id LIMIT 1")
expect_exit 0 "$DC" search --db "$F" --segment "$seg" --limit 5 --format json
python3 - "$TMP/out" "$seg" <<'PY' && pass "search: ranked json results, the query left out" || fail "search json"
import json, sys
j = json.load(open(sys.argv[1])); seg = int(sys.argv[2])
r = j['results']
assert j['format'] == 'dancecut-search' and 1 <= len(r) <= 5
assert all(x['segment'] != seg and x['counts'] == 4 for x in r)
assert [x['distance'] for x in r] == sorted(x['distance'] for x in r)
PY
expect_exit 0 "$DC" search --db "$F" --segment "$seg" --counts 2 --symmetric --steps-per-count 0:1.5 --travel 0:1 --format json
python3 -c "
import json,sys; j=json.load(open('$TMP/out'))
assert all(x['counts']==2 and x['symmetric_share']>=0.5 and x['steps_per_count']<=1.5 for x in j['results'])" \
  && pass "search filters hold" || fail "filters"
expect_exit 2 "$DC" search --db "$F" --segment "$seg" --travel 2:1 && pass "bad range refused" || fail "range"
expect_exit 0 "$DC" library list --db "$F" && grep -q "12 takes (0 failed)" "$TMP/out" && pass "library list" || fail "list: $(head -2 "$TMP/out")"
expect_exit 0 "$DC" library show --db "$F" --take "$TMP/big/t1.bvh" --format json \
  && python3 -c "import json; j=json.load(open('$TMP/out')); assert j['segments'] and j['segments'][0]['start_label']=='1.1'" \
  && pass "library show" || fail "show"
read -r sf ef <<< "$(q "$F" "SELECT start_frame, end_frame FROM segments WHERE id = $seg" | tr '|' ' ')"
expect_exit 0 "$DC" library export --db "$F" --segment "$seg" -o "$TMP/unit.bvh" \
  && [ "$("$DC" info --json "$TMP/unit.bvh" | python3 -c 'import json,sys; print(json.load(sys.stdin)["frames"])')" = $((ef - sf + 1)) ] \
  && pass "export writes the unit's frames as BVH" || fail "export"
# The exported unit as a --like query (its count 0 is its first frame) finds itself first.
expect_exit 0 "$DC" search --db "$F" --like "$TMP/unit.bvh" --bpm 120 --start 0 --limit 3 --format json \
  && python3 -c "
import json; j=json.load(open('$TMP/out')); r=j['results']
assert j['query_counts']==4 and r[0]['segment']==$seg and r[0]['distance']<0.05, r[:2]" \
  && pass "search --like an exported unit finds that unit first" || fail "--like: $(head -c 600 "$TMP/out") $(head -c 300 "$TMP/err")"
expect_exit 0 "$DC" search --db "$F" --segment "$seg" --limit 2 --format text
grep -q "^  1\. segment" "$TMP/out" && pass "text output ranks the units" || fail "text: $(head -3 "$TMP/out")"
# 10. Cuts given by file (index --segments, the manifest's segments column): the edited boundaries
# are the take's segments, the take is marked edited, a rerun keeps them until the file changes;
# --automatic re-cuts; a file made for no take is reported; a version-1 library is upgraded.
mkdir -p "$TMP/ed"
"$DC" synth -q -o "$TMP/ed/d.bvh" --seed 5 --bpm 120 --start 1.5 --phrases 3
"$DC" synth -q -o "$TMP/ed/e.bvh" --seed 6 --bpm 120 --start 1.5 --phrases 3
"$DC" segment "$TMP/ed/d.bvh" --bpm 120 --start 1.5 --format json -o "$TMP/auto.json"
python3 - "$TMP/auto.json" "$TMP/edited.json" <<'PY' || fail "edit the JSON"
import json, sys
j = json.load(open(sys.argv[1]))
auto = j["boundaries"]
keep = [b for i, b in enumerate(auto) if i != 1 and b["count"] != 11]
keep.append({"count": 11, "cues": [], "score": 0})
keep.sort(key=lambda b: b["count"])
j.update(source="edited", automatic_boundaries=auto, boundaries=keep)
j["input"]["path"] = "elsewhere/d.bvh"  # found by its content hash, not its path
json.dump(j, open(sys.argv[2], "w"))
print(" ".join(str(b["count"]) for b in keep), file=open(sys.argv[2] + ".counts", "w"))
PY
want=$(cat "$TMP/edited.json.counts")
ED="$TMP/ed.sqlite"
starts() { q "$ED" "SELECT group_concat(start_count, ' ') FROM (SELECT s.start_count FROM segments s JOIN takes t ON t.id = s.take_id WHERE t.path LIKE '%/d.bvh' AND s.start_count > 0 ORDER BY s.position)"; }
want_inner=$(for c in $want; do [ "$c" -gt 0 ] && printf '%s ' "$c"; done | sed 's/ $//')
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5 --segments "$TMP/edited.json" -q
last=$(q "$ED" "SELECT max(end_count) FROM segments s JOIN takes t ON t.id = s.take_id WHERE t.path LIKE '%/d.bvh'")
want_inner=$(for c in $want_inner; do [ "$c" -lt "$last" ] && printf '%s ' "$c"; done | sed 's/ $//')
[ "$(starts)" = "$want_inner" ] && pass "index --segments stores the edited boundaries" || fail "edited starts: $(starts) want $want_inner"
[ "$(q "$ED" "SELECT cut_source FROM takes WHERE path LIKE '%/d.bvh'")" = edited ] \
  && [ "$(q "$ED" "SELECT cut_source FROM takes WHERE path LIKE '%/e.bvh'")" = automatic ] \
  && "$DC" library list --db "$ED" | grep -q "d.bvh .*cut edited" \
  && pass "the library records which cut was edited by hand (and library list says so)" || fail "cut_source: $(q "$ED" "SELECT path, cut_source FROM takes")"
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5
grep -q "unchanged 2" "$TMP/out" && [ "$(starts)" = "$want_inner" ] && pass "a rerun without --segments keeps the edited cut" \
  || fail "rerun: $(cat "$TMP/out") $(starts)"
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5 --alpha 0.3
[ "$(starts)" = "$want_inner" ] && [ "$(q "$ED" "SELECT cut_source FROM takes WHERE path LIKE '%/d.bvh'")" = edited ] \
  && pass "changed parameters re-describe the edited cut, they do not re-cut it" || fail "parameters: $(starts)"
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5 --automatic
[ "$(q "$ED" "SELECT cut_source FROM takes WHERE path LIKE '%/d.bvh'")" = automatic ] && pass "--automatic re-cuts it by the method" || fail "--automatic"
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5 --segments "$TMP/edited.json" -q
"$DC" synth -q -o "$TMP/ed/d.bvh" --seed 7 --bpm 120 --start 1.5 --phrases 3
expect_exit 0 "$DC" index "$TMP/ed" --db "$ED" --bpm 120 --start 1.5
grep -q "warning: .*d.bvh: the file changed" "$TMP/err" && [ "$(q "$ED" "SELECT cut_source FROM takes WHERE path LIKE '%/d.bvh'")" = automatic ] \
  && pass "a changed take drops its edited cut, with a warning" || fail "changed take: $(cat "$TMP/err")"
expect_exit 1 "$DC" index "$TMP/ed/e.bvh" --db "$TMP/ed2.sqlite" --bpm 120 --start 1.5 --segments "$TMP/edited.json"
grep -q "segments .*edited.json: made for elsewhere/d.bvh" "$TMP/err" && pass "a segments file for no take is reported (exit 1)" || fail "unmatched: $(cat "$TMP/err")"
printf 'path,segments\ned/e.bvh,auto.json\n' > "$TMP/ed_manifest.csv"
expect_exit 1 "$DC" index --db "$TMP/ed3.sqlite" --manifest "$TMP/ed_manifest.csv" --bpm 120 --start 1.5
grep -q "failed: .*e.bvh" "$TMP/err" && pass "the manifest's segments file is checked against its take (the take fails, the run goes on)" || fail "manifest segments: $(cat "$TMP/err") $(cat "$TMP/out")"
# A version-1 library (before cut_source): read as it is, upgraded by the next index.
cp "$ED" "$TMP/v1.sqlite"
q "$TMP/v1.sqlite" "ALTER TABLE takes DROP COLUMN cut_source; ALTER TABLE takes DROP COLUMN segments_document; ALTER TABLE takes DROP COLUMN phrase_offset; ALTER TABLE takes DROP COLUMN count_times; UPDATE meta SET value = '1' WHERE key = 'schema_version'" \
  && expect_exit 0 "$DC" library list --db "$TMP/v1.sqlite" && expect_exit 0 "$DC" index "$TMP/ed" --db "$TMP/v1.sqlite" --bpm 120 --start 1.5 -q \
  && [ "$(q "$TMP/v1.sqlite" "SELECT value FROM meta WHERE key='schema_version'")" = 2 ] \
  && [ "$(q "$TMP/v1.sqlite" "SELECT count(*) FROM takes WHERE cut_source = 'automatic'")" = 2 ] \
  && [ "$(q "$TMP/v1.sqlite" "PRAGMA integrity_check")" = ok ] \
  && [ "$(q "$TMP/v1.sqlite" "SELECT count(*) FROM takes WHERE length(count_times) = 8 * num_counts")" = 2 ] \
  && pass "a version-1 library is read, then upgraded in place" || fail "v1 upgrade: $(cat "$TMP/err")"

# 11. A folder's other motion files are found too (.glb here, from cut --format gltf); a .vmd,
# which needs its model, is not.
mkdir -p "$TMP/mixed"
"$DC" synth -q -o "$TMP/mixed/d.bvh" --seed 5 --bpm 120 --start 1.5 --phrases 3
if "$DC" cut "$TMP/mixed/d.bvh" --bpm 120 --start 1.5 --format gltf -o "$TMP/mixed/clips" -q; then
  touch "$TMP/mixed/stray.vmd"
  "$DC" index "$TMP/mixed" --db "$TMP/mixed.sqlite" --bpm 120 --start 1.5 -q > /dev/null 2>&1
  n_glb=$(ls "$TMP/mixed/clips"/*.glb | wc -l)
  [ "$(q "$TMP/mixed.sqlite" "SELECT count(*) FROM takes WHERE path LIKE '%.glb'")" = "$n_glb" ] \
    && [ "$(q "$TMP/mixed.sqlite" "SELECT count(*) FROM takes WHERE path LIKE '%.vmd'")" = 0 ] \
    && [ "$(q "$TMP/mixed.sqlite" "SELECT status FROM takes WHERE path LIKE '%d.bvh'")" = ok ] \
    && pass "a folder's .glb files are indexed beside its .bvh, a .vmd is left to be named" \
    || fail "mixed folder: $(q "$TMP/mixed.sqlite" "SELECT path, status FROM takes")"
else
  fail "cut --format gltf"
fi

finish
