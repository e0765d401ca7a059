#!/usr/bin/env bash
# bench/reader/run.sh: the BVH reader against its peers, side by side in one run, plus forward
# kinematics frames/s. Prints markdown tables (the ones in docs/performance.md come from here).
#
# usage: bench/reader/run.sh        (no arguments; everything through the environment)
#   BUILD       build folder for dancecut (Release, benchmarks on) [../build-bench beside the repo]
#   PEERS_DIR   the peer readers and make_big.sh [../shared/bench/peers]
#   DATA_DIR    the shared dance data [../shared/data]
#   WORK        where the big files go [/tmp/dancecut-bench]
#   PEERS       peers to time [floor assimp three]; three runs only if node finds three.js
#   RUNS        runs per reader; medians are reported [3]
#   THREE_RUNS  runs of the three.js peer, which is slow [RUNS]
#   TARGET_MB   size of the big file [100]
#   PEERS_NODE_DIR  folder with node_modules/three [/tmp/peers-node, else the repo's viewer/]
#
# Source of the big file: the Perfume take A_test.bvh (72 channels at 40 fps) repeated to
# TARGET_MB, or the CMU take 05_02 (96 channels at 120 fps) when Perfume is absent, or the
# shipped example (the same CMU take) when ../shared is absent altogether. The FK file is 10
# minutes of the same source.
set -euo pipefail
export LC_ALL=C
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
BUILD=${BUILD:-$(dirname "$repo")/build-bench}
PEERS_DIR=${PEERS_DIR:-$(dirname "$repo")/shared/bench/peers}
DATA_DIR=${DATA_DIR:-$(dirname "$repo")/shared/data}
WORK=${WORK:-/tmp/dancecut-bench}
PEERS=${PEERS:-"floor assimp three"}
RUNS=${RUNS:-3}
TARGET_MB=${TARGET_MB:-100}
mkdir -p "$WORK"

# ---- build -----------------------------------------------------------------------------------
gen=(); command -v ninja > /dev/null && gen=(-G Ninja)
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$BUILD" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DDANCECUT_BUILD_BENCHMARKS=ON \
    -DDANCECUT_BUILD_TESTS=OFF > "$WORK/configure.log" 2>&1 || { cat "$WORK/configure.log" >&2; exit 1; }
else  # an existing build folder (any build type): just make sure the benchmarks are on
  cmake -S "$repo" -B "$BUILD" -DDANCECUT_BUILD_BENCHMARKS=ON > "$WORK/configure.log" 2>&1 \
    || { cat "$WORK/configure.log" >&2; exit 1; }
fi
build_type=$(awk -F= '/^CMAKE_BUILD_TYPE:/{print $2}' "$BUILD/CMakeCache.txt")
cmake --build "$BUILD" --target dancecut_cli reader_bench -j "${BUILD_JOBS:-1}" > "$WORK/build.log" 2>&1 \
  || { tail -40 "$WORK/build.log" >&2; exit 1; }
DC="$BUILD/dancecut"
peers_build="$BUILD/peers"
have_peers=0
if [ -d "$PEERS_DIR" ]; then
  make -s -C "$PEERS_DIR" BUILD="$peers_build" > "$WORK/peers-build.log" 2>&1 && have_peers=1 \
    || echo "note: the peers did not build (see $WORK/peers-build.log); timing dancecut alone" >&2
fi

# ---- data ------------------------------------------------------------------------------------
if [ -f "$DATA_DIR/perfume/A_test.bvh" ]; then src="$DATA_DIR/perfume/A_test.bvh"
elif [ -f "$DATA_DIR/cmu_dance/05_02.bvh" ]; then src="$DATA_DIR/cmu_dance/05_02.bvh"
else src="$repo/examples/data/cmu_05_02.bvh"; fi
base=$(basename "$src" .bvh)
# Minutes of the source that make about TARGET_MB: bytes per frame x frames per minute.
read -r frames ftime < <(awk '$1=="Frames:"{f=$2} /Frame Time:/{t=$3} END{print f, t}' "$src" | tr -d '\r')
bytes=$(stat -c %s "$src")
minutes=$(awk -v mb="$TARGET_MB" -v f="$frames" -v t="$ftime" -v b="$bytes" 'BEGIN{printf("%d", mb * 1e6 / (b / f) * t / 60 + 0.5)}')
make_big() {  # minutes -> path
  local out="$WORK/${base}_$1min.bvh"
  if [ ! -f "$out" ]; then
    if [ -x "$PEERS_DIR/make_big.sh" ]; then "$PEERS_DIR/make_big.sh" "$WORK" "$src" "$1" > /dev/null
    else  # the same construction as make_big.sh: the hierarchy, then the rows repeated
      awk -v minutes="$1" -v out="$out" '{ sub(/\r$/, "") } s==0 { h[++nh]=$0; if ($1=="MOTION") s=1; next }
        s==1 && $1=="Frames:" { s=2; next } s==2 && /Frame Time:/ { t=$3; s=3; next } s==3 && NF { m[++nm]=$0 }
        END { n=int(minutes*60/t+0.5); for(i=1;i<=nh;i++) print h[i] > out; print "Frames: " n > out
              print "Frame Time: " t > out; for(i=0;i<n;i++) print m[i%nm+1] > out }' "$src"
    fi
  fi
  echo "$out"
}
big=$(make_big "$minutes")
fkfile=$(make_big 10)
big_bytes=$(stat -c %s "$big")
big_mb=$(awk -v b="$big_bytes" 'BEGIN{printf("%.1f", b/1e6)}')
read -r big_frames big_channels < <("$DC" info --json "$big" | awk -F'[:,]' '!f && /"frames"/{f=$2} !c && /"channels": [0-9]/{c=$2} END{print f+0, c+0}')
motion_mb=$(awk -v f="$big_frames" -v c="$big_channels" 'BEGIN{printf("%.1f", f*c*8/1e6)}')
budget_mb=$(awk -v m="$motion_mb" -v b="$big_mb" 'BEGIN{printf("%.1f", 1.5*(m+b))}')

# ---- timing ----------------------------------------------------------------------------------
node_dir=${PEERS_NODE_DIR:-/tmp/peers-node}
[ -f "$node_dir/node_modules/three/examples/jsm/loaders/BVHLoader.js" ] || node_dir="$repo/viewer"
export PEERS_NODE_DIR=$node_dir
cmd_for() {  # name -> CMD array; returns 1 if unavailable
  case $1 in
    dancecut-1t) CMD=("$DC" info --json --threads 1 "$big") ;;
    dancecut-2t) CMD=("$DC" info --json --threads 2 "$big") ;;
    floor)  [ $have_peers = 1 ] || return 1; CMD=("$peers_build/fromchars_floor" "$big") ;;
    assimp) [ $have_peers = 1 ] && [ -x "$peers_build/assimp_load" ] || return 1; CMD=("$peers_build/assimp_load" "$big") ;;
    three)  command -v node > /dev/null && [ -f "$node_dir/node_modules/three/examples/jsm/loaders/BVHLoader.js" ] || return 1
            CMD=(node "$PEERS_DIR/three_bvh.mjs" "$big") ;;
    *) return 1 ;;
  esac
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else printf("%.6f\n",(a[NR/2]+a[NR/2+1])/2) }'; }
cat "$big" > /dev/null  # warm cache: every number is warm-cache
declare -A LOAD WALL RSS
readers=(dancecut-1t dancecut-2t)
for p in $PEERS; do readers+=("$p"); done
for r in "${readers[@]}"; do
  cmd_for "$r" || { echo "note: $r unavailable, skipped" >&2; continue; }
  loads=(); walls=(); rsss=()
  runs=$RUNS
  [ "$r" = three ] && runs=${THREE_RUNS:-$RUNS}  # 20-120 s a run on 100 MB
  for ((i = 1; i <= runs; i++)); do
    t0=$EPOCHREALTIME
    /usr/bin/time -f '%M' -o "$WORK/time.$r" "${CMD[@]}" > "$WORK/out.$r" 2> "$WORK/err.$r" \
      || { echo "$r failed: $(tail -3 "$WORK/err.$r")" >&2; continue 2; }
    t1=$EPOCHREALTIME
    walls+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN{printf("%.4f", b-a)}')")
    rsss+=("$(tail -1 "$WORK/time.$r")")
    case $r in
      dancecut-*) loads+=("$(awk -F'[:,}]' '/"read_s"/{print $2+0; exit}' "$WORK/out.$r")") ;;
      *) loads+=("$(sed -n 's/.*load_s=\([^ ]*\).*/\1/p' "$WORK/out.$r")") ;;
    esac
  done
  LOAD[$r]=$(median "${loads[@]}"); WALL[$r]=$(median "${walls[@]}"); RSS[$r]=$(median "${rsss[@]}")
done

echo "### Reading a ${big_mb} MB BVH ($(basename "$big"): $big_frames frames x $big_channels channels)"
echo
echo "Machine: $(nproc) CPUs, $(awk -F': ' '/model name/{print $2; exit}' /proc/cpuinfo); $(date -u +%Y-%m-%d); dancecut built $build_type."
echo "Medians of $RUNS runs (three.js: ${THREE_RUNS:-$RUNS}), warm page cache."
echo "load s = the reader's own timer (dancecut: read_s of \`info --json\`, file read + parse + checks;"
echo "peers: their load_s); wall s = the whole process. MB = 10^6 bytes."
echo
echo "| reader | load s | MB/s (load) | wall s | vs floor (load) | vs assimp (load) | peak RSS MB | RSS / budget |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for r in "${readers[@]}"; do
  [ -n "${LOAD[$r]:-}" ] || continue
  awk -v r="$r" -v l="${LOAD[$r]}" -v w="${WALL[$r]}" -v rss="${RSS[$r]}" -v mb="$big_mb" -v fl="${LOAD[floor]:-}" \
      -v as="${LOAD[assimp]:-}" -v budget="$budget_mb" 'BEGIN{
    vf = (fl == "") ? "-" : sprintf("%.2fx", fl / l); va = (as == "") ? "-" : sprintf("%.1fx", as / l)
    printf("| %s | %.3f | %.0f | %.3f | %s | %s | %.0f | %.2f |\n", r, l, mb / l, w, vf, va, rss / 1024, rss / 1024 / budget)
  }'
done
echo
echo "vs floor / vs assimp: how many times faster than that reader (>1 = faster). Goals: >= 1x the"
echo "floor, >= 6x assimp. Memory budget = 1.5 x (motion array $motion_mb MB as doubles + file $big_mb MB) = $budget_mb MB;"
echo "RSS / budget <= 1 meets it."
echo

# ---- in-memory parse and forward kinematics -----------------------------------------------------
fk_frames=$(awk '$1=="Frames:"{print $2; exit}' "$fkfile")
echo "### In memory (Google Benchmark): parsing, and FK over every frame of 10 minutes ($(basename "$fkfile"), $fk_frames frames)"
echo
"$BUILD/reader_bench" "$fkfile" --benchmark_repetitions="$RUNS" --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$WORK/reader_bench.json" 2> "$WORK/reader_bench.err" || { cat "$WORK/reader_bench.err" >&2; exit 1; }
echo "| benchmark | median ms | throughput |"
echo "|---|---:|---|"
python3 - "$WORK/reader_bench.json" "$(stat -c %s "$fkfile")" <<'PY' 2>/dev/null || awk '/"name"/' "$WORK/reader_bench.json"
import json, sys
j = json.load(open(sys.argv[1]))
for b in j["benchmarks"]:
    if b.get("aggregate_name") != "median": continue
    name = b["run_name"]
    if "MB/s" in b: tp = "%.0f MB/s" % (b["MB/s"] / 1e0)
    else: tp = "%.2f M frames/s, %.0f M points/s" % (b["frames/s"] / 1e6, b["points/s"] / 1e6)
    print("| %s | %.1f | %s |" % (name, b["real_time"], tp))
PY
echo
read_ms=$(awk -v l="${LOAD[dancecut-1t]}" -v mb="$big_mb" -v fb="$(stat -c %s "$fkfile")" 'BEGIN{printf("%.1f", l * fb / 1e6 / mb * 1000)}')
echo "Reading the 10-minute file at the 1-thread rate above takes about $read_ms ms."
