#!/usr/bin/env bash
# replay_test.sh REPLAY_BINARY REGRESSIONS_DIR: every kept fuzz input, one process each, under a
# limit of 20 s and 2 GB of address space (a hang or a multi-gigabyte allocation fails the test,
# as it does under libFuzzer's -timeout and -rss_limit_mb), then 100 random inputs in one process.
set -u
bin=$1
dir=$2
limit_kb=$((2 * 1024 * 1024))
# AddressSanitizer reserves terabytes of address space: no ulimit -v under DANCECUT_SANITIZE.
ulimit_or_not() { [ -n "${ASAN_OPTIONS:-}${LSAN_OPTIONS:-}" ] || ulimit -v $limit_kb; }
status=0
n=0
for f in "$dir"/*; do
  [ -f "$f" ] || continue
  n=$((n + 1))
  if ! (ulimit_or_not; timeout 20 "$bin" "$f" 2> /dev/null); then
    echo "FAIL: $(basename "$f"): crash, hang (> 20 s) or allocation over 2 GB (status $?)" >&2
    status=1
  fi
done
[ $n -gt 0 ] || { echo "FAIL: no regression inputs in $dir" >&2; exit 1; }
echo "replayed $n regression inputs"
if ! (ulimit_or_not; timeout 120 "$bin" --random 100 10 2> /dev/null); then
  echo "FAIL: a random input crashed, hung or allocated over 2 GB; rerun: $bin --random 100 10" >&2
  status=1
fi
exit $status
