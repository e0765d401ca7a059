#!/usr/bin/env bash
# The documented install (docs/python.md): a fresh `python3 -m venv --system-site-packages` (numpy
# from Debian), `cmake --install BUILD --component python --prefix VENV`, then the package imported
# from elsewhere by the venv's python is the installed one and reads and segments the shipped take.
# usage: venv_install_test.sh BUILD_DIR PYTHON SOURCE_DIR   (ctest: python.venv_install)
set -uo pipefail
build=$1 py=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$py" -c "import venv" 2> /dev/null || { echo "skip: $py has no venv module (Debian: python3-venv)"; exit 77; }
"$py" -m venv --without-pip --system-site-packages "$tmp/venv" || { echo "FAIL: python3 -m venv"; exit 1; }
cmake --install "$build" --component python --prefix "$tmp/venv" > "$tmp/install.log" 2>&1 \
  || { cat "$tmp/install.log"; echo "FAIL: cmake --install --component python"; exit 1; }
cd "$tmp" && "$tmp/venv/bin/python" - "$tmp/venv" "$src/examples/data/cmu_05_02.bvh" <<'PY' || { echo "FAIL: the installed package"; exit 1; }
import os, sys
import dancecut
venv, take = sys.argv[1:]
where = os.path.realpath(dancecut.__file__)
assert where.startswith(os.path.realpath(venv) + os.sep), "imported %s, not the venv's" % where
m = dancecut.read(take)
s = dancecut.segment(m, bpm=125, start=0.6)
assert len(s) > 1 and s.input["frames"] == m.num_frames
print("ok: %s from %s: %d segments" % (os.path.basename(take), where, len(s)))
PY
