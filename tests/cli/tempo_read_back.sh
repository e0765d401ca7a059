# Sourced by the composed-dance tempo tests (after lib.sh): expect_tempo_read_back BVH BPM LABEL
# reads BVH with `dancecut tempo` and passes when it says BPM within 1 BPM and count 0 within
# 1/4 beat of 1 s (the compose target's count 0 in these tests; issue 14's floor).
expect_tempo_read_back() {
  local bvh=$1 bpm=$2 label=$3 got c0
  expect_exit 0 "$DC" tempo "$bvh" --format json -o "$TMP/read_back.json" || { fail "tempo on $label"; return; }
  read -r got c0 < <(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d['bpm'], (d['count0_s'] - 1.0) * float(sys.argv[2]) / 60.0)" "$TMP/read_back.json" "$bpm")
  if python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) <= 1 and abs(float(sys.argv[3])) <= 0.25 else 1)" "$got" "$bpm" "$c0"; then
    pass "$label: $got BPM, count 0 $c0 beats off"
  else
    fail "$label read $got BPM, count 0 $c0 beats off (want within 1 BPM and 1/4 beat)"
  fi
}
