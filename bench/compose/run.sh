#!/usr/bin/env bash
# bench/compose/run.sh: the tables of docs/compose.md ("Measured").
#   1. quality: the naive baseline and compose side by side on the same synthetic library and
#      target songs, scored with the same code, the source takes as the reference; on the tuning
#      seeds (library 1-6, compose 1-3) and on held-out seeds (library 31-36, compose 41-43);
#   (the Perfume table: bench/compose/perfume.sh, with the takes, which are not in the repository)
#   2. speed: a 3-minute dance (360 counts at 120 BPM) from libraries of 250 to 2,000 units.
# usage: bench/compose/run.sh   (BUILD=build folder configured with -DDANCECUT_BUILD_BENCHMARKS=ON [build])
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-$repo/build}
ninja -C "$BUILD" compose_bench > /dev/null
echo "## quality, tuning seeds"
"$BUILD/compose_bench" quality 1 1
echo "## quality, held-out seeds"
"$BUILD/compose_bench" quality 31 41
echo "## speed (one core; load: $(uptime | sed 's/.*load average: //'))"
"$BUILD/compose_bench" speed 250 500 1000 2000
