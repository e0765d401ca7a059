#!/bin/bash
# Builds bench/segment/cue_suite.cpp against BUILD_DIR/libdancecut.a and prints the tuning and
# held-out tables of docs/evaluation.md (recall of inner unit starts by kind of change).
#   bench/segment/cue_suite.sh [BUILD_DIR] [tune|tunex|tunex2|tunex3|tunex4|heldout|fresh|fresh2|fresh3|all] [--defaults] [--method M] [--misses] [OPTION=VALUE ...]
#   bench/segment/cue_suite.sh [BUILD_DIR] takes BPM START LAST_COUNT A.bvh B.bvh ... [--defaults] [OPTION=VALUE ...]
# (the agreement across takes of one choreography, docs/evaluation.md "Agreement across takes").
# Both start from every cue on (the defaults plus the footwork cue, every_cue_options());
# --defaults starts from the library's defaults.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build}
[ -f "$BUILD/libdancecut.a" ] || { echo "cue_suite.sh: no built libdancecut.a in $BUILD; pass the build dir" >&2; exit 2; }
shift $(( $# >= 1 ? 1 : 0 ))
BIN=$BUILD/bench_cue_suite
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/segment/cue_suite.cpp" -nt "$BIN" ] || [ "$SRC/bench/segment/suites.h" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/segment/cue_suite.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash) -pthread -o "$BIN"
fi
exec "$BIN" "$@"
