#!/usr/bin/env bash
# bench/io/run.sh: the time to read one take as BVH and as glTF 2.0 binary (written from the BVH
# by our exporter), and any other motion files given, side by side in one run
# (docs/formats/motion-files.md).
#
# usage: bench/io/run.sh [FILE.bvh [OTHER_MOTION_FILE...]]
#   default FILE.bvh: the CMU take 05_02 of ../shared/data, else the shipped example
#   BUILD   build folder (Release, DANCECUT_BUILD_BENCHMARKS=ON) [../build-bench beside the repo]
#   REPS    repetitions; medians are reported [5]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-$(dirname "$repo")/build-bench}
REPS=${REPS:-5}
file=${1:-$(dirname "$repo")/shared/data/cmu_dance/05_02.bvh}
shift || true
[ -f "$file" ] || file=$repo/examples/data/cmu_05_02.bvh
cmake -S "$repo" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDANCECUT_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$BUILD" --target format_read_bench > /dev/null
"$BUILD/format_read_bench" "$file" "$@" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.5
