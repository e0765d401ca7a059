#!/bin/bash
# The synthetic dancer against the frame-rate check: builds bench/tempo/synth_falls.cpp against
# BUILD_DIR/libdancecut.a and runs it (options: see the .cpp's header).
#   bench/tempo/synth_falls.sh [BUILD_DIR] [synth_falls options]
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-$SRC/build}
[ -f "$BUILD/libdancecut.a" ] || { echo "synth_falls.sh: no built libdancecut.a in $BUILD; pass the build dir" >&2; exit 2; }
shift $(( $# >= 1 ? 1 : 0 ))
BIN=$BUILD/bench_synth_falls
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/tempo/synth_falls.cpp" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/tempo/synth_falls.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash) -pthread -o "$BIN"
fi
exec "$BIN" "$@"
