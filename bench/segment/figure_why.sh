#!/bin/bash
# Builds bench/segment/figure_why.cpp against BUILD_DIR/libdancecut.a and prints, for every inner
# unit start of a kind (a new arm figure by default) in a suite's wide / wide_b dances, what the
# arm cues read there (docs/evaluation.md "A new figure on the held-out family").
#   bench/segment/figure_why.sh [BUILD_DIR] SUITE [--all] [--kind K] [OPTION=VALUE ...]
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build}
[ -f "$BUILD/libdancecut.a" ] || { echo "figure_why.sh: no built libdancecut.a in $BUILD; pass the build dir" >&2; exit 2; }
shift $(( $# >= 1 ? 1 : 0 ))
BIN=$BUILD/bench_figure_why
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/segment/figure_why.cpp" -nt "$BIN" ] || [ "$SRC/bench/segment/suites.h" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/segment/figure_why.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash) -pthread -o "$BIN"
fi
exec "$BIN" "$@"
