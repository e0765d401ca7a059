#!/usr/bin/env python3
"""Load dancecut's outputs into numpy: the per-frame features (CSV) and the segments (JSON).

    dancecut features dance.bvh --csv -o features.csv
    dancecut segment dance.bvh --format json -o segments.json
    python3 examples/python/segments_with_numpy.py features.csv segments.json

Prints, for every segment, its counts, its time span, the share of its frames with symmetric
arms and the number of foot landings in it: the cues the segmentation rules look at, summarised
per unit. Needs only numpy (Debian: python3-numpy).
"""
import json
import sys

import numpy as np


def load_features(path):
    # Empty cells (frames left out of the analysis, e.g. the reference pose) become NaN.
    return np.genfromtxt(path, delimiter=",", names=True, dtype=float, missing_values="",
                         filling_values=np.nan)


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    features = load_features(argv[1])
    with open(argv[2], encoding="utf-8") as f:
        seg = json.load(f)
    frame = features["frame"].astype(int)
    analysed = features["analysed"] == 1
    symmetric = features["symmetric"] == 1
    landings = (features["left_landing"] == 1) | (features["right_landing"] == 1)
    print(f"{seg['input']['path']}: {len(seg['segments'])} segments, method {seg['method']}")
    print(f"{'counts':>9} {'start_s':>8} {'end_s':>8} {'symmetric':>9} {'landings':>8}")
    for s in seg["segments"]:
        inside = analysed & (frame >= s["start_frame"]) & (frame < s["end_frame"])
        if not inside.any():
            continue
        share = symmetric[inside].mean()
        print(f"{s['start_count']:>4}-{s['end_count']:<4} {s['start_s']:8.2f} {s['end_s']:8.2f} "
              f"{share:9.0%} {int(landings[inside].sum()):8d}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
