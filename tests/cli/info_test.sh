#!/usr/bin/env bash
# dancecut info: text and --json output on the shipped example, the fixtures and (when present)
# every BVH in ../shared/data; exit 2 with file:line on bad files; no crash on junk.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib.sh"
EX="$SRC/examples/data/cmu_05_02.bvh"
DATA="$SRC/tests/unit/data"
header_frames() { awk 'toupper($1) == "FRAMES:" { print $2; exit }' "$1" | tr -d '\r'; }
have_python=0; command -v python3 > /dev/null && have_python=1

# --help on the subcommand.
if expect_exit 0 "$DC" info --help; then
  grep -q -- "--json" "$TMP/out" && pass "info --help" || fail "info --help does not list --json"
fi

# Text form.
if expect_exit 0 "$DC" info "$EX"; then
  frames=$(header_frames "$EX")
  grep -Eq "frames +$frames at" "$TMP/out" || fail "text output does not say $frames frames: $(cat "$TMP/out")"
  grep -q "31 (+ 7 End Sites = 38 points)" "$TMP/out" || fail "text output joint count: $(grep joints "$TMP/out")"
  grep -q "left_elbow=LeftForeArm" "$TMP/out" || fail "text output roles: $(grep roles "$TMP/out")"
  grep -q "up axis y" "$TMP/out" || fail "text output up axis"
  pass "info text"
fi

# JSON form: format name and version, counts that match the file, roles.
check_json() {  # file expected_frames expected_convention
  python3 - "$TMP/out" "$2" "$3" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
want_frames, want_conv = int(sys.argv[2]), sys.argv[3]
errs = []
if j.get("format") != "dancecut-info" or j.get("version") != 1: errs.append("format/version %r %r" % (j.get("format"), j.get("version")))
if j["frames"] != want_frames: errs.append("frames %r != %r" % (j["frames"], want_frames))
if j["role_convention"] != want_conv: errs.append("convention %r != %r" % (j["role_convention"], want_conv))
if j["roles_missing"]: errs.append("roles missing: %r" % j["roles_missing"])
if j["points"] != j["joints"] + j["end_sites"] or len(j["skeleton"]) != j["points"]: errs.append("point counts")
if j["channels"] != sum(len(p["channels"]) for p in j["skeleton"]): errs.append("channel count")
if abs(j["fps"] * j["frame_time_s"] - 1) > 1e-9: errs.append("fps")
if j["frames"] > 0 and abs(j["duration_s"] - (j["frames"] - 1) * j["frame_time_s"]) > 1e-9: errs.append("duration")
if not (1.2 < j["body"]["height_m"] < 2.2): errs.append("height_m %r" % j["body"]["height_m"])
if j["body"]["up_axis"] != "y": errs.append("up axis %r" % j["body"]["up_axis"])
if "present" not in j["reference_pose"]: errs.append("reference_pose")
if errs: print("; ".join(errs)); sys.exit(1)
PY
}
if [ $have_python = 1 ]; then
  for f in "$EX" "$DATA"/perfume_like.bvh "$DATA"/cmu_like.bvh "$DATA"/bandai_namco_like.bvh "$DATA"/mixamo_like.bvh; do
    case $(basename "$f") in
      perfume*) conv=perfume ;; bandai*) conv=bandai_namco ;; mixamo*) conv=mixamo ;; *) conv=cmu ;;
    esac
    if expect_exit 0 "$DC" info --json "$f"; then
      msg=$(check_json "$f" "$(header_frames "$f")" "$conv") && pass "info --json $(basename "$f")" || fail "info --json $(basename "$f"): $msg"
    fi
  done
  # Threads do not change the output (read_s aside).
  "$DC" info --json --threads 1 "$EX" | grep -v read_s > "$TMP/t1"
  "$DC" info --json --threads 2 "$EX" | grep -v read_s > "$TMP/t2"
  cmp -s "$TMP/t1" "$TMP/t2" && pass "--threads 1 and 2 agree" || fail "--threads 1 and 2 differ"
  # The perfume-like fixture starts with a T-pose frame.
  "$DC" info --json "$DATA/perfume_like.bvh" > "$TMP/out"
  python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j["reference_pose"]["present"] and j["reference_pose"]["frame"] == 0 else 1)' "$TMP/out" \
    && pass "reference pose reported" || fail "reference pose not reported for perfume_like.bvh"
else
  echo "skip: JSON checks (no python3)"
fi

# --joints mapping for unknown names.
cat > "$TMP/joints.json" <<'JSON'
{"hips": "Pelvis_Bone", "chest": "Torso_Bone", "neck": "Collar_Bone", "head": "Skull",
 "left_shoulder": "L_Upper", "left_elbow": "L_Lower", "left_wrist": "L_Palm",
 "right_shoulder": "R_Upper", "right_elbow": "R_Lower", "right_wrist": "R_Palm",
 "left_hip": "L_Thigh_Bone", "left_knee": "L_Shin_Bone", "left_ankle": "L_Heel", "left_toe": "L_Ball",
 "right_hip": "R_Thigh_Bone", "right_knee": "R_Shin_Bone", "right_ankle": "R_Heel", "right_toe": "R_Ball"}
JSON
# Names in no table: the structure finds the body and info says so, with how sure it is.
if expect_exit 0 "$DC" info "$DATA/custom_zup_inch.bvh"; then
  # Every role is found: the head bone sits on the collar, so the neck is the collar point.
  grep -q "missing roles" "$TMP/out" && fail "unknown names: roles missing: $(grep 'missing roles' "$TMP/out")"
  grep -q "neck=Collar_Bone" "$TMP/out" && pass "a skeleton without a neck joint: the neck is the collar point" \
    || fail "neck not found: $(grep roles "$TMP/out")"
  grep -q "left_elbow=L_Lower" "$TMP/out" && grep -Eq "found by +structure \(confidence >= [0-9.]+\)" "$TMP/out" \
    && pass "unknown names: found by structure" || fail "structure roles not reported: $(cat "$TMP/out")"
fi
# A skeleton that is no body: a clear message and the --joints hint.
printf 'HIERARCHY\nROOT s0\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n JOINT s1\n {\n  OFFSET 0 0 10\n  CHANNELS 1 Yrotation\n  End Site\n  {\n   OFFSET 0 0 5\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0\n' > "$TMP/snake.bvh"
if expect_exit 0 "$DC" info "$TMP/snake.bvh"; then
  grep -q "not humanoid" "$TMP/out" && grep -q -- "--joints" "$TMP/out" && pass "non-humanoid message" \
    || fail "non-humanoid message: $(cat "$TMP/out")"
fi
if expect_exit 0 "$DC" info --joints "$TMP/joints.json" "$DATA/custom_zup_inch.bvh"; then
  grep -q "missing roles" "$TMP/out" && fail "--joints mapping left roles missing: $(cat "$TMP/out")" || pass "--joints"
  grep -q "left_elbow=L_Lower" "$TMP/out" || fail "--joints: left_elbow not mapped"
  grep -q "up axis z" "$TMP/out" || fail "Z-up fixture not reported as up axis z"
  grep -q "inch" "$TMP/out" || fail "inch fixture not guessed as inch"
fi
echo '{"left_elbw": "L_Lower"}' > "$TMP/bad.json"
if expect_exit 2 "$DC" info --joints "$TMP/bad.json" "$DATA/custom_zup_inch.bvh"; then
  grep -q "bad.json" "$TMP/err" && grep -q "left_elbw" "$TMP/err" && pass "bad --joints file" || fail "bad --joints message: $(cat "$TMP/err")"
fi

# Bad input: exit 2 with file:line on stderr, nothing on stdout.
printf 'HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 2 Xposition Yposition\n}\nMOTION\nFrames: 2\nFrame Time: 0.1\n1 2\n3\n' > "$TMP/short.bvh"
if expect_exit 2 "$DC" info "$TMP/short.bvh"; then
  grep -q "short.bvh:11:" "$TMP/err" && pass "short row: file:line" || fail "short row message: $(cat "$TMP/err")"
  [ -s "$TMP/out" ] && fail "stdout not empty on error"
fi
if expect_exit 2 "$DC" info --json "$TMP/short.bvh"; then
  grep -q "short.bvh:11:" "$TMP/err" && pass "short row --json: file:line" || fail "--json error message: $(cat "$TMP/err")"
fi
if expect_exit 2 "$DC" info "$TMP/does-not-exist.bvh"; then
  grep -q "does-not-exist.bvh" "$TMP/err" && pass "missing file" || fail "missing file message: $(cat "$TMP/err")"
fi
expect_exit 2 "$DC" info && pass "no file argument: usage error"
expect_exit 2 "$DC" info "$TMP" && pass "a folder"

# Junk never crashes (exit 2, not a signal) and is named.
head -c 65536 "$DC" > "$TMP/junk.bvh"
if expect_exit 2 "$DC" info "$TMP/junk.bvh"; then
  grep -q "junk.bvh:1:" "$TMP/err" && pass "binary junk" || fail "junk message: $(cat "$TMP/err")"
fi
: > "$TMP/empty.bvh"
if expect_exit 2 "$DC" info "$TMP/empty.bvh"; then
  grep -q "empty" "$TMP/err" && pass "empty file" || fail "empty file message: $(cat "$TMP/err")"
fi

# Every BVH in ../shared/data reads, with the right frame count and every role found.
if [ -n "$SHARED" ] && [ -d "$SHARED" ] && [ $have_python = 1 ]; then
  n=0
  while IFS= read -r -d '' f; do
    case $f in */perfume/*) conv=perfume ;; */bandai_namco/*) conv=bandai_namco ;; */cmu_dance/*) conv=cmu ;; *) conv=- ;; esac
    [ "$conv" = - ] && continue
    if expect_exit 0 "$DC" info --json "$f"; then
      msg=$(check_json "$f" "$(header_frames "$f")" "$conv") || fail "shared $(basename "$f"): $msg"
    fi
    n=$((n + 1))
  done < <(find "$SHARED" -name '*.bvh' -print0)
  pass "shared data: $n files"
else
  echo "skip: shared data checks (../shared/data absent or no python3)"
fi

finish
