#!/usr/bin/env bash
# run_fuzz.sh [SECONDS] [BUILD_DIR]: a bounded libFuzzer run of the BVH reader (ASan + UBSan), or
# with FUZZ_TARGET=analysis_fuzz of the whole analysis on generated takes (seeded from
# tests/fuzz/regressions/; keep an input that finds something there, it becomes a ctest case).
#
#   SECONDS    total fuzzing time (-max_total_time; default 60)
#   BUILD_DIR  clang build folder (default: build-fuzz beside the repository, i.e. ../build-fuzz)
#
# Self-contained: configures (clang, DANCECUT_BUILD_FUZZ=ON, DANCECUT_SANITIZE=ON, no tests or
# CLI) and builds the harness, seeds a fresh corpus in a temporary folder from the shipped
# example, the unit-test fixtures (tests/unit/data/*.bvh) and the first KB of every BVH under
# ../shared/data when it is present, then fuzzes for SECONDS. Exit status 0 when nothing was
# found; otherwise libFuzzer's status, with the crashing input saved in BUILD_DIR/fuzz-artifacts/.
# Environment: FUZZ_JOBS (parallel fuzzing jobs, default 1), FUZZ_CORPUS_KEEP=DIR (copy the final
# corpus there), DANCECUT_SHARED_DATA_DIR (default ../shared/data), CC/CXX (default clang/clang++).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
seconds=${1:-60}
build=${2:-$(dirname "$repo")/build-fuzz}
shared=${DANCECUT_SHARED_DATA_DIR:-$(dirname "$repo")/shared/data}
jobs=${FUZZ_JOBS:-1}
case $seconds in ''|*[!0-9]*) echo "run_fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac

command -v "${CXX:-clang++}" > /dev/null || { echo "run_fuzz.sh: ${CXX:-clang++} not found (apt-get install clang)" >&2; exit 2; }
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER="${CC:-clang}" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" \
    -DDANCECUT_BUILD_FUZZ=ON -DDANCECUT_SANITIZE=ON -DDANCECUT_BUILD_TESTS=OFF -DDANCECUT_BUILD_CLI=OFF > "$build.configure.log" 2>&1 \
    || { cat "$build.configure.log" >&2; exit 1; }
fi
target=${FUZZ_TARGET:-bvh_reader_fuzz}
cmake --build "$build" --target "$target" -j "${FUZZ_BUILD_JOBS:-1}"

corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
n=0
seed() { cp "$1" "$corpus/seed_$n.bvh"; n=$((n + 1)); }
if [ "$target" = analysis_fuzz ]; then
  for f in "$here"/regressions/*; do [ -f "$f" ] && seed "$f"; done
fi
for f in "$repo"/examples/data/*.bvh "$repo"/tests/unit/data/*.bvh; do [ -f "$f" ] && seed "$f"; done
# The example cut short too, so the hierarchy-only and motion-start paths are seeded.
for f in "$repo"/examples/data/*.bvh; do head -c 1024 "$f" > "$corpus/seed_head_$n.bvh"; n=$((n + 1)); done
if [ -d "$shared" ]; then
  while IFS= read -r -d '' f; do head -c 1024 "$f" > "$corpus/seed_$n.bvh"; n=$((n + 1)); done < <(find "$shared" -name '*.bvh' -print0)
fi
echo "run_fuzz.sh: $n seed files, fuzzing for $seconds s in $build"

artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
status=0
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
      -artifact_prefix="$artifacts/")
[ "$jobs" -gt 1 ] && args+=(-jobs="$jobs" -workers="$jobs")
(cd "$build" && "./$target" "${args[@]}" "$corpus") || status=$?
if [ -n "${FUZZ_CORPUS_KEEP:-}" ]; then mkdir -p "$FUZZ_CORPUS_KEEP" && cp -r "$corpus"/. "$FUZZ_CORPUS_KEEP"/; fi
if [ $status -ne 0 ]; then
  echo "run_fuzz.sh: the fuzzer found a problem (status $status); inputs in $artifacts:" >&2
  ls -l "$artifacts" >&2
fi
exit $status
