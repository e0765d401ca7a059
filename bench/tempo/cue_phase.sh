#!/bin/bash
# Builds bench/tempo/cue_phase.cpp against BUILD_DIR/libdancecut.a and runs it:
#   bench/tempo/cue_phase.sh BUILD_DIR FILE BPM COUNT0_S [FROM_S [TO_S]]
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:?usage: cue_phase.sh BUILD_DIR FILE BPM COUNT0_S [FROM_S [TO_S]]}
shift
BIN=$BUILD/bench_cue_phase
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/tempo/cue_phase.cpp" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/tempo/cue_phase.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash assimp) -pthread -o "$BIN"
fi
exec "$BIN" "$@"
