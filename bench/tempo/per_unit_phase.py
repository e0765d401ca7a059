#!/usr/bin/python3
"""Per-unit cue phases of composed dances (docs/tempo.md, "Count 0 on composed dances").

For every slot of each composed dance's plan, the slot's counts in its source take (on the takes'
grid, SRC_BPM from SRC_COUNT0) and the same slot in the composed dance (on the target's counts,
the plan's bpm and start_s) are folded on the beat by bench_cue_phase (bench/tempo/cue_phase.sh
builds it); the profiles are summed over the slots and the dances (each file's mean profile
weighted by its number of slots), and each cue's peak and circular mean phase (beats from the
nearest count) are printed for the sources and the composed dances side by side. Mirrored slots
are read in their take (a mirror image keeps the take's timing).

usage: bench/tempo/per_unit_phase.py BUILD_DIR SRC_BPM SRC_COUNT0 DANCE ...
  DANCE: a composed dance's path without extension: DANCE.bvh and its plan DANCE.json
         (bench/compose/perfume.sh writes pcBPM-SEED.bvh and .json)
"""
import cmath
import collections
import json
import math
import os
import subprocess
import sys
import tempfile

BINS = 32


def folded(binary, path, bpm, count0, windows, into, weight):
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        f.write("\n".join(f"{a} {b}" for a, b in windows))
        name = f.name
    try:
        out = subprocess.run([binary, path, str(bpm), str(count0), "@" + name], capture_output=True, text=True,
                             env=dict(os.environ, CUE_RAW="1"), check=True).stdout
    finally:
        os.unlink(name)
    for line in out.splitlines():
        if not line.startswith("raw "):
            continue
        parts = line.split()
        values = parts[-BINS:]
        cue = "_".join(parts[1:len(parts) - BINS])
        for i, v in enumerate(values):
            into[cue][i] += float(v) * weight


def summary(profile):
    mean = sum(profile) / BINS
    z = sum((v - mean) * cmath.exp(2j * math.pi * (i + 0.5) / BINS) for i, v in enumerate(profile))
    smooth = [sum(profile[(i + d) % BINS] * math.exp(-0.5 * d * d) for d in range(-3, 4)) for i in range(BINS)]
    best = max(range(BINS), key=lambda i: smooth[i])
    peak = (best + 0.5) / BINS
    circ = cmath.phase(z) / (2 * math.pi)
    return peak - round(peak), circ - round(circ), abs(z) / max(1e-12, mean * BINS)


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    binary = os.path.join(sys.argv[1], "bench_cue_phase")
    src_bpm, src_c0 = float(sys.argv[2]), float(sys.argv[3])
    acc = {k: collections.defaultdict(lambda: [0.0] * BINS) for k in ("source", "composed")}
    slots = 0
    for stem in sys.argv[4:]:
        plan = json.load(open(stem + ".json"))
        bpm, c0 = plan["parameters"]["bpm"], plan["parameters"]["start_s"]
        sbeat, tbeat = 60.0 / src_bpm, 60.0 / bpm
        by_take, target = collections.defaultdict(list), []
        for s in plan["slots"]:
            a = src_c0 + s["source_first_count"] * sbeat
            by_take[s["take"]].append((a, a + s["counts"] * sbeat))
            t = c0 + s["target_first_count"] * tbeat
            target.append((t, t + s["counts"] * tbeat))
        slots += len(target)
        folded(binary, stem + ".bvh", bpm, c0, target, acc["composed"], len(target))
        for take, windows in by_take.items():
            folded(binary, take, src_bpm, src_c0, windows, acc["source"], len(windows))
    print(f"{len(sys.argv) - 4} dances, {slots} slots; beats from the nearest count: peak / circular mean (resultant)")
    print(f"| cue | source takes | composed |\n|---|---|---|")
    for cue in acc["source"]:
        a, b = summary(acc["source"][cue]), summary(acc["composed"][cue])
        print(f"| {cue} | {a[0]:+.3f} / {a[1]:+.3f} ({a[2]:.2f}) | {b[0]:+.3f} / {b[1]:+.3f} ({b[2]:.2f}) |")


if __name__ == "__main__":
    main()
