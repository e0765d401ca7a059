#!/usr/bin/env bash
# Installs everything dancecut needs to build, test and benchmark, from Debian's
# packages (and the viewer's front-end packages from the npm registry).
# Idempotent: packages already present are not reinstalled. Run as root (or with sudo).
#
#   scripts/setup.sh            build + test dependencies
#   scripts/setup.sh --bench    also the benchmark peers (assimp tools, aubio-tools)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
want_bench=0
for arg in "$@"; do
  case "$arg" in
    --bench) want_bench=1 ;;
    *) echo "setup.sh: unknown option '$arg' (expected --bench)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev   # tests, micro-benchmarks
  libcli11-dev nlohmann-json3-dev libeigen3-dev
  libsndfile1-dev libkissfft-dev libcairo2-dev
  libsqlite3-dev sqlite3                       # the unit library (dancecut index) and its shell
  libxxhash-dev                                # the takes' content hash (XXH3, BSD-2)
  libassimp-dev                                # FBX, glTF 2.0 and Collada in, glTF clips out (BSD-3)
  assimp-testmodels                            # test-only: assimp's own FBX exports, an outside check of the reader
  clang libclang-rt-14-dev                     # libFuzzer harness
  clang-format                                 # .ci/run's format check (.ci/format-checked.txt)
  chromium                                     # headless browser test of the viewer
  sox                                          # test audio rendering cross-check
  python3 python3-numpy                        # the Python example and its test
  pybind11-dev python3-dev                     # the Python package (python/, `import dancecut`)
  python3-pytest python3-venv python3-pandas   # its tests, its venv install test, Segmentation.to_dataframe
  python3-mir-eval                             # eval's scores cross-checked against mir_eval
)
# Node.js and npm build the viewer bundle. Take Debian's only if the machine has none:
# a Node.js from elsewhere (e.g. NodeSource) conflicts with Debian's npm package.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
if [[ $want_bench -eq 1 ]]; then
  packages+=(aubio-tools assimp-utils time)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -gt 0 ]]; then
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  echo "setup.sh: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup.sh: all Debian packages present"
fi

# Front-end packages for the viewer bundle, pinned by viewer/package-lock.json.
if [[ -f "$here/viewer/package-lock.json" ]]; then
  if [[ ! -d "$here/viewer/node_modules" ]] || [[ "$here/viewer/package-lock.json" -nt "$here/viewer/node_modules/.package-lock.json" ]]; then
    echo "setup.sh: npm ci in viewer/"
    (cd "$here/viewer" && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
