#!/bin/bash
# Motion tempo sweep on synthetic dances (no audio, no aubio): builds bench/tempo/sweep_motion.cpp
# against BUILD_DIR/libdancecut.a and runs it on
#   bench   run.sh's 48 dances (70-180 BPM step 10 x 30/40/60/120 fps, seed (bpm+fps)%7+1,
#           jitter 1 deg, wobble 0.05 beats)
#   seeds   the same grid with 3 other seeds per cell (144 dances)
#   clean   3 seeds per cell, no jitter, no wobble
#   heavy   3 seeds per cell, jitter 1.5 deg, wobble 0.1 beats, 0.04 s behind the beat
#   bench/tempo/sweep_motion.sh [BUILD_DIR] [bench|seeds|clean|heavy|all] [extra sweep_motion options]
set -euo pipefail
SRC=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=${1:-}
if [ -z "$BUILD" ]; then for b in "$SRC/../build-tempo" "$SRC/build"; do [ -x "$b/dancecut" ] && BUILD=$b && break; done; fi
[ -n "$BUILD" ] && [ -f "$BUILD/libdancecut.a" ] || { echo "sweep_motion.sh: no built libdancecut.a; pass the build dir" >&2; exit 2; }
WHICH=${2:-all}
shift $(( $# >= 2 ? 2 : $# ))
BIN=$BUILD/bench_sweep_motion
if [ ! -x "$BIN" ] || [ "$BUILD/libdancecut.a" -nt "$BIN" ] || [ "$SRC/bench/tempo/sweep_motion.cpp" -nt "$BIN" ]; then
  c++ -std=c++20 -O2 -I"$SRC/include" $(pkg-config --cflags eigen3) "$SRC/bench/tempo/sweep_motion.cpp" "$BUILD/libdancecut.a" \
    $(pkg-config --libs sndfile kissfft-float libxxhash) -pthread -o "$BIN"
fi
run() { echo "### $1"; echo; shift; "$BIN" "$@"; echo; }
case $WHICH in bench|all) run "bench: run.sh's 48 dances" --bench-seeds "$@" ;; esac
case $WHICH in seeds|all) run "seeds: 3 other seeds per cell" --seeds 3 --seed-base 10 "$@" ;; esac
case $WHICH in clean|all) run "clean: no jitter, no wobble" --seeds 3 --seed-base 40 --jitter 0 --wobble 0 "$@" ;; esac
case $WHICH in heavy|all) run "heavy: jitter 1.5 deg, wobble 0.1 beats, 0.04 s behind" --seeds 3 --seed-base 70 --jitter 1.5 --wobble 0.1 --behind 0.04 "$@" ;; esac
