#!/usr/bin/env python3
"""Per-unit summary of a dance with the dancecut Python package (docs/python.md).

    python3 examples/python/segments_with_numpy.py dance.bvh [BPM START]

(from a build tree: PYTHONPATH=build/python python3 ...). Segments the take (the tempo estimated
from the motion, or BPM with count 0 at START seconds) and prints, for every segment, its counts,
its time span, the share of its frames with symmetric arms and the number of foot landings in it:
the cues the segmentation rules look at, summarised per unit. Needs the package and numpy
(Debian: python3-numpy).
"""
import sys

import numpy as np

try:
    import dancecut
except ImportError:
    sys.exit("the dancecut package is not importable: build it (cmake --build build) and set "
             "PYTHONPATH=build/python, or install it (docs/python.md)")


def main(argv):
    if len(argv) not in (2, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        motion = dancecut.read(argv[1])
        tempo = {"bpm": float(argv[2]), "start": float(argv[3])} if len(argv) == 4 else {}
        seg = dancecut.segment(motion, **tempo)
        f = dancecut.features(motion)
    except dancecut.Error as e:
        print("dancecut: %s" % e, file=sys.stderr)
        return 2
    frame = np.arange(motion.num_frames)
    landing = np.zeros(motion.num_frames, bool)
    landing[f["left_landings"]] = True
    landing[f["right_landings"]] = True
    print(f"{seg.input['path']}: {len(seg)} segments, method {seg.method}")
    print(f"{'counts':>9} {'start_s':>8} {'end_s':>8} {'symmetric':>9} {'landings':>8}")
    for s in seg:
        inside = f["analysed"] & (frame >= s["start_frame"]) & (frame < s["end_frame"])
        if not inside.any():
            continue
        share = f["symmetric"][inside].mean()
        print(f"{s['start_count']:>4}-{s['end_count']:<4} {s['start_s']:8.2f} {s['end_s']:8.2f} "
              f"{share:9.0%} {int(landing[inside].sum()):8d}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
