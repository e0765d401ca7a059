#!/usr/bin/env bash
# bench/python/run.sh: dancecut.read (Python) against `dancecut info` (CLI) on the same files; the
# table in docs/python.md comes from here.
#
# usage: bench/python/run.sh [FILE...]   (default: the shipped CMU take, and the shared takes when present)
#   BUILD     build folder with the CLI and the Python package [build in the repository]
#   DATA_DIR  the shared dance data [../shared/data]
#   RUNS      runs per file; medians are reported [5]
#   BIG_MB    also a big file: the shipped CMU take's frames repeated to this size, in WORK [50; 0 = none]
#   WORK      where the big file goes [/tmp/dancecut-bench]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-$repo/build}
DATA_DIR=${DATA_DIR:-$(dirname "$repo")/shared/data}
RUNS=${RUNS:-5}
BIG_MB=${BIG_MB:-50}
WORK=${WORK:-/tmp/dancecut-bench}
cmake --build "$BUILD" --target dancecut_cli dancecut_python > /dev/null
py=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$BUILD/CMakeCache.txt")
[ -n "$py" ] || { echo "run.sh: $BUILD has no Python package (DANCECUT_BUILD_PYTHON)" >&2; exit 2; }
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  files=("$repo/examples/data/cmu_05_02.bvh")
  for f in "$DATA_DIR/perfume/aachan.bvh" "$DATA_DIR/bandai_namco/dataset-1_dance-short_normal_001.bvh" \
           "$DATA_DIR/cmu_dance/05_06.bvh"; do
    [ -f "$f" ] && files+=("$f")
  done
fi
if [ "$BIG_MB" -gt 0 ]; then
  mkdir -p "$WORK"
  big="$WORK/cmu_05_02_${BIG_MB}mb.bvh"
  if [ ! -f "$big" ]; then  # the header, then the motion rows again and again, with the new frame count
    src="$repo/examples/data/cmu_05_02.bvh"
    at=$(grep -n '^Frame Time' "$src" | cut -d: -f1)
    rows=$(tail -n +$((at + 1)) "$src" | grep -c .)
    bytes=$(tail -n +$((at + 1)) "$src" | wc -c)
    reps=$(( (BIG_MB * 1000000 + bytes - 1) / bytes ))
    { head -n $((at - 2)) "$src"; echo "Frames: $((rows * reps))"; sed -n "${at}p" "$src"
      for _ in $(seq "$reps"); do tail -n +$((at + 1)) "$src" | grep .; done; } > "$big.tmp" && mv "$big.tmp" "$big"
  fi
  files+=("$big")
fi
PYTHONPATH="$BUILD/python" "$py" "$here/read_bench.py" --cli "$BUILD/dancecut" --runs "$RUNS" "${files[@]}"
