#!/usr/bin/env python3
"""Scores beat lists against the truth: MIREX F-measure (+-70 ms) and least-squares tempo.
usage: evaluate.py TRUTH.beats.txt DETECTED_BEATS_FILE [--bpm BPM]   (prints: f_measure truth_bpm est_bpm)"""
import sys

def load(path):
    out = []
    for line in open(path):
        line = line.strip().split()
        if line:
            try:
                out.append(float(line[0]))
            except ValueError:
                pass
    return out

def f_measure(truth, det, w=0.07):
    if not truth or not det:
        return 0.0
    used = [False] * len(truth)
    hits = 0
    for d in det:
        best, err = -1, w
        for i, t in enumerate(truth):
            e = abs(t - d)
            if not used[i] and e <= err:
                best, err = i, e
        if best >= 0:
            used[best] = True
            hits += 1
    p, r = hits / len(det), hits / len(truth)
    return 2 * p * r / (p + r) if p + r > 0 else 0.0

def ls_bpm(b):
    n = len(b)
    if n < 2:
        return 0.0
    sx = sum(range(n)); sy = sum(b); sxx = sum(i * i for i in range(n)); sxy = sum(i * t for i, t in enumerate(b))
    return 60.0 / ((n * sxy - sx * sy) / (n * sxx - sx * sx))

truth = load(sys.argv[1]); det = load(sys.argv[2])
est = float(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[3] == '--bpm' else ls_bpm(det)
print("%.3f %.2f %.2f" % (f_measure(truth, det), ls_bpm(truth), est))
