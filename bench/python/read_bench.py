#!/usr/bin/env python3
"""Reading a motion through the Python package against the CLI's `dancecut info` on the same file.

    PYTHONPATH=build/python python3 bench/python/read_bench.py --cli build/dancecut [--runs 5] FILE...

For every file, side by side in one run (medians of --runs, alternating the two so machine load
hits both alike):
  info_ms     wall time of the process `dancecut info FILE` (read, roles, body, channel and
              frame-rate checks, the report), as a user times it;
  read_ms     `dancecut.read(FILE)` in a running Python (read, roles, body, channel and frame-rate
              checks: what every analysis starts with), what a script or notebook pays per file;
  process_ms  wall time of the process `python3 -c "import dancecut; dancecut.read(FILE)"`,
              interpreter start and `import dancecut` (numpy) included: the one-off cost;
  and, once: `python3 -c pass` and `python3 -c "import dancecut"` (the interpreter's start and the
              package's import), for reading process_ms.
The goal (issue 15): read_ms <= 1.10 x info_ms. Prints a markdown table (docs/python.md).
"""
import argparse
import os
import statistics
import subprocess
import sys
import time


def wall(cmd, env=None):
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return (time.perf_counter() - t0) * 1e3


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", required=True, help="the dancecut executable")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()
    import dancecut  # noqa: E402  (PYTHONPATH names the package under test)

    env = dict(os.environ)
    py = sys.executable
    bare = [wall([py, "-c", "pass"], env) for _ in range(a.runs)]
    imports = [wall([py, "-c", "import dancecut"], env) for _ in range(a.runs)]
    print("python %s, dancecut package %s, %d runs, medians; `python3 -c pass`: %.1f ms, "
          "`python3 -c 'import dancecut'`: %.1f ms"
          % (sys.version.split()[0], os.path.dirname(dancecut.__file__), a.runs, statistics.median(bare),
             statistics.median(imports)))
    print()
    print("| file | MB | frames | info_ms (CLI) | read_ms (Python) | read / info | process_ms (python3 -c) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    worst = 0.0
    for f in a.files:
        info, read, proc = [], [], []
        frames = 0
        for _ in range(a.runs):
            info.append(wall([a.cli, "info", f]))
            t0 = time.perf_counter()
            m = dancecut.read(f)
            read.append((time.perf_counter() - t0) * 1e3)
            frames = m.num_frames
            del m
            proc.append(wall([py, "-c", "import dancecut, sys; dancecut.read(sys.argv[1])", f], env))
        i, r, p = statistics.median(info), statistics.median(read), statistics.median(proc)
        worst = max(worst, r / i)
        print("| %s | %.1f | %d | %.1f | %.1f | %.2f | %.1f |"
              % (os.path.basename(f), os.path.getsize(f) / 1e6, frames, i, r, r / i, p))
    print()
    print("worst read / info: %.2f (goal <= 1.10)" % worst)
    return 0 if worst <= 1.10 else 1


if __name__ == "__main__":
    sys.exit(main())
