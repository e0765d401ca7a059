#!/usr/bin/env bash
# Every output goes through the one atomic writer (core/atomic_file.h): no code in src/ or cli/
# opens a file for writing any other way (std::ofstream, fopen, open with O_WRONLY/O_CREAT, a
# libsndfile or cairo file of its own). The writer itself and its temporaries are the exceptions.
source "$(dirname "$0")/lib.sh" "$@"
allowed='^(src/core/atomic_file\.cpp|src/core/temp_files\.cpp):'
hits=$(cd "$SRC" && grep -rnE 'std::ofstream|std::fstream|\bfopen\(|\bcreat\(|O_WRONLY|O_RDWR|O_CREAT|sf_open\([^)]*SFM_(WRITE|RDWR)|cairo_surface_write_to_png\(|cairo_(pdf|svg|ps)_surface_create\(' \
  src cli --include='*.cpp' --include='*.h' | grep -vE "$allowed")
if [ -n "$hits" ]; then
  fail "files opened for writing outside core/atomic_file (write through write_file_atomically):"
  echo "$hits" >&2
else
  pass "every output goes through write_file_atomically"
fi
# The guard finds what it looks for (it is not vacuous).
probe=$(printf 'std::ofstream out(p);\n' | grep -cE 'std::ofstream')
[ "$probe" -eq 1 ] && pass "the pattern finds an ofstream" || fail "the pattern is broken"
finish
