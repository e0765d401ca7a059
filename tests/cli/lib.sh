# Shared helpers for the CLI tests: source it, with the dancecut binary as $1 of the test.
set -u
DC=${1:?usage: test.sh path/to/dancecut}
SHARED=${DANCECUT_SHARED_DATA_DIR:-}
SRC=${DANCECUT_SOURCE_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
FAILS=0
fail() { echo "FAIL: $*" >&2; FAILS=$((FAILS + 1)); }
pass() { echo "ok: $*"; }
# expect_exit CODE cmd... : runs cmd, checks its exit code; stdout in $TMP/out, stderr in $TMP/err
expect_exit() {
  local want=$1; shift
  "$@" > "$TMP/out" 2> "$TMP/err"
  local got=$?
  if [ "$got" -ne "$want" ]; then fail "exit $got (want $want): $* :: $(head -c 400 "$TMP/err")"; return 1; fi
  return 0
}
need_shared() { [ -n "$SHARED" ] && [ -e "$SHARED/$1" ] || { echo "skip: shared data $1 absent"; exit 77; }; }
finish() { if [ "$FAILS" -ne 0 ]; then echo "$FAILS failure(s)" >&2; exit 1; fi; echo "all passed"; exit 0; }
