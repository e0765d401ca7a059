#!/bin/bash
# Builds bench/segment/landing_check.cpp against BUILD_DIR/libdancecut.a and prints the landing
# detector's spurious and missed landings and its timing error against the synthetic dancer's
# planned landings (docs/features.md, "Foot contact"). MODE: a suite set of cue_suite.sh
# (bench/segment/suites.h: tune, tunex, tunex2, heldout, fresh, fresh2, fresh3, all).
#   bench/segment/landing_check.sh [BUILD_DIR] MODE [--steady] [window=BEATS] [OPTION=VALUE ...]
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build}
[ -f "$BUILD/libdancecut.a" ] || { echo "landing_check.sh: no built libdancecut.a in $BUILD; pass the build dir" >&2; exit 2; }
shift $(( $# >= 1 ? 1 : 0 ))
BIN=$BUILD/bench_landing_check
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/segment/landing_check.cpp" -nt "$BIN" ] || [ "$SRC/bench/segment/suites.h" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/segment/landing_check.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash) -pthread -o "$BIN"
fi
exec "$BIN" "$@"
